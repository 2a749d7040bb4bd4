#!/usr/bin/env bash
# `cmake --install` gives a prefix that works on its own: bin/standoff runs a chase with a video
# and figures from an unrelated folder (no source-tree path compiled in, no environment), and a
# user's project builds against find_package(standoff) and links standoff::tracking, and the
# installed Python package (python/) imports and runs a chase with a Python law.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
source_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >/dev/null
if grep -c -F "$source_dir" "$prefix/bin/standoff" >/dev/null; then
  echo "FAIL: the installed binary names the source tree $source_dir" >&2
  exit 1
fi

mkdir "$work/elsewhere"
cd "$work/elsewhere"
env -u STANDOFF_DEFAULT_NET -u STANDOFF_FIGURES_SCRIPT \
  "$prefix/bin/standoff" run --duration 20 --set control.warmup_s=5 --set traffic.period_s=0 \
  --video --size 320x240 --figures --no-progress --out run
for f in run/summary.json run/chase.mp4 run/figures/trajectories.png run/sumo/run.sumocfg; do
  [ -s "$f" ] || { echo "FAIL: the installed standoff wrote no $f" >&2; exit 1; }
done
grep -q "figures_error" run/summary.json && { echo "FAIL: figures not written" >&2; exit 1; }

package="$(find "$prefix" -path '*/standoff/__init__.py' -printf '%h\n' | head -n 1)"
[ -n "$package" ] || { echo "FAIL: cmake --install put no Python package under $prefix" >&2; exit 1; }
core="$(find "$package" -name '_core*.so' | head -n 1)"
if [ -z "$core" ] || grep -c -F "$source_dir" "$core" >/dev/null; then
  echo "FAIL: the installed Python module is missing or names the source tree" >&2
  exit 1
fi
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
PYTHONPATH="$(dirname "$package")" "$python" - <<'PY'
import standoff
s = standoff.run(duration=20, guidance=["lvfg"], laws={"on": lambda o: (40.0, 0.0)},
                 set={"control.warmup_s": 5, "traffic.period_s": 0})
assert set(s["guidance"]) == {"lvfg", "on"}, s["guidance"].keys()
PY

cmake -S "$source_dir/tests/install/consumer" -B "$work/consumer" \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"
echo "install test passed"

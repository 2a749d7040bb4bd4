#!/usr/bin/env bash
# `cmake --install` gives a prefix that works on its own: bin/standoff runs a chase with a video
# and figures from an unrelated folder (no source-tree path compiled in, no environment), and a
# user's project builds against find_package(standoff) and links standoff::tracking.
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

cmake -S "$source_dir/tests/install/consumer" -B "$work/consumer" \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"
echo "install test passed"

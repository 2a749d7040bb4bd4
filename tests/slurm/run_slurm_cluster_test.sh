#!/usr/bin/env bash
# End-to-end test of scripts/slurm on a real (single-node, loopback) Slurm cluster: submits a
# 2-shard job array of the small batch of the batch end-to-end tests with scripts/slurm/submit,
# polls squeue until the array and its dependent merge job have ended, and checks that the
# merged results equal those of the same batch run unsharded on this machine.
#   run_slurm_cluster_test.sh STANDOFF_BINARY SAME_BATCH_RESULTS_BINARY SOURCE_DIR
# Exit 77 (ctest: skipped) without root or without slurm-wlm and munge installed. The cluster
# is always torn down (EXIT trap), and every wait is bounded; it normally takes 15-30 s, and
# ctest's TIMEOUT (180 s) is the backstop.
set -euo pipefail
standoff="$1"
same_batch_results="$2"
src="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

skip() {
  echo "SKIPPED: $*" >&2
  exit 77
}
# The daemons run as root here (SlurmUser=root), with nothing installed into the system.
[ "$(id -u)" -eq 0 ] || skip "the Slurm cluster test needs root (SlurmUser=root, munged)"
for cmd in munged slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$cmd" >/dev/null || skip "'$cmd' not found (apt-get install slurm-wlm munge)"
done

# Where possible, run in a PID namespace of our own, with this script as its init: the
# slurmstepds that slurmd detaches are then reaped here at once (not by the machine's init,
# whenever it gets to it), and when the script ends, however it ends, the kernel kills
# whatever of the cluster is left (--kill-child: even when unshare itself is killed).
if [ -z "${STANDOFF_SLURM_TEST_IN_NS:-}" ] && unshare --pid --fork --mount-proc true 2>/dev/null
then
  STANDOFF_SLURM_TEST_IN_NS=1 exec unshare --pid --fork --mount-proc --kill-child \
    bash "${BASH_SOURCE[0]}" "$@"
fi

# shellcheck source-path=SCRIPTDIR source=single_node_slurm.sh
source "$here/single_node_slurm.sh"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/standoff-slurm.XXXXXX")"
ok=0
cleanup() {
  slurm_down
  if ((ok)); then
    rm -rf "$tmp"
  else
    for f in "$tmp"/cluster/log/*.log "$tmp"/slurm/logs/*.out; do
      [ -f "$f" ] && { echo "--- $f (tail)"; tail -n 30 "$f"; }
    done >&2
    echo "run_slurm_cluster_test: kept $tmp" >&2
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM  # so that the EXIT trap runs on a signal too

fail() {
  echo "FAILED: $*" >&2
  exit 1
}

# The batch of tests/batch/batch_cli.cpp smallBatchArgs: 4 runs of 40 simulated seconds.
runs=4
batch_args=(--seed 7 --duration 40 --guidance both
  --set control.warmup_s=10 --set traffic.warmup_s=30)

start=$SECONDS
timeout 60 "$standoff" batch --runs "$runs" "${batch_args[@]}" --jobs 2 --no-progress \
  --out "$tmp/local" 2>"$tmp/local.err" || { cat "$tmp/local.err" >&2; fail "local batch"; }
# A failed run is recorded, not fatal to a batch; here it would only show up as a difference.
ok_runs="$(grep -c '"status":"ok"' "$tmp/local/runs.jsonl" || true)"
((ok_runs == runs)) || { cat "$tmp/local.err" >&2; fail "local batch: $ok_runs of $runs runs ok"; }

slurm_up "$tmp/cluster" || fail "the single-node cluster did not come up"
echo "cluster up after $((SECONDS - start)) s" >&2

ids="$(timeout 30 "$src/scripts/slurm/submit" --runs "$runs" --shards 2 --out "$tmp/slurm" \
  --standoff "$standoff" -- "${batch_args[@]}")" || fail "scripts/slurm/submit"
read -r array_id merge_id <<<"$ids"
[ -n "${merge_id:-}" ] || fail "submit printed '$ids', expected two job ids"

# Not sbatch --wait: its polling interval grows to tens of seconds. An squeue that fails (the
# controller not answering) does not count as "no jobs".
done_polling() {
  local queued
  queued="$(timeout 10 squeue -h -j "$array_id,$merge_id" -o %i)" || return 1
  [ -z "$queued" ]
}
slurm_poll 100 done_polling || fail "jobs $array_id, $merge_id still queued after 100 s"
echo "array and merge done after $((SECONDS - start)) s" >&2

# Every array task and the merge ended COMPLETED with exit code 0.
for id in "$array_id" "$merge_id"; do
  states="$(timeout 10 scontrol show job -o "$id")" || fail "scontrol show job $id"
  while read -r line; do
    [[ "$line" == *" JobState=COMPLETED "* && "$line" == *" ExitCode=0:0 "* ]] ||
      fail "job $id: ${line:0:300}"
  done <<<"$states"
done
[ "$(grep -c 'JobState=' <<<"$(scontrol show job -o "$array_id")")" -eq 2 ] ||
  fail "expected 2 array tasks"

for i in 0 1; do
  lines="$(wc -l <"$tmp/slurm/shard-$i/runs.jsonl")"
  [ "$lines" -eq 2 ] || fail "shard-$i recorded $lines runs, expected 2"
done
"$same_batch_results" "$tmp/local" "$tmp/slurm/merged" || fail "merged != unsharded batch"
ok=1
echo "PASSED in $((SECONDS - start)) s" >&2

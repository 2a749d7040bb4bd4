#!/usr/bin/env bash
# One shard of a `standoff batch`, as one task of a Slurm job array: task I of K runs the runs
# i with i % K == I into OUT/shard-I/, so the K shards together are exactly the unsharded batch
# and `standoff merge` (merge.sbatch) joins them. Usually submitted by scripts/slurm/submit:
#   sbatch --array=0-$((K-1)) [--cpus-per-task C] batch.sbatch OUT RUNS [standoff batch args...]
# OUT must be on a file system every node sees at the same path. The standoff binary is
# $STANDOFF (exported by submit), else `standoff` on PATH.
# A re-submitted shard resumes: runs already in its runs.jsonl are skipped.
#SBATCH --job-name=standoff-batch
#SBATCH --output=standoff-batch-%A_%a.out
#SBATCH --cpus-per-task=1
set -euo pipefail

if (($# < 2)); then
  echo "batch.sbatch: usage: sbatch --array=0-<K-1> batch.sbatch OUT RUNS [batch args...]" >&2
  exit 2
fi
out="$1"
runs="$2"
shift 2

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  echo "batch.sbatch: not a job array task (submit with sbatch --array=0-<K-1>)" >&2
  exit 2
fi
# The shard index is the task id, so the ids must be exactly 0..K-1 (no step, no gaps):
# otherwise some runs would belong to no shard.
if [ "${SLURM_ARRAY_TASK_MIN:-0}" != 0 ] ||
  [ "${SLURM_ARRAY_TASK_MAX:-}" != $((SLURM_ARRAY_TASK_COUNT - 1)) ]; then
  echo "batch.sbatch: array ids must be 0-$((SLURM_ARRAY_TASK_COUNT - 1)), got" \
    "${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?}" >&2
  exit 2
fi

# One worker per allocated CPU, unless the caller chose --jobs (standoff refuses it twice).
jobs=(--jobs "${SLURM_CPUS_PER_TASK:-1}")
for a in "$@"; do
  case "$a" in --jobs | --jobs=*) jobs=() ;; esac
done

shard="${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"
echo "batch.sbatch: shard $shard of $runs runs on $(hostname -s) -> $out/shard-$SLURM_ARRAY_TASK_ID" >&2
# --no-progress: no progress lines in the job's output file. exec: Slurm's SIGTERM (scancel, the
# time limit) goes to the batch itself, which stops its runs and keeps a resumable runs.jsonl.
exec "${STANDOFF:-standoff}" batch --runs "$runs" --shard "$shard" \
  --out "$out/shard-$SLURM_ARRAY_TASK_ID" --no-progress "${jobs[@]}" "$@"

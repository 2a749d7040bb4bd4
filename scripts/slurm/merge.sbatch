#!/usr/bin/env bash
# Joins the K shard directories batch.sbatch wrote (OUT/shard-0 .. OUT/shard-K-1) into
# OUT/merged with `standoff merge`: the report the unsharded batch would have written.
# Submitted by scripts/slurm/submit with --dependency=afterany on the array, so it also runs
# after a shard failed or hit its time limit; then it merges what exists (the report lists the
# missing runs) and exits 1, so the job shows as failed; re-running submit resumes the
# unfinished shards and merges again.
#   sbatch [--dependency=afterany:<array job id>] merge.sbatch OUT K
#SBATCH --job-name=standoff-merge
#SBATCH --output=standoff-merge-%j.out
#SBATCH --cpus-per-task=1
set -euo pipefail

if (($# != 2)); then
  echo "merge.sbatch: usage: sbatch merge.sbatch OUT SHARDS" >&2
  exit 2
fi
out="$1"
shards="$2"

inputs=()
absent=()
for ((i = 0; i < shards; ++i)); do
  if [ -f "$out/shard-$i/runs.jsonl" ]; then
    inputs+=("$out/shard-$i")
  else
    absent+=("shard-$i")
  fi
done
if ((${#inputs[@]} == 0)); then
  echo "merge.sbatch: no shard of $out has a runs.jsonl; see the shards' job output" >&2
  exit 1
fi
"${STANDOFF:-standoff}" merge "${inputs[@]}" --out "$out/merged"
if ((${#absent[@]})); then
  echo "merge.sbatch: ${absent[*]} wrote nothing; merged the other shards only" >&2
  exit 1
fi
# report.json is written with sorted keys and a 2-space indent (batch/report.h), so an
# empty list of missing runs is this exact line.
if ! grep -q '^    "missing": \[\],\?$' "$out/merged/report.json"; then
  echo "merge.sbatch: some runs are missing (see $out/merged/report.md); re-submit to resume" >&2
  exit 1
fi

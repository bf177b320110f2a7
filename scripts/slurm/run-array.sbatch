#!/usr/bin/env bash
# Runs an experiment as a Slurm job array, one shard per array task, then merges the shards in
# a job that starts when every task has succeeded.
#
#   bash scripts/slurm/run-array.sbatch EXPERIMENT.toml OUT SHARDS [extra run options...]
#
# submits `sbatch --array=0-(SHARDS-1)` of this same file (each task runs
# `categorize run EXPERIMENT --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --out OUT.shards/shard-K`)
# and a dependent `categorize merge OUT OUT.shards/shard-*` job (shards and logs stay in OUT.shards/). OUT then holds the same bytes as a
# single-machine `categorize run EXPERIMENT --out OUT` (manifest timing aside). Set CATEGORIZE
# to the binary (default: build/categorize beside this script's repository) and SBATCH_ARGS for
# partition, time, etc. Prints the merge job's id last.
#SBATCH --job-name=categorize
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
exp=${1:?usage: run-array.sbatch EXPERIMENT.toml OUT SHARDS [run options]}
out=${2:?usage: run-array.sbatch EXPERIMENT.toml OUT SHARDS [run options]}
shards=${3:?usage: run-array.sbatch EXPERIMENT.toml OUT SHARDS [run options]}
shift 3
bin=${CATEGORIZE:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/build/categorize}

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  # the submitter: the array, then the merge after all tasks succeeded
  self=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$(basename "${BASH_SOURCE[0]}")
  mkdir -p "$out.shards"
  array=$(sbatch --parsable ${SBATCH_ARGS:-} --array=0-$((shards - 1)) --output="$out.shards/slurm-%A_%a.out" \
          --export=ALL,CATEGORIZE="$bin" "$self" "$exp" "$out" "$shards" "$@")
  merge_args=()
  for ((k = 0; k < shards; k++)); do merge_args+=("$out.shards/shard-$k"); done
  merge=$(sbatch --parsable ${SBATCH_ARGS:-} --dependency=afterok:"$array" --job-name=categorize-merge \
          --output="$out.shards/slurm-merge-%j.out" --wrap "'$bin' merge '$out' ${merge_args[*]}")
  echo "submitted array job $array ($shards shards) and merge job $merge"
  echo "$merge"
  exit 0
fi

exec "$bin" run "$exp" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out "$out.shards/shard-$SLURM_ARRAY_TASK_ID" \
  --quiet --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"

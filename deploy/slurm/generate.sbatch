#!/usr/bin/env bash
# One shard of a rubgen dataset per Slurm array task; then one finalize step.
#
# Submit (from the repository root, after `cargo build --release`). Export
# the settings once, so that both steps read the same RECIPE, RECIPES and
# OUT (a finalize step without them finalizes datasets/train-10k):
#
#   export RECIPE=train-10k OUT=/shared/datasets/train-10k
#   jid=$(sbatch --parsable --array=0-7 deploy/slurm/generate.sbatch)
#   sbatch --dependency=afterok:$jid --array=0 --export=ALL,STEP=finalize \
#          deploy/slurm/generate.sbatch
#
# Recovery (docs/cluster.md, "Recovery"): `scancel` does not requeue; use
# `scontrol requeue JOBID_K` for task K, then release the finalize job,
# whose afterok dependency can no longer be met once a task failed:
# `scontrol update JobId=FINALIZE_JOBID Dependency=""` (or scancel it and
# submit it again). A task resubmitted on its own (`--array=K`) needs
# SHARDS=N: without it the array does not say N, and the script refuses.
#
# Settings (environment, all optional):
#   RECIPE   recipe name                  (default: train-10k)
#   RECIPES  a recipe file laid over the built-in recipes (default: none,
#            the recipes built into the binary)
#   OUT      dataset directory, shared by every task (default: datasets/$RECIPE)
#   RUBGEN   the binary                   (default: target/release/rubgen)
#   SHARDS   number of shards N           (default: the array size, when the
#            array is 0..N-1; required otherwise)
#   STEP     generate | finalize          (default: generate)
#
# Every task writes only files named after its shard
# (features/{split}-KKKKK-of-NNNNN.parquet, failures/..., shards/...), so the
# tasks share one directory safely. `--resume` makes a requeued or restarted
# task keep its finished chunks. The finalize step checks that all N shards
# are complete and their checksums match, then writes manifest.json.
#
#SBATCH --job-name=rubgen
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=rubgen-%A_%a.out
#SBATCH --open-mode=append

set -euo pipefail

RECIPE=${RECIPE:-train-10k}
RECIPES=${RECIPES:-}
OUT=${OUT:-datasets/$RECIPE}
RUBGEN=${RUBGEN:-target/release/rubgen}
STEP=${STEP:-generate}

case "$STEP" in
  generate)
    K=${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=0-N-1)}
    if [ -n "${SHARDS:-}" ]; then
      N=$SHARDS
    else
      min=${SLURM_ARRAY_TASK_MIN:-0}
      max=${SLURM_ARRAY_TASK_MAX:?run as an array job (sbatch --array=0-N-1)}
      count=${SLURM_ARRAY_TASK_COUNT:-$(( max - min + 1 ))}
      if [ "$min" -ne 0 ] || [ "$count" -ne $(( max + 1 )) ]; then
        echo "rubgen: the array ($count task(s), indices $min..$max) is not 0..N-1, so it does not give the shard count;" \
             "set SHARDS=N (sbatch --export=ALL,SHARDS=N) when resubmitting part of an array" >&2
        exit 2
      fi
      N=$count
    fi
    echo "rubgen: recipe $RECIPE, shard $K/$N, ${SLURM_CPUS_PER_TASK:-1} threads, into $OUT"
    extra=()
    if [ -n "$RECIPES" ]; then extra=(--recipes "$RECIPES"); fi
    "$RUBGEN" generate "$RECIPE" ${extra[@]+"${extra[@]}"} --out "$OUT" \
      --shard "$K/$N" --threads "${SLURM_CPUS_PER_TASK:-1}" --resume
    ;;
  finalize)
    "$RUBGEN" finalize "$OUT"
    ;;
  *)
    echo "STEP must be generate or finalize, not $STEP" >&2
    exit 2
    ;;
esac

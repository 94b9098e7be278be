#!/usr/bin/env bash
# A Slurm job array that runs one shard of a sweep per array task; merge
# after the array. `tethersim sweep SWEEP --check` prints these lines for
# the sweep with its shard count:
#
#   sbatch --array=1-N%100 --export=ALL,TETHERSIM=/path/to/tethersim slurm_sweep.sh SWEEP OUT N
#   tethersim sweep-merge OUT/shard_* --out OUT/merged
#
# (%100: at most 100 tasks at once. N, the shard count, is given so that a
# resubmitted subset, --array=7,42, still runs shards 7 and 42 of N; without
# it, the array's task count is taken.) Each task expands and validates only its
# own runs and writes only OUT/shard_K. A task preempted or requeued
# (--requeue) starts again where it was: finished runs are kept, the rest run.
# The same with GNU parallel on one machine or over ssh hosts:
#
#   parallel -j4 tethersim sweep SWEEP --shard {}/4 --jobs 1 --out OUT/shard_{} ::: 1 2 3 4
#
#SBATCH --job-name=tethersim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
sweep=${1:?sweep file}
out=${2:?output folder}
k=${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-N}
n=${3:-${SLURM_ARRAY_TASK_COUNT:-${SLURM_ARRAY_TASK_MAX:?}}}
# TETHERSIM, else the source tree's build, else tethersim on PATH.
if [ -z "${TETHERSIM:-}" ]; then
  if [ -x build/tethersim ]; then TETHERSIM=build/tethersim; else TETHERSIM=tethersim; fi
fi
exec "$TETHERSIM" sweep "$sweep" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard_$k"

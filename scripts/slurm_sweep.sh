#!/usr/bin/env bash
# A Slurm job array that runs one shard of a sweep per array task, then
# merges. Submit from the repository root:
#
#   sbatch --array=1-4 scripts/slurm_sweep.sh scenarios/sweeps/torque_gains.yaml out/sweeps/torque_gains
#   # after the array: build/tethersim sweep-merge out/sweeps/torque_gains/shard_* --out out/sweeps/torque_gains/merged
#
# The same with GNU parallel on one machine or over ssh hosts:
#
#   parallel -j4 build/tethersim sweep SWEEP --shard {}/4 --jobs 1 --out OUT/shard_{} ::: 1 2 3 4
#
#SBATCH --job-name=tethersim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
sweep=${1:?sweep file}
out=${2:?output folder}
k=${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-N}
n=${SLURM_ARRAY_TASK_COUNT:-${SLURM_ARRAY_TASK_MAX:?}}
exec "${TETHERSIM:-build/tethersim}" sweep "$sweep" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out/shard_$k"

#!/bin/bash
# A sharded certified chart on a Slurm cluster: one array task per share, then one merge job.
#
#   jid=$(sbatch --parsable examples/chart_slurm.sh)
#   sbatch --dependency=afterok:$jid --wrap \
#     "hopfcert chart merge shards/shard-*.json -o chart.json && hopfcert verify chart.json"
#
# Task I computes the grid cells g (row-major, g = iy * NX + ix) with g mod N = I - 1 and writes
# a shard certificate; `hopfcert chart merge` verifies every shard and joins them into exactly
# the bytes the unsharded run (the same command without --shard) writes. N must match --array.
#SBATCH --job-name=hopfcert-chart
#SBATCH --array=1-16
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=shards/%x-%a.log
set -euo pipefail
N=16
MODEL=examples/uav_octahedron.toml
AXES=(--x tau=1/4:4:200 --y alpha=0:8:200 --depth 3)
mkdir -p shards
export RAYON_NUM_THREADS="${SLURM_CPUS_PER_TASK:-4}"

hopfcert chart "$MODEL" "${AXES[@]}" --shard "${SLURM_ARRAY_TASK_ID}/${N}" \
  -o "shards/shard-${SLURM_ARRAY_TASK_ID}.json"

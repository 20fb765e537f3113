#!/usr/bin/env bash
# A kangaroo ensemble as a Slurm job array: each array task runs one shard; merge.sbatch, one
# task submitted after the array, merges them.
#
#   jobid=$(sbatch --parsable examples/slurm/ensemble.sbatch)
#   SHARDS=4 sbatch --dependency=afterok:$jobid examples/slurm/merge.sbatch
#
# Shard i of N runs the study's runs with index % N == i (`kangaroo ensemble --shard i/N`);
# the merge (`--merge`) writes exactly the files of the same study run on one machine.
# Settings come from the environment (sbatch passes it on): KANGAROO (the binary), STUDY
# (output directory), and the study's flags COUNT, MODES, ROAD, SPEED, DURATION; SHARDS (the
# shard count N) is the size of the array unless given, and the merge needs the same N.
# Another array size: `sbatch --array=0-7 ...` and SHARDS=8 for the merge.
#SBATCH --job-name=kangaroo-ensemble
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=kangaroo-ensemble-%A_%a.log
set -euo pipefail

KANGAROO=${KANGAROO:-kangaroo}
STUDY=${STUDY:-study}
FLAGS=(--count "${COUNT:-100}" --modes "${MODES:-passive,fuzzy,pid}" --road "${ROAD:-iso8608:class=D}"
       --speed "${SPEED:-60}" --duration "${DURATION:-10}")

if [[ "${1:-}" == merge ]]; then
    echo "ensemble.sbatch: the merge is its own one-task job now: SHARDS=N sbatch --dependency=afterok:JOBID examples/slurm/merge.sbatch" >&2
    exit 2
fi
i=${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array), one task per shard}
SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?give SHARDS, the number of shards}}
"$KANGAROO" ensemble "${FLAGS[@]}" --shard "$i/$SHARDS" --threads "${SLURM_CPUS_PER_TASK:-0}" \
    --quiet --resume --out "$STUDY/shard-$i"

#!/usr/bin/env bash
# A kangaroo ensemble as a Slurm job array: each array task runs one shard, a last job merges.
#
#   jobid=$(sbatch --parsable examples/slurm/ensemble.sbatch)
#   sbatch --dependency=afterok:$jobid examples/slurm/ensemble.sbatch merge
#
# Shard i of N runs the study's runs with index % N == i (`kangaroo ensemble --shard i/N`);
# the merge (`--merge`) writes exactly the files of the same study run on one machine.
# Settings come from the environment: KANGAROO (the binary), STUDY (output directory), and
# the study's flags COUNT, MODES, ROAD, SPEED, DURATION; SHARDS must match --array.
#SBATCH --job-name=kangaroo-ensemble
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=kangaroo-ensemble-%A_%a.log
set -euo pipefail

KANGAROO=${KANGAROO:-kangaroo}
STUDY=${STUDY:-study}
SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-4}}
FLAGS=(--count "${COUNT:-100}" --modes "${MODES:-passive,fuzzy,pid}" --road "${ROAD:-iso8608:class=D}"
       --speed "${SPEED:-60}" --duration "${DURATION:-10}")

if [[ "${1:-}" == merge ]]; then
    shards=()
    for ((i = 0; i < SHARDS; i++)); do shards+=("$STUDY/shard-$i"); done
    "$KANGAROO" ensemble "${FLAGS[@]}" --merge "${shards[@]}" --out "$STUDY/merged"
else
    i=${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array), or with the argument merge}
    "$KANGAROO" ensemble "${FLAGS[@]}" --shard "$i/$SHARDS" --threads "${SLURM_CPUS_PER_TASK:-0}" \
        --quiet --resume --out "$STUDY/shard-$i"
fi

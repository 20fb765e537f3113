#!/usr/bin/env bash
# The merge of a kangaroo ensemble run as a Slurm job array (ensemble.sbatch): one task, after
# every shard has finished, writing STUDY/merged.
#
#   jobid=$(sbatch --parsable examples/slurm/ensemble.sbatch)
#   SHARDS=4 sbatch --dependency=afterok:$jobid examples/slurm/merge.sbatch
#
# Settings come from the environment (sbatch passes it on): KANGAROO (the binary), STUDY (the
# study's directory, as for the array) and SHARDS, the number of shards, required: the size of
# the array that ran them (4 for ensemble.sbatch's --array=0-3). The study's flags are not
# needed: the merge reads them from the shards' plan.json and refuses shards of different
# studies or a missing shard.
#SBATCH --job-name=kangaroo-ensemble-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=kangaroo-ensemble-merge-%j.log
set -euo pipefail

KANGAROO=${KANGAROO:-kangaroo}
STUDY=${STUDY:-study}
SHARDS=${SHARDS:?give SHARDS, the number of shards the job array ran (e.g. SHARDS=4 sbatch ...)}
if ! [[ "$SHARDS" =~ ^[1-9][0-9]*$ ]]; then
    echo "merge.sbatch: SHARDS=$SHARDS: give the number of shards, a whole number of at least 1" >&2
    exit 2
fi
if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
    echo "merge.sbatch: runs as one task, not as a job array: submit it without --array" >&2
    exit 2
fi

shards=()
for ((i = 0; i < SHARDS; i++)); do shards+=("$STUDY/shard-$i"); done
"$KANGAROO" ensemble --merge "${shards[@]}" --out "$STUDY/merged"

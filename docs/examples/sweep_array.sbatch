#!/bin/bash
# A Gamma sweep as a Slurm job array: task i of n runs the chains (point k,
# replica r; index c = r * points + k) with c % n == i (`arches run --shard i/n`),
# then a merge job joins the shards once
# every task has succeeded. Submit with:
#
#   jid=$(sbatch --parsable docs/examples/sweep_array.sbatch)
#   sbatch --dependency=afterok:$jid --job-name=arches-merge --ntasks=1 --cpus-per-task=1 \
#          --time=01:00:00 --wrap "./build/bin/arches merge --out results/n512 results/n512.shard_*"
#
# (docs/scale_out.md explains the choices below.)
#SBATCH --job-name=arches-sweep
#SBATCH --array=0-11            # 12 tasks; scenarios/paper_n512.json has more chains, so each task runs several in turn
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1       # one chain at a time per task; raise it (and --jobs) to run a task's chains side by side
#SBATCH --time=24:00:00         # per task; an interrupted task is continued with --resume
#SBATCH --output=logs/%x_%A_%a.out

set -euo pipefail
SCENARIO=${SCENARIO:-scenarios/paper_n512.json}
OUT=${OUT:-results/n512}
i=$SLURM_ARRAY_TASK_ID
# The number of shards: the number of tasks in the array (here 12). Set SHARDS
# when re-running only some tasks (sbatch --array=5 --export=ALL,SHARDS=12 ...),
# where SLURM_ARRAY_TASK_COUNT would be 1.
n=${SHARDS:-$SLURM_ARRAY_TASK_COUNT}

# --resume: a re-queued or re-submitted task continues its own shard where it
# stopped (same bytes as an uninterrupted run); a new shard directory just starts.
./build/bin/arches run "$SCENARIO" --out "$OUT.shard_$i" --shard "$i/$n" \
    --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume --quiet

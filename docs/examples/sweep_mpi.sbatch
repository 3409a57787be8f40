#!/bin/bash
# A Gamma sweep as one MPI job: `arches_mpi` runs one chain (point, replica) per
# rank at a time (the next free chain goes to whichever rank finishes first) and rank 0
# merges the result into $OUT when every chain is done. Submit with:
#
#   mkdir -p logs && sbatch docs/examples/sweep_mpi.sbatch
#
# The ranks may sit on several nodes; $OUT and $OUT.ranks must be on a file
# system every node sees (shared home or scratch). docs/scale_out.md, "MPI: one
# chain per rank at a time", explains the choices below.
#SBATCH --job-name=arches-mpi
#SBATCH --ntasks=12             # 12 ranks; rank 0 hands out the chains (point, replica) one at a time
#SBATCH --cpus-per-task=1       # a chain runs on one core; more ranks than chains would idle
#SBATCH --time=24:00:00         # an interrupted job is continued by submitting it again (--resume)
#SBATCH --output=logs/%x_%j.out

set -euo pipefail
SCENARIO=${SCENARIO:-scenarios/paper_n512.json}
OUT=${OUT:-results/n512}

# Open MPI's mpirun reads the Slurm allocation (nodes, tasks) by itself. With a
# Slurm built with PMIx, `srun --mpi=pmix ./build/bin/arches_mpi run ...`
# works as well.
# --resume: a resubmitted job continues every rank's unfinished chain from its
# last checkpoint (with the same number of ranks), or does nothing if $OUT is
# already merged.
mpirun ./build/bin/arches_mpi run "$SCENARIO" --out "$OUT" --resume --quiet

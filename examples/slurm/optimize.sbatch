#!/bin/bash
# examples/slurm/optimize.sbatch - the gait optimiser on a Slurm cluster:
# build/optimize-mpi, one MPI rank per core, 48 ranks on 2 nodes for a
# population of 48 (one candidate per rank and generation, as Dorn et al.
# 2015 ran it on 48 nodes). docs/cluster.md explains the choices.
#
# Build once on the cluster (a login node, in the repository, shared file
# system; with environment modules e.g. `module load openmpi` first):
#     make mpi
# Submit from the repository:
#     sbatch examples/slurm/optimize.sbatch
# Submitting it again continues the search from its checkpoint (a job killed
# at its time limit loses at most the generation it was in). Change the
# search by editing ARGS before the first submission; a resumed search takes
# its search options from the checkpoint (docs/optimize.md).
#
#SBATCH --job-name=gait-optimize
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=24
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
#SBATCH --output=gait-optimize-%j.out
#SBATCH --requeue

set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"

OPT=${OPT:-build/optimize-mpi}
RUN=${RUN:-runs/level48}   # directory of this search's files
mkdir -p "$RUN"

# The search (see build/optimize-mpi --help). --pop: a multiple of the rank
# count keeps every rank busy; --restarts doubles it per restart (IPOP).
ARGS=(--from default --pop 48 --seed 1 --duration 10 --speed 1.5
      --restarts 2 --patience 150 --gens 2000 --max-evals 200000)
# Output and stopping (may be changed when the search is resumed).
OUT=(--out "$RUN/best.txt" --log "$RUN/log.csv" --checkpoint "$RUN/run.ckpt"
     --threads "${SLURM_CPUS_PER_TASK:-1}")

if [ -f "$RUN/run.ckpt" ]; then
    set -- --resume "$RUN/run.ckpt" "${OUT[@]}"
else
    set -- "${ARGS[@]}" "${OUT[@]}"
fi

# Open MPI's mpirun takes the ranks and nodes from the Slurm allocation.
# With --cpus-per-task=T > 1 (T threads per rank) each rank gets T cores.
# (Where Slurm and Open MPI are built with PMIx, `srun --mpi=pmix "$OPT" "$@"`
# launches the same job.)
mpirun --map-by "slot:PE=${SLURM_CPUS_PER_TASK:-1}" "$OPT" "$@"

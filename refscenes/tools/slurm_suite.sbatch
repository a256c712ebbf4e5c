#!/usr/bin/env bash
# A Slurm batch job (README.md, "Scaling out"): the reference suite compared across the nodes of a
# cluster — scenes dealt one per request to the ranks, costliest first — and then one converged
# reference frame rendered by all ranks together. Submit from the repository root after building
# (the build folder and the report folder must be on a file system every node sees):
#
#   sbatch refscenes/tools/slurm_suite.sbatch            # or: sbatch --nodes=8 … to change the size
#
# One rank per node, each with every core of its node (--threads 0: TBB takes them all): the
# ranks share scenes (compare suite) or tiles (render), and threads share a rank's part.
#SBATCH --job-name=spectral-suite
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=02:00:00
#SBATCH --output=spectral-suite-%j.log
set -euo pipefail
build=${BUILD:-build}
reports=${REPORTS:-reports}

# srun starts the ranks through PMIx (OpenMPI's launcher interface); `mpirun` inside the
# allocation works as well and reads the node list from Slurm.
srun --mpi=pmix "$build/bin/compare" suite refscenes -o "$reports" --threads 0
# A converged reference: 4096 samples per pixel of the Cornell box, tiles shared by every rank.
srun --mpi=pmix "$build/bin/spectral" render refscenes/cornell_box.json -o "$reports/cornell_reference.exr" \
  --spp 4096 --threads 0 --quiet

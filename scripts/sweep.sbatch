#!/usr/bin/env bash
# A rockfrac sweep as a Slurm job: the runs of SWEEP handed to the ranks of one MPI job
# (app/study/sweep_mpi.h, docs/scaling.md), srun as the launcher. Every node must see the
# repository's build and the output folder (a shared file system).
#
#   sbatch --ntasks=16 scripts/sweep.sbatch scenarios/sweeps/ensemble_brazilian.toml runs/ensemble/brazilian
#   sbatch --ntasks=16 scripts/sweep.sbatch SWEEP OUT --set run.threads=1 ...   # more rockfrac options
#
# One rank per task and one run at a time per rank, each run single-threaded (--cpus-per-task
# gives a run more threads: the sweep divides a rank's cores among its runs). A job that ends
# early (time limit, a node lost, scancel) is continued by submitting the same command: the
# complete runs are skipped, the interrupted ones resume their checkpoints. Afterwards:
#   build/app/rockfrac report runs/ensemble
#SBATCH --job-name=rockfrac-sweep
#SBATCH --ntasks=8
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
#SBATCH --output=rockfrac-sweep-%j.log
#SBATCH --signal=B:TERM@120
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch [--ntasks=N] scripts/sweep.sbatch SWEEP OUT [rockfrac sweep options]" >&2
  exit 2
fi
sweep="$1"; out="$2"; shift 2
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/..}"
rockfrac="${ROCKFRAC:-build/app/rockfrac}"

# srun starts the ranks with PMIx (Debian's OpenMPI is built with it); --kill-on-bad-exit
# ends the whole job when one rank dies, so that the next submission continues it.
srun --mpi=pmix --kill-on-bad-exit=1 "$rockfrac" sweep "$sweep" --out "$out" "$@"

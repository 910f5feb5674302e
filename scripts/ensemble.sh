#!/usr/bin/env bash
# The ensembles of issue 15 (docs/reproduction.md "Ensembles over microstructures"): both tests over several
# microstructures (polycrystal.seed), then the report with means and 95 % intervals.
#
#   bash scripts/ensemble.sh --small       # 4 seeds x 10, 50 /s at dx = 0.8 mm (16 runs, 14 min here)
#   bash scripts/ensemble.sh               # 8 seeds x 1, 50 /s at paper resolution (32 runs;
#                                          # docs/scaling.md: 81 min on 2 quiet cores)
#   bash scripts/ensemble.sh --mpi 8       # the same under `mpirun -np 8` (a machine or a cluster)
#   bash scripts/ensemble.sh --out DIR --jobs N --build DIR
# Run again after an interruption: complete runs are skipped, checkpoints resumed. The runs use
# a copy of the executable (DIR/.rockfrac), so that a rebuild during the study cannot change them.
set -euo pipefail
cd "$(dirname "$0")/.."

preset=ensemble
out=""
jobs=$(nproc)
ranks=0
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --small) preset=ensemble_small; shift ;;
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --mpi) ranks="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "ensemble.sh: unknown option '$1' (--help lists them)" >&2; exit 2 ;;
  esac
done
out="${out:-runs/$preset}"
source scripts/lib/study.sh
study_require_jobs ensemble.sh "$jobs"
[ "$ranks" = 0 ] || study_require_jobs ensemble.sh "$ranks"
rockfrac=$(study_frozen_binary "$build" "$out")

status=0
for test in brazilian ucs; do
  sweep="scenarios/sweeps/${preset}_${test}.toml"
  if [ "$ranks" -gt 0 ]; then
    mpirun -np "$ranks" "$rockfrac" sweep "$sweep" --out "$out/$test" --set run.threads=1 || status=$?
  else
    "$rockfrac" sweep "$sweep" --out "$out/$test" --jobs "$jobs" || status=$?
  fi
done
"$rockfrac" report "$out" --out "$out/report" || status=$?
exit $status

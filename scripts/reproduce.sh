#!/usr/bin/env bash
# Regenerate the paper's strain-rate study from nothing (issue 7, docs/reproduction.md):
# install what is missing, build, run the Brazilian disc and the compression block at every
# default strain rate (docs/engine.md §5.3) and at the quasi-static reference (0.1 /s) at the
# paper's resolution, then `rockfrac report` the figures and tables.
#
#   bash scripts/reproduce.sh [--preset default|paper] [--out DIR] [--jobs N] [--build DIR]
#                             [--set KEY=VALUE]...
#
#   --preset P   default: the shipped granite (calibrated Lac du Bonnet, tensile crack channel;
#                scenarios/sweeps/); paper: the paper's granite with UTSS damage alone
#                (scenarios/paper/sweeps/), the study as it was before issue 11
#   --out DIR    where the runs and the report go (default runs/reproduction, or
#                runs/reproduction_paper for --preset paper)
#   --jobs N     runs at the same time, one OpenMP thread each (default: nproc); when one
#                sweep is done, the other goes on with the freed cores as threads of its runs
#   --build DIR  build folder (default build)
#   --set K=V    passed to every run, e.g. --set lattice.spacing=1e-3 for a coarse study
#
# Re-running continues: a run whose summary.json says "complete" is kept, an interrupted one
# (Ctrl-C, a crash) is resumed from its checkpoint, so nothing done is lost. The runs are
# DIR/brazilian/<run>/ and DIR/ucs/<run>/ (logs DIR/brazilian.log, DIR/ucs.log); DIR/timings.md
# gets a row with the wall time of every call.
set -euo pipefail
cd "$(dirname "$0")/.."

preset=default
out=
jobs=$(nproc)
build=build
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) preset="$2"; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "reproduce.sh: unknown option '$1' (--help lists them)" >&2; exit 2 ;;
  esac
done
case "$preset" in
  default) sweeps=scenarios/sweeps; out="${out:-runs/reproduction}" ;;
  paper) sweeps=scenarios/paper/sweeps; out="${out:-runs/reproduction_paper}" ;;
  *) echo "reproduce.sh: --preset '$preset' is not one of: default, paper" >&2; exit 2 ;;
esac
source scripts/lib/study.sh
study_require_jobs reproduce.sh "$jobs"

start=$(date +%s)
bash scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j"$(nproc)" --target rockfrac   # the tests are not needed here
rockfrac=$(study_frozen_binary "$build" "$out")

# The two sweeps (scenarios/sweeps/*_reproduction.toml: the quasi-static reference, then
# the default rates) run side by side, each with half of --jobs and one thread per run. The
# sweep runner keeps complete runs, resumes interrupted ones and forwards Ctrl-C.
per_sweep=$(( jobs / 2 > 0 ? jobs / 2 : 1 ))
status=0
declare -A sweep_of   # pid -> test
start_sweep() {  # start_sweep TEST JOBS THREADS: one sweep in the background, log appended
  "$rockfrac" sweep "$sweeps/${1}_reproduction.toml" --out "$out/$1" \
    --jobs "$2" --set run.threads="$3" "${sets[@]}" >> "$out/$1.log" 2>&1 &
  sweep_of[$!]=$1
  echo "reproduce.sh: $1 sweep started ($2 at a time, $3 thread(s) each), log $out/$1.log"
}
for test in brazilian ucs; do : > "$out/$test.log"; start_sweep "$test" "$per_sweep" 1; done
trap 'kill -INT "${!sweep_of[@]}" 2>/dev/null; wait; exit 130' INT TERM
# When one sweep ends, the other's runs (usually its quasi-static reference, the longest run)
# would leave the freed cores idle: interrupt that sweep (its runs checkpoint) and start it again
# with the threads of both halves. A run resumes bit for bit on any thread count (docs/engine.md,
# determinism), so the results are the same; only the wall time drops.
widening=        # the test of the sweep interrupted to be widened, until it has stopped
widened=false
while [ ${#sweep_of[@]} -gt 0 ]; do
  rc=0
  wait -n -p ended "${!sweep_of[@]}" || rc=$?
  test=${sweep_of[$ended]}
  unset "sweep_of[$ended]"
  if [ "$test" = "$widening" ]; then
    widening=
    # 130: its runs checkpointed; 0: it ended before the signal reached a run.
    if [ "$rc" -eq 130 ]; then
      echo "reproduce.sh: widened" >> "$out/$test.log"   # the runs it skips below are this call's
      start_sweep "$test" "$per_sweep" $(( jobs / per_sweep ))
      continue
    fi
    [ "$rc" -eq 0 ] && continue
  fi
  [ "$rc" -ne 0 ] && status=$rc
  if [ "$widened" = false ] && [ "$rc" -eq 0 ] && [ ${#sweep_of[@]} -eq 1 ] && [ "$jobs" -ge 2 ]; then
    widened=true
    other=${!sweep_of[*]}
    widening=${sweep_of[$other]}
    echo "reproduce.sh: $test sweep done; the $widening sweep goes on with $(( jobs / per_sweep )) threads per run"
    kill -INT "$other"
  fi
done
trap - INT TERM

"$rockfrac" report "$out" --out "$out/report" || status=$?

total=$(( $(date +%s) - start ))
# One row per call, so a call that only kept complete runs does not hide the one that made them.
kept=$(for log in "$out"/brazilian.log "$out"/ucs.log; do
  if [ -f "$log" ]; then awk '/^reproduce.sh: widened/ { exit } /^skipped/ { n++ } END { print n + 0 }' "$log"; fi
done | awk '{ k += $1 } END { print k + 0 }')
if [ ! -f "$out/timings.md" ]; then
  {
    echo "# Reproduction wall times"
    echo
    echo "One row per call of scripts/reproduce.sh. Each run's own wall time is \`wall_seconds\` of its"
    echo "summary.json (report/strengths.md lists them)."
    echo
    echo "| finished (UTC) | machine | --jobs | whole call [s] (build, runs, report) | runs kept from earlier calls | exit |"
    echo "|---|---|---|---|---|---|"
  } > "$out/timings.md"
fi
echo "| $(date -u +%Y-%m-%dT%H:%MZ) | $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') | $jobs | $total | $kept of 12 | $status |" >> "$out/timings.md"
echo "reproduce.sh: done in $total s; report in $out/report (index: $out/report/README.md)"
exit "$status"

#!/usr/bin/env bash
# How the OpenMP threads' wait policy changes the step (docs/performance.md "OpenMP waits"):
# ROUNDS rounds; in each, every policy in turn runs `rockfrac bench SCENARIO --steps STEPS` on
# 2 threads, once alone and once as two copies side by side (4 solver threads on the cores: a
# shared machine, or a study running 2-thread runs side by side). One line per run on stdout:
#   round  policy  kind  load1  particle-steps/s
# then the median of each policy and kind. Policies: passive (OMP_WAIT_POLICY=passive, rockfrac's
# choice until 2026-12-24) and spin:N (GOMP_SPINCOUNT=N with the policy unset; rockfrac's default
# since then is N = 1000, app/cli/main.cpp).
#
#   bash tests/bench/openmp_wait_bench.sh [ROUNDS] [STEPS] [ROCKFRAC] [SCENARIO] [POLICIES...]
#   bash tests/bench/openmp_wait_bench.sh 3 600 build/app/rockfrac scenarios/brazilian.toml \
#       passive spin:300 spin:1000 spin:3000
set -euo pipefail
rounds=${1:-3}; steps=${2:-600}; rockfrac=${3:-build/app/rockfrac}
scenario=${4:-scenarios/brazilian.toml}
shift $(( $# < 4 ? $# : 4 ))
policies=("$@"); [ ${#policies[@]} -gt 0 ] || policies=(passive spin:1000)

bench() {  # POLICY: one bench run, prints its particle-steps/s
  local env=(OMP_WAIT_POLICY=passive)
  [[ $1 == spin:* ]] && env=(GOMP_SPINCOUNT="${1#spin:}")  # as rockfrac sets it itself
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "${env[@]}" "$rockfrac" bench "$scenario" \
    --steps "$steps" --set run.threads=2 2>&1 |
    sed -n 's/.*: \([0-9.e+]*\) particle-steps\/s.*/\1/p'
}

results=$(mktemp); trap 'rm -f "$results"' EXIT
for r in $(seq 1 "$rounds"); do
  for policy in "${policies[@]}"; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    echo "$r $policy alone $load $(bench "$policy")" | tee -a "$results"
    a=$(mktemp); bench "$policy" > "$a" & b=$(bench "$policy"); wait
    echo "$r $policy side_by_side $load $(cat "$a") $b" | tee -a "$results"; rm -f "$a"
  done
done
echo "median particle-steps/s (side by side: each of the two runs)"
python3 - "$results" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    f = line.split()
    rows.setdefault((f[1], f[2]), []).extend(float(v) for v in f[4:])
for (policy, kind), v in rows.items():
    print(f"{policy:12s} {kind:13s} {statistics.median(v):.3e}  (n = {len(v)}, {min(v):.3e}-{max(v):.3e})")
PY

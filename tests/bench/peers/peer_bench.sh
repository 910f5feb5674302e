#!/usr/bin/env bash
# Peer benchmark (issue 12): rockfrac's damaged paper disc against LAMMPS's bond-based
# peridynamics (PMB) on a disc of the same size, interleaved on the same machine.
#
#   bash tests/bench/peers/peer_bench.sh [--rounds N] [--steps N] [--build DIR] [--scenario FILE]
#
# FILE defaults to scenarios/paper/brazilian_paper.toml, the paper's disc that issue 12 measures
# (the default granite's scenarios/brazilian.toml adds the tensile crack channel's work).
# Each round runs, one after the other:
#   rockfrac bench FILE --steps N                                      (2 OpenMP threads)
#   mpirun -np 2 lmp -in tests/bench/peers/pmb_disc.in -var steps N   (2 MPI ranks)
#   rockfrac bench ... --set run.threads=1                             (1 thread)
# and prints the median over the rounds of particle-steps/s and of pair interactions per second,
# and the ratios. "Pair interactions" are directed neighbour entries evaluated per step:
# rockfrac: particles x neighbours within 2h (its bench prints the count, wall ghosts included);
# LAMMPS: atoms x bonds per atom (its full bond list). Both counts are read from each program's
# own output, not assumed.
#
# LAMMPS and OpenMPI come from Debian's packages (lammps, openmpi-bin); they are installed with
# apt-get when missing. The machine and date go with the numbers into docs/performance.md.
# openmpi-bin brings an mpicxx wrapper without MPI's headers; rockfrac's configure then leaves the
# MPI sweep out and says so (app/CMakeLists.txt; scripts/install-deps.sh --with-mpi adds the headers).
set -euo pipefail

rounds=3
steps=1000
build=build
scenario=scenarios/paper/brazilian_paper.toml
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --help|-h) sed -n '2,23p' "$0"; exit 0 ;;
    *) echo "peer_bench.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
rockfrac="$root/$build/app/rockfrac"
[[ -x "$rockfrac" ]] || { echo "peer_bench.sh: $rockfrac not found; build first (cmake --build $build --target rockfrac)" >&2; exit 2; }

if ! command -v lmp >/dev/null || ! command -v mpirun >/dev/null; then
  echo "peer_bench.sh: installing lammps and openmpi-bin from Debian's packages" >&2
  sudo_cmd=""; [[ $(id -u) -eq 0 ]] || sudo_cmd="sudo"
  $sudo_cmd apt-get install -y -q lammps openmpi-bin >/dev/null
fi
mpi_flags=(-np 2); [[ $(id -u) -eq 0 ]] && mpi_flags+=(--allow-run-as-root)

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# rockfrac: "  0.9933 s: 3.709e+06 particle-steps/s, ..." and "h = 1 dx: 10.91 neighbours per particle"
run_rockfrac() {  # $1 = threads; prints "particle_steps_per_s pairs_per_s"
  local out="$work/rockfrac_$1.txt"
  OMP_NUM_THREADS="$1" "$rockfrac" bench "$root/$scenario" --steps "$steps" \
    --set run.threads="$1" >"$out" 2>&1
  awk '/particle-steps\/s/ { for (i = 1; i <= NF; i++) if ($(i+1) ~ /^particle-steps/) ps = $i }
       /neighbours per particle/ { for (i = 1; i <= NF; i++) if ($(i+1) == "neighbours") nb = $i }
       END { if (ps == "" || nb == "") exit 1; printf "%.6g %.6g\n", ps, ps * nb }' "$out" ||
    { echo "peer_bench.sh: could not read rockfrac's output:" >&2; cat "$out" >&2; exit 1; }
}

# LAMMPS: "Loop time of 5.147 on 2 procs for 1000 steps with 12281 atoms", "bonds/atom = 11.82"
run_lammps() {  # prints "atom_steps_per_s pairs_per_s"
  local out="$work/lammps.txt"
  (cd "$work" && mpirun "${mpi_flags[@]}" lmp -in "$here/pmb_disc.in" -var steps "$steps" \
    -log none -screen "$out" >/dev/null 2>&1)
  awk '/^Loop time of/ { t = $4; n = $9; a = $12 }
       /bonds\/atom =/ { b = $3 }
       END { if (t == "" || b == "") exit 1; ps = n * a / t; printf "%.6g %.6g\n", ps, ps * b }' "$out" ||
    { echo "peer_bench.sh: could not read LAMMPS's output:" >&2; cat "$out" >&2; exit 1; }
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

: >"$work/r2"; : >"$work/lmp"; : >"$work/r1"
for ((round = 1; round <= rounds; round++)); do
  r2=$(run_rockfrac 2); lm=$(run_lammps); r1=$(run_rockfrac 1)
  echo "$r2" >>"$work/r2"; echo "$lm" >>"$work/lmp"; echo "$r1" >>"$work/r1"
  printf 'round %d: rockfrac 2 threads %s, LAMMPS PMB 2 ranks %s, rockfrac 1 thread %s (particle-steps/s, pairs/s)\n' \
    "$round" "$r2" "$lm" "$r1"
done

col() { awk -v c="$2" '{ print $c }' "$work/$1" | median; }
r2_ps=$(col r2 1); r2_pp=$(col r2 2); lm_ps=$(col lmp 1); lm_pp=$(col lmp 2); r1_ps=$(col r1 1)
echo
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "date: $(date -u +%Y-%m-%d), $rounds rounds of $steps steps, medians"
printf '%-34s %14s %14s\n' "" "particle-steps/s" "pairs/s"
printf '%-34s %14.4g %14.4g\n' "rockfrac, 2 threads" "$r2_ps" "$r2_pp"
printf '%-34s %14.4g %14.4g\n' "LAMMPS peri/pmb, 2 MPI ranks" "$lm_ps" "$lm_pp"
printf '%-34s %14.4g\n' "rockfrac, 1 thread" "$r1_ps"
awk -v a="$r2_ps" -v b="$lm_ps" -v c="$r2_pp" -v d="$lm_pp" -v e="$r1_ps" 'BEGIN {
  printf "rockfrac / LAMMPS: %.2f (particle-steps/s), %.2f (pairs/s); rockfrac 2 threads / 1 thread: %.2f\n",
         a / b, c / d, a / e }'

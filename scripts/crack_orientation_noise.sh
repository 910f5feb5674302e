#!/usr/bin/env bash
# The noise floor of issue 10's acceptance 3 (docs/discretisation.md, "How large a KS distance
# equivalent runs give"): the polycrystal block at 50 and 200 /s with the particle arrangement
# turned by 0 and -30 degrees (the acceptance's pair), and pairs whose arrangements point the same
# way to within 2 degrees or exactly (60 is -30 on a square lattice, which repeats every 90
# degrees), so that any difference between them is the sampling of grains by particles, not the
# lattice's direction; and, with SEEDS, other microstructures (polycrystal.seed), as is and turned.
#
#   scripts/crack_orientation_noise.sh [PRESET]
#     PRESET  default (the shipped discretisation, the default: square121, h = 1.21 dx,
#             C = 0.248), previous_default (square, h = 1.3 dx, C = 0.23, the default of
#             2026-12-24/25, as docs/discretisation.md's noise floor was measured) or paper (square,
#             h = dx, C = 0.3, with the default granite, as acceptance 3's "paper preset" column)
#             or square121_bl (the default with solver.kernel_correction = bonet_lok)
#   env: ROCKFRAC (default build/app/rockfrac), OUT (default runs/crack_orientation_noise),
#        RATES (default "200 50"), SEEDS (default "1 2 3"; "" for none), JOBS (default 1)
# About 3 minutes per rate and preset on 2 cores without seeds (the 50 /s block takes ~45 s a run,
# the 200 /s one ~5 s), 6 with them. Reruns skip a run whose summary.json is complete. Writes
# OUT/PRESET/report.md, one table per rate (scripts/crack_orientation_ks.py's columns).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/discretisation_presets.sh
source scripts/lib/run_commands.sh
preset="${1:-default}"
case "$preset" in
  default|previous_default|paper|square121|square121_bl) keys="$(preset_keys "$preset")" ;;
  *) echo "PRESET '$preset' is not one of: default, previous_default, paper, square121," \
          "square121_bl" >&2
     exit 2 ;;
esac
rockfrac="${ROCKFRAC:-build/app/rockfrac}"
out="${OUT:-runs/crack_orientation_noise}/$preset"
rates="${RATES:-200 50}"
seeds="${SEEDS-1 2 3}"
jobs="${JOBS:-1}"
angles="0 -30 60 -29 -31 1 -1"

# run name -> its keys beyond the preset's
run_keys() {
  case "$1" in
    rot*) echo "--set lattice.rotation_degrees=${1#rot}" ;;
    seed*_rot*) local s="${1#seed}"; echo "--set polycrystal.seed=${s%%_*} --set lattice.rotation_degrees=${1##*_rot}" ;;
  esac
}
names=()
for angle in $angles; do names+=("rot$angle"); done
for seed in $seeds; do names+=("seed${seed}_rot0" "seed${seed}_rot-30"); done

commands=()
for rate in $rates; do
  for name in "${names[@]}"; do
    dir="$out/ucs_$rate/$name"
    grep -qs '"status": "complete"' "$dir/summary.json" && continue
    commands+=("$rockfrac run scenarios/ucs_$rate.toml --no-render $keys $(run_keys "$name") --out $dir")
  done
done
run_commands "$jobs" "${commands[@]}"
mkdir -p "$out"

# the pairs: the acceptance's; the same direction of the lattice (exactly, or within 2 degrees);
# other microstructures as is and turned; and other microstructures against each other.
pairs=("rot0 rot-30" "rot-30 rot60" "rot-30 rot-29" "rot-30 rot-31" "rot-29 rot-31" "rot0 rot1"
       "rot0 rot-1" "rot1 rot-1")
for seed in $seeds; do pairs+=("seed${seed}_rot0 seed${seed}_rot-30"); done
previous=rot0
for seed in $seeds; do pairs+=("$previous seed${seed}_rot0"); previous="seed${seed}_rot0"; done

report="$out/report.md"
{
  echo "# Crack orientation: the acceptance pair and equivalent pairs ($preset)"
  for rate in $rates; do
    printf '\n## %s /s\n\n' "$rate"
    header=--header
    for pair in "${pairs[@]}"; do
      read -r a b <<< "$pair"
      python3 scripts/crack_orientation_ks.py $header "$out/ucs_$rate/$a" "$out/ucs_$rate/$b" "$a / $b"
      header=
    done
  done
} > "$report"
cat "$report"

#!/usr/bin/env bash
# The rotation test of issue 10 (docs/discretisation.md): the homogeneous compression block
# (scenarios/ucs_50.toml without the polycrystal) and the notched homogeneous tension plate
# (scenarios/tension_50.toml), with the particle arrangement rotated by 0, 15, 30 and 45
# degrees against the fixed specimen and load (lattice.rotation_degrees), for each
# discretisation preset; then a table of peak strength, its spread over the angles
# ((max - min) / mean) and the crack orientation (summary.json crack_orientation).
#
#   scripts/discretisation_study.sh [DX_MM] [PRESETS...]
#     DX_MM    lattice spacing in mm (default 1: 0.8 mm does not divide the 50 mm width of N1)
#     PRESETS  any of: paper square13 hexagonal13 blue_noise13 (default: these four), square121
#              (h = 1.21 dx, C = 0.248), square121_bl (square121 with bonet_lok),
#              default (the shipped discretisation: square121),
#              previous_default (square13 at the Courant number 0.23, the default of
#              2026-12-24/25), hexagonal_default (hexagonal13 at 0.23, the default of
#              2026-12-24's morning), and the
#              kernel options on hexagonal13: hexagonal13_rl (randles_libersky), hexagonal13_bl
#              (bonet_lok), hexagonal13_as (artificial stress 0.3; hexagonal13_as01: 0.1), hexagonal13_bl_as (both);
#              blue_noise13_rl
#   env: ROCKFRAC (default build/app/rockfrac), OUT (default runs/discretisation),
#        JOBS (runs at a time, default 2), ANGLES (default "0 15 30 45"),
#        GRANITE (paper, the default: the paper's feldspar with UTSS damage alone, as
#        docs/discretisation.md's first results were measured; or default: the shipped
#        granite's calibrated feldspar with the tensile crack channel, issue 11)
# Reruns skip a run whose summary.json says it is complete. Writes OUT/DX_MM/report.md.
set -euo pipefail
cd "$(dirname "$0")/.."
dx="${1:-1}"
shift || true
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(paper square13 hexagonal13 blue_noise13)
rockfrac="${ROCKFRAC:-build/app/rockfrac}"
out="${OUT:-runs/discretisation}/${dx}"
jobs="${JOBS:-2}"
angles="${ANGLES:-0 15 30 45}"
case "${GRANITE:-paper}" in
  paper) block="scenarios/paper/compression_block.toml --set loading.strain_rate=50"
         plate="scenarios/paper/tension_plate.toml --set loading.strain_rate=50" ;;
  default) block="scenarios/ucs_50.toml"; plate="scenarios/tension_50.toml" ;;
  *) echo "GRANITE='${GRANITE}' is not one of: paper, default" >&2; exit 2 ;;
esac

source scripts/lib/discretisation_presets.sh
source scripts/lib/run_commands.sh

# test name -> scenario and its own keys: the compression block homogeneous, as the issue asks,
# stopped at 1.5 x the strain of the peak (its 6 x would take 4 times as long); the tension
# plate with its own stops (3 x the peak strain or 0.1 x the peak load): at 1.5 x no particle
# had reached D >= 0.99 yet, so there was no crack to orient.
test_keys() {
  case "$1" in
    compression) echo "$block --set polycrystal.enabled=false --set polycrystal.homogeneous_mineral=feldspar --set stop.post_peak_strain_ratio=1.5" ;;
    tension) echo "$plate" ;;
  esac
}

commands=()
for test in compression tension; do
  for preset in "${presets[@]}"; do
    for angle in $angles; do
      dir="$out/$test/$preset/$angle"
      grep -qs '"status": "complete"' "$dir/summary.json" && continue
      commands+=("nice -n 10 $rockfrac run $(test_keys "$test") $(preset_keys "$preset") \
--set lattice.spacing=${dx}mm --set lattice.rotation_degrees=$angle \
--no-render --out $dir")
    done
  done
done
run_commands "$jobs" "${commands[@]}"
mkdir -p "$out"

python3 - "$out" "$dx" <<'PY'
import json, pathlib, statistics, sys
out, dx = pathlib.Path(sys.argv[1]), sys.argv[2]
lines = [f"# Rotation test at dx = {dx} mm", "",
         "| test | preset | angle [deg] | particles | strength [MPa] | crack angle to load [deg] (clusters) | particle-steps/s |",
         "|---|---|---|---|---|---|---|"]
spread = []
for test_dir in sorted(p for p in out.iterdir() if p.is_dir()):
    for preset_dir in sorted(p for p in test_dir.iterdir() if p.is_dir()):
        strengths = []
        for angle_dir in sorted((p for p in preset_dir.iterdir() if p.is_dir()), key=lambda p: float(p.name)):
            f = angle_dir / "summary.json"
            if not f.exists():
                lines.append(f"| {test_dir.name} | {preset_dir.name} | {angle_dir.name} | - | missing | - | - |")
                continue
            j = json.loads(f.read_text())
            s = j.get("strength_Pa") if j.get("status") == "complete" else None
            c = j.get("crack_orientation", {})
            a = c.get("mean_angle_to_load_axis_deg")
            pss = j.get("particle_steps_per_second")
            if s is not None: strengths.append(s / 1e6)
            lines.append(f"| {test_dir.name} | {preset_dir.name} | {angle_dir.name} | {j['particles']} | "
                         f"{'-' if s is None else f'{s/1e6:.2f}'} | "
                         f"{'-' if a is None else f'{a:.1f}'} ({len(c.get('cluster_sizes', []))}) | "
                         f"{'-' if pss is None else f'{pss:.3g}'} |")
        if len(strengths) >= 2:
            m = statistics.mean(strengths)
            spread.append(f"| {test_dir.name} | {preset_dir.name} | {len(strengths)} | {m:.2f} | "
                          f"{100 * (max(strengths) - min(strengths)) / m:.1f} % |")
lines += ["", "| test | preset | angles | mean strength [MPa] | (max - min) / mean |", "|---|---|---|---|---|"] + spread
(out / "report.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
PY

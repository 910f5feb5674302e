# shellcheck shell=bash
# The discretisation presets of scripts/discretisation_study.sh and scripts/crack_orientation_noise.sh
# (docs/discretisation.md); source it, do not run it.

# The h = 1.3 dx presets run at the paper's Courant number 0.3, as the studies of
# docs/discretisation.md before the first default change were measured; `default` is the
# shipped discretisation (scenarios/base/discretisation.toml: square121), `previous_default` and
# `hexagonal_default` the two defaults of 2026-12-24/25 at their Courant number 0.23.
# A preset's keys at the Courant number 0.23 (C h = 0.299 dx at h = 1.3 dx) for its 0.3.
at_courant_023() { preset_keys "$1" | sed 's/solver\.courant=0\.3$/solver.courant=0.23/'; }
preset_keys() {
  case "$1" in
    paper) echo "--set lattice.arrangement=square --set solver.smoothing_length_ratio=1 --set solver.courant=0.3" ;;
    square13) echo "--set lattice.arrangement=square --set solver.smoothing_length_ratio=1.3 --set solver.courant=0.3" ;;
    # h = 1.21 dx at C = 0.248 (C h = 0.300 dx, the paper's step): the zero-energy modes stiffest under compression
    # (scripts/lattice_modes.py, docs/discretisation.md "Why the zig-zag mode grows")
    square121) echo "--set lattice.arrangement=square --set solver.smoothing_length_ratio=1.21 --set solver.courant=0.248" ;;
    hexagonal13) echo "--set lattice.arrangement=hexagonal --set solver.smoothing_length_ratio=1.3 --set solver.courant=0.3" ;;
    # the default with the kernel-gradient correction of Bonet and Lok (1999), which meets every closed-form
    # check of docs/verification.md at the default discretisation
    square121_bl) echo "$(preset_keys square121) --set solver.kernel_correction=bonet_lok" ;;
    default) preset_keys square121 ;;
    previous_default) at_courant_023 square13 ;;
    hexagonal_default) at_courant_023 hexagonal13 ;;
    blue_noise13) echo "--set lattice.arrangement=blue_noise --set solver.smoothing_length_ratio=1.3 --set solver.courant=0.3" ;;
    blue_noise13_rl) echo "$(preset_keys blue_noise13) --set solver.kernel_correction=randles_libersky" ;;
    hexagonal13_rl) echo "$(preset_keys hexagonal13) --set solver.kernel_correction=randles_libersky" ;;
    hexagonal13_bl) echo "$(preset_keys hexagonal13) --set solver.kernel_correction=bonet_lok" ;;
    hexagonal13_as) echo "$(preset_keys hexagonal13) --set solver.artificial_stress=0.3" ;;
    hexagonal13_as01) echo "$(preset_keys hexagonal13) --set solver.artificial_stress=0.1" ;;
    hexagonal13_bl_as) echo "$(preset_keys hexagonal13_bl) --set solver.artificial_stress=0.3" ;;
    *) echo "unknown preset '$1'" >&2; exit 2 ;;
  esac
}

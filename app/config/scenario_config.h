// The full configuration of a rockfrac run: the engine's SimulationConfig plus what the
// app does with it (name, outputs, stop criteria, threads).
//
// Plain data with defaults, like engine/config.h. Key names, units, ranges, live/restart
// flags and provenance live in one table, app/config_schema.cpp; docs/scenarios.md is
// generated from it. All quantities are SI.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/config/render_fields.h"
#include "engine/config.h"

namespace rockfrac::app {

struct ScenarioInfo {
  std::string name;         // run name, used for output folders; defaults to the file stem
  std::string description;  // free text, shown by `rockfrac check` and in the overlay
  bool operator==(const ScenarioInfo&) const = default;
};

// Per-particle fields that can be drawn, in the order of app/config/render_fields.h. Scalars
// are coloured through a range; mineral is categorical.
#define ROCKFRAC_RENDER_FIELD_ENUMERATOR(id, ...) id,
enum class RenderField { ROCKFRAC_RENDER_FIELDS(ROCKFRAC_RENDER_FIELD_ENUMERATOR) };
#undef ROCKFRAC_RENDER_FIELD_ENUMERATOR
#define ROCKFRAC_COUNT_RENDER_FIELD(...) +1
inline constexpr int render_field_count = 0 ROCKFRAC_RENDER_FIELDS(ROCKFRAC_COUNT_RENDER_FIELD);
#undef ROCKFRAC_COUNT_RENDER_FIELD

// Colour range of a scalar field: fitted to each frame's data, or fixed [min, max] (SI).
struct ColourRange {
  bool automatic = true;
  double min = 0.0;
  double max = 1.0;
  bool operator==(const ColourRange&) const = default;
};

// How a field is coloured: a palette of categories, or a colour map over a range (diverging:
// symmetric about 0).
enum class RenderFieldKind { category, sequential, diverging };

// One row of app/config/render_fields.h.
struct RenderFieldInfo {
  std::string_view name;      // "damage", ...
  std::string_view label;     // "damage D", "sigma_yy", ...
  std::string_view unit;      // SI unit of the values: "Pa", "m/s", "" (dimensionless)
  std::string_view key_unit;  // unit of colour.<name>.min/max: "MPa", ...
  RenderFieldKind kind;
  ColourRange default_range;     // SI
  std::string_view description;  // for docs/scenarios.md
};
const std::array<RenderFieldInfo, render_field_count>& render_fields();
const RenderFieldInfo& render_field_info(RenderField field);

std::string_view render_field_name(RenderField field);
std::optional<RenderField> render_field_from_name(std::string_view name);
// Whether a field is drawn through a colour range (every field but mineral).
bool is_scalar_field(RenderField field);

// How frames are spaced: by simulated time, or by nominal strain (equal strain increments
// make frames comparable across strain rates).
enum class FrameSchedule { strain, time };

struct OutputConfig {
  FrameSchedule frame_every = FrameSchedule::strain;
  double frame_strain_interval = 1.0e-4;  // nominal strain between frames [-]
  double frame_time_interval = 1.0e-5;    // simulated time between frames [s]
  int image_width = 1024;                 // [px], even (ffmpeg yuv420p)
  int image_height = 1024;                // [px], even
  std::vector<RenderField> fields = {RenderField::damage, RenderField::mineral};
  std::array<ColourRange, render_field_count> colour = default_colour_ranges();
  bool overlay = true;              // the Dear ImGui overlay on every frame
  int vtk_every = 0;                // write VTK every N frames; 0 = off
  bool animation = true;            // encode the frames to a video at the end (ffmpeg)
  double animation_fps = 15.0;      // frames per second of animation.mp4 / .gif
  int curve_rows_per_frame = 10;    // rows of curves.csv per frame (the last at the frame's end)
  int checkpoint_every = 10;        // frames between checkpoints; 0 = only at the end and on Ctrl-C
  double checkpoint_minutes = 5.0;  // also checkpoint after this much wall time [min]; 0 = off

  static std::array<ColourRange, render_field_count> default_colour_ranges();
  const ColourRange& range(RenderField f) const { return colour[static_cast<int>(f)]; }
  bool operator==(const OutputConfig&) const = default;
};

// Stop criteria of the app; the loading criteria (post-peak force drop, nominal strain) are
// in LoadingConfig. 0 switches a criterion off.
struct StopConfig {
  double end_time = 0.0;       // simulated time [s]
  std::int64_t max_steps = 0;  // leap-frog steps
  bool operator==(const StopConfig&) const = default;
};

// What the loop measures besides the every-step platen probes (docs/usage.md "Probes").
struct ProbeConfig {
  // The first visible crack: the largest connected set of particles with D >= crack_damage
  // (engine/analysis.h largest_crack) reaches crack_particles, checked every
  // crack_check_every steps (at steps divisible by it, so resumed runs check the same steps).
  int crack_particles = 5;
  int crack_check_every = 20;
  double crack_damage = 0.99;       // [docs/materials.md §1.5: D >= 0.99 means cracked]
  int fragment_min_particles = 10;  // fragments of the summary count from this size up
  // The first gap (the paper's "blank areas formed by particle separations"): a connected set
  // of gap_pairs neighbour pairs whose separation grew by more than gap_opening dx (engine/
  // analysis.h find_gaps), checked with the crack. [DEFAULT: 0.02 dx = 8 um at the paper's
  // dx = 0.4 mm, about the critical opening w_c = 2 G_f / f_t of the default granite's
  // feldspar (7.1 um), where a crack band is traction-free; 4-20 x the elastic stretch of a
  // pair at the peak; docs/tensile_rates.md. Before issue 11's choice: 0.1 dx. P: at least 5]
  double gap_opening = 0.02;
  int gap_pairs = 5;
  // The damage onset: the first onset_particles particles with D > 0 (engine/analysis.h
  // damage_onset), checked every step until found [DEFAULT: issue 11 acceptance 3].
  int onset_particles = 50;
  bool operator==(const ProbeConfig&) const = default;
};

struct RunSettings {
  int threads = 0;  // OpenMP threads; 0 = the OpenMP default (all cores)
  bool operator==(const RunSettings&) const = default;
};

struct ScenarioConfig {
  ScenarioInfo scenario;
  SimulationConfig simulation;
  OutputConfig output;
  StopConfig stop;
  ProbeConfig probes;
  RunSettings run;
  bool operator==(const ScenarioConfig&) const = default;
};

// Names of the three minerals of the default table ("feldspar", "quartz", "biotite"), in
// engine order; scenario keys address minerals by these names.
std::vector<std::string> mineral_names();

}  // namespace rockfrac::app

#include "app/run/run_summary.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/cli/requests.h"
#include "app/config/config_schema.h"
#include "app/config/scenario.h"
#include "app/sys/atomic_file.h"
#include "engine/probes.h"

namespace rockfrac::app {

namespace {

using Json = nlohmann::ordered_json;

const char* test_name(LoadingTest t) {
  switch (t) {
    case LoadingTest::none:
      return "none";
    case LoadingTest::brazilian:
      return "brazilian";
    case LoadingTest::ucs:
      return "ucs";
    case LoadingTest::tension:
      return "tension";
  }
  return "none";
}

// null for NaN and infinities (JSON has no such numbers)
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json config_object(const ScenarioConfig& c) {
  Json object = Json::object();
  for (const Param& p : schema()) {
    const ParamValue v = p.get(c);
    std::visit([&](const auto& value) { object[p.key] = value; }, v);
  }
  return object;
}

// The first crack, the fragments and the crack orientation of summary.json.
void add_crack_fields(Json& j, const RunSummaryInputs& in) {
  const ScenarioConfig& c = *in.config;
  const Model& m = *in.model;
  const TrackerState& t = *in.tracker;
  const bool peak = t.peak.step >= 0;
  const CrackRecord& crack = t.first_crack;
  j["first_crack_time_s"] = crack.found ? Json(crack.time) : Json(nullptr);
  j["first_crack_nominal_strain"] = crack.found ? Json(crack.nominal_strain) : Json(nullptr);
  j["first_crack_force_N_per_m"] = crack.found ? Json(crack.force) : Json(nullptr);
  j["first_crack_fraction_of_peak"] = number(first_crack_fraction_of_peak(t));
  j["first_crack_before_peak"] =
      crack.found && peak ? Json(crack.step <= t.peak.step) : Json(nullptr);
  j["first_crack_particles"] = crack.found ? Json(crack.particles) : Json(nullptr);
  j["first_crack_criterion"] = {{"particles", c.probes.crack_particles},
                                {"damage", c.probes.crack_damage},
                                {"check_every_steps", c.probes.crack_check_every}};
  j["fragments"] = {{"count", in.fragments.fragments},
                    {"largest", in.fragments.largest},
                    {"sizes", in.fragments.sizes},
                    {"particles_in_fragments", in.fragments.particles_in_fragments},
                    {"min_particles", in.fragment_min_particles}};
  const CrackOrientation cracks = crack_orientation(m, *in.state, c.probes.crack_damage);
  j["crack_orientation"] = {
      {"mean_angle_to_load_axis_deg", number(cracks.mean_angle_to_load_degrees)},
      {"angles_to_load_axis_deg", cracks.angles_to_load_degrees},
      {"cluster_sizes", cracks.sizes},
      {"particles", cracks.particles},
      {"definition", "principal axis of each cluster of particles with D >= the crack damage "
                     "(joined within 1.5 dx, >= 3 particles) at their reference positions; "
                     "angle to the load axis y, 90 = normal to the load; mean weighted by "
                     "cluster size (engine/analysis.h)"}};
  const CrackPlanes planes = crack_planes(m, *in.state, c.probes.crack_damage);
  j["crack_planes"] = {
      {"particles", planes.particles},
      {"mean_angle_to_load_axis_deg", number(planes.mean_angle_to_load_degrees)},
      {"fraction_within_20_deg", planes.fraction_within_20_degrees},
      {"largest_span_over_height", planes.largest_span_over_height},
      {"histogram_5_deg", planes.histogram},
      {"definition", "tensile cracks of utss_tensile_damage (d_t >= the crack damage) by their "
                     "own crack normals: plane angle acos(|n_x|) to the load axis y, 0 = axial; "
                     "mean over the particles (length-weighted, each ~dx of crack); span of the "
                     "largest connected set over the sample height; particles per 5-degree bin "
                     "[5k, 5k + 5), 90 in the last (engine/analysis.h)"}};
}

// The contact measures of issue 11: the first gap, the damage onset and its centroid, the
// platen force balance up to the peak, and the Brazilian contact.
void add_contact_fields(Json& j, const RunSummaryInputs& in) {
  const ScenarioConfig& c = *in.config;
  const TrackerState& t = *in.tracker;
  const bool peak = t.peak.step >= 0;
  const CrackRecord& gap = t.first_gap;
  j["first_gap_time_s"] = gap.found ? Json(gap.time) : Json(nullptr);
  j["first_gap_fraction_of_peak"] = number(first_gap_fraction_of_peak(t));
  j["first_gap_before_peak"] = gap.found && peak ? Json(gap.step <= t.peak.step) : Json(nullptr);
  j["first_gap_pairs"] = gap.found ? Json(gap.particles) : Json(nullptr);
  j["first_gap_criterion"] = {{"pairs", c.probes.gap_pairs},
                              {"opening_fraction_of_dx", c.probes.gap_opening},
                              {"check_every_steps", c.probes.crack_check_every}};
  const OnsetRecord& o = t.onset;
  j["damage_onset"] = {
      {"particles", o.found ? Json(o.particles) : Json(nullptr)},
      {"fraction_of_peak", number(onset_fraction_of_peak(t))},
      {"time_s", o.found ? Json(o.time) : Json(nullptr)},
      {"centroid_m", o.found ? Json::array({o.x, o.y}) : Json(nullptr)},
      {"centroid_distance_over_width", o.found ? Json(o.distance_over_width) : Json(nullptr)}};
  j["platen_imbalance_to_peak"] = number(platen_imbalance_to_peak(t));
  const LoadingConfig& l = c.simulation.loading;
  j["brazilian_contact"] = l.brazilian_contact == BrazilianContact::curved_jaws ? "curved_jaws"
                           : l.brazilian_contact == BrazilianContact::flattened ? "flattened"
                                                                                : "flat";
  j["strength_factor"] = in.model->strength_factor;
}

// E of the compression (or tension) test: engine/analysis.h loading_modulus of the platen
// stress over the nominal strain (20 to 50 % of the peak, docs/materials.md §7.6); NaN for
// the disc (2 P / (pi D) over the nominal strain is no modulus) and without curve rows.
double loading_modulus_of(const RunSummaryInputs& in) {
  if (in.curves == nullptr || in.model->test == LoadingTest::brazilian ||
      in.model->test == LoadingTest::none)
    return NAN;
  std::vector<double> strain, stress;
  for (const CurveRow& row : *in.curves) {
    strain.push_back(row.nominal_strain);
    stress.push_back(row.stress_average);
  }
  return loading_modulus(strain, stress);
}

}  // namespace

std::string run_summary_json(const RunSummaryInputs& in, bool compact) {
  const ScenarioConfig& c = *in.config;
  const Model& m = *in.model;
  const TrackerState& t = *in.tracker;
  const bool peak = t.peak.step >= 0;
  Json j;
  j["scenario"] = c.scenario.name;
  j["description"] = c.scenario.description;
  j["scenario_file"] = in.scenario_file;
  j["test"] = test_name(m.test);
  j["status"] = in.status;
  j["stop_reason"] = stop_reason_name(t.stop);
  j["strain_rate_per_s"] = c.simulation.loading.strain_rate;
  j["particles"] = m.particle_count;
  j["spacing_m"] = m.spacing;
  j["smoothing_length_m"] = m.smoothing_length;
  j["steps"] = in.state->step;
  j["dt_s"] = m.dt;
  j["time_s"] = in.state->time;
  j["frames"] = in.frames;
  j["peak_force_N_per_m"] = peak ? Json(t.peak.force) : Json(nullptr);
  j["strength_Pa"] = peak ? Json(t.peak.stress) : Json(nullptr);
  j["strength_formula"] = m.test == LoadingTest::brazilian
                              ? (m.strength_factor == 1.0 ? "2 P_max / (pi D), D = loaded width"
                                                          : "k 2 P_max / (pi D), D = loaded "
                                                            "width, k = strength_factor")
                          : m.test == LoadingTest::ucs || m.test == LoadingTest::tension
                              ? "P_max / W"
                              : "none";
  j["loaded_width_m"] = m.loaded_width;
  j["nominal_length_m"] = m.nominal_length;
  j["time_of_peak_s"] = peak ? Json(t.peak.time) : Json(nullptr);
  j["nominal_strain_at_peak"] = peak ? Json(t.peak.nominal_strain) : Json(nullptr);
  j["mean_pressure_at_peak_Pa"] = peak ? Json(t.peak.mean_pressure) : Json(nullptr);
  j["strain_rate_at_peak_per_s"] = peak ? Json(t.peak.strain_rate) : Json(nullptr);
  j["loading_modulus_Pa"] = number(loading_modulus_of(in));
  add_crack_fields(j, in);
  add_contact_fields(j, in);
  j["damaged_fraction"] = damaged_fraction(*in.state, c.probes.crack_damage);
  j["state_hash"] = hash_hex(state_hash(*in.state));
  j["wall_seconds"] = in.wall_seconds;
  j["particle_steps_per_second"] =
      in.stepping_seconds > 0 ? Json(static_cast<double>(m.particle_count) *
                                     static_cast<double>(in.session_steps) / in.stepping_seconds)
                              : Json(nullptr);
  j["threads"] = in.threads;
  j["sessions"] = in.sessions;
  j["version"] = version_text();
  if (in.failure) {
    const StepFailure& f = *in.failure;
    j["error"] = {
        {"stage", f.stage}, {"particle", f.particle}, {"specimen_particle", f.specimen_particle},
        {"x0_m", f.x0},     {"y0_m", f.y0},           {"step", f.step},
        {"time_s", f.time}, {"message", f.message}};
  } else if (!in.error.empty()) {
    j["error"] = {{"message", in.error}};
  }
  j["outputs"] = in.outputs;
  j["checkpoint_frame"] = in.checkpoint_frame >= 0 ? Json(in.checkpoint_frame) : Json(nullptr);
  j["config"] = config_object(c);
  j["config_toml"] = dump_config(c);
  return (compact ? j.dump() : j.dump(2)) + "\n";
}

namespace {

// Overwrites the first bytes of `fd` with `text` and spaces up to `length`, the file's
// length: no block is added, so a full disk cannot refuse it. errno is set on failure.
bool overwrite_keeping_length(int fd, std::string text, std::size_t length) {
  text.resize(length, ' ');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n =
        ::pwrite(fd, text.data() + done, text.size() - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return ::fsync(fd) == 0;
}

// The in-place fallback of write_run_summary; "" or why it failed.
std::string write_summary_in_place(const std::filesystem::path& file, const RunSummaryInputs& in) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return "no summary.json to write over (" + std::string(std::strerror(errno)) + ")";
  struct stat info {};
  std::string problem;
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    problem = "summary.json is not a regular file";
  } else {
    const auto length = static_cast<std::size_t>(info.st_size);
    std::string text = run_summary_json(in);
    if (text.size() > length) text = run_summary_json(in, true);
    if (text.size() > length)
      problem = "the summary (" + std::to_string(text.size()) + " B) does not fit in the " +
                std::to_string(length) + " B of the old one";
    else if (!overwrite_keeping_length(fd, text, length))
      problem = std::strerror(errno);
  }
  ::close(fd);
  return problem;
}

}  // namespace

SummaryWrite write_run_summary(const std::filesystem::path& file, const RunSummaryInputs& in) {
  SummaryWrite result;
  std::string text = run_summary_json(in);
  if (in.status == "running") text += std::string(summary_reserve_bytes, ' ') + "\n";
  try {
    write_file_atomically(file, text);
    result.written = true;
    return result;
  } catch (const OutputError& e) {
    // the reason only: the writer's message names its temporary file, which is gone
    const std::string what = e.what();
    const auto colon = what.rfind(": ");
    result.error = colon == std::string::npos ? what : what.substr(colon + 2);
  }
  const std::string in_place = write_summary_in_place(file, in);
  if (in_place.empty()) {
    result.written = result.in_place = true;
  } else {
    result.error += "; in place: " + in_place;
  }
  return result;
}

RunResult read_run_summary(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  try {
    const Json j = Json::parse(in);
    auto real = [&](const char* key) {
      const Json& v = j.at(key);
      return v.is_null() ? NAN : v.get<double>();
    };
    RunResult r;
    r.scenario = j.at("scenario").get<std::string>();
    r.test = j.at("test").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.stop_reason = j.at("stop_reason").get<std::string>();
    r.config_toml = j.at("config_toml").get<std::string>();
    r.strain_rate = real("strain_rate_per_s");
    r.peak_force = real("peak_force_N_per_m");
    r.strength = real("strength_Pa");
    r.time_of_peak = real("time_of_peak_s");
    r.nominal_strain_at_peak = real("nominal_strain_at_peak");
    r.strain_rate_at_peak = real("strain_rate_at_peak_per_s");
    r.first_crack_time = real("first_crack_time_s");
    r.first_crack_fraction = real("first_crack_fraction_of_peak");
    r.has_first_crack = !j.at("first_crack_time_s").is_null();
    r.first_crack_before_peak = r.has_first_crack && j.at("first_crack_before_peak").get<bool>();
    r.mean_pressure_at_peak = real("mean_pressure_at_peak_Pa");
    // issue 11's measures; null in a summary written before them
    auto optional_real = [&](const Json& object, const char* key) {
      return object.contains(key) && !object.at(key).is_null() ? object.at(key).get<double>() : NAN;
    };
    r.first_gap_fraction = optional_real(j, "first_gap_fraction_of_peak");
    r.platen_imbalance = optional_real(j, "platen_imbalance_to_peak");
    r.loading_modulus = optional_real(j, "loading_modulus_Pa");
    if (j.contains("damage_onset")) {
      r.onset_fraction = optional_real(j.at("damage_onset"), "fraction_of_peak");
      r.onset_distance = optional_real(j.at("damage_onset"), "centroid_distance_over_width");
    }
    const Json& fragments = j.at("fragments");
    r.fragments = fragments.at("count").get<int>();
    r.fragment_sizes = fragments.at("sizes").get<std::vector<int>>();
    r.fragment_min_particles = fragments.at("min_particles").get<int>();
    r.particles = j.at("particles").get<std::int64_t>();
    r.steps = j.at("steps").get<std::int64_t>();
    r.spacing = real("spacing_m");
    r.dt = real("dt_s");
    r.loaded_width = real("loaded_width_m");
    r.wall_seconds = real("wall_seconds");
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + " is not a rockfrac summary: " + e.what());
  }
}

}  // namespace rockfrac::app

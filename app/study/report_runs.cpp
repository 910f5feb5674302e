#include "app/study/report_runs.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "app/config/scenario.h"
#include "app/run/checkpoint.h"
#include "app/run/frame_files.h"
#include "app/run/frame_schedule.h"
#include "app/run/frame_views.h"
#include "engine/analysis.h"
#include "engine/specimen/specimen.h"

namespace rockfrac::app {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> run_folders(const fs::path& dir) {
  std::vector<fs::path> found;
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such folder");
  // Linked folders are followed (a study assembled from links to runs made elsewhere); the
  // depth limit stops a link cycle.
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink);
       it != fs::recursive_directory_iterator(); ++it) {
    if (it.depth() > 2) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->path().filename() == "summary.json")
      found.push_back(it->path().parent_path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// frames/damage_NNNNN.png with the time at each frame's end: frame k ends after
// min(k * steps_per_frame, steps) steps of the fixed dt (app/run/frame_schedule.h).
std::vector<RunFrame> damage_frames(const fs::path& dir, const RunResult& r,
                                    const ScenarioConfig& config) {
  const std::int64_t per_frame = steps_per_frame(config, r.dt);
  std::vector<RunFrame> frames;
  const fs::path folder = dir / "frames";
  if (!fs::is_directory(folder)) return frames;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("damage_", 0) != 0 || entry.path().extension() != ".png") continue;
    RunFrame f;
    f.png = entry.path();
    f.index = static_cast<int>(numbered_file_frame(name));
    if (f.index < 0) continue;  // not damage_NNNNN.png
    f.time = static_cast<double>(std::min<std::int64_t>(f.index * per_frame, r.steps)) * r.dt;
    frames.push_back(f);
  }
  std::sort(frames.begin(), frames.end(),
            [](const RunFrame& a, const RunFrame& b) { return a.index < b.index; });
  return frames;
}

// max |P_top - P_bot| / P_max over the rows up to the peak, and over those up to the first
// that reaches rising_branch_fraction of P_max.
void measure_curves(const std::vector<CurveRow>& curves, const RunResult& r, ReportRun& run) {
  bool rising = true;
  for (const CurveRow& row : curves) {
    if (row.time > r.time_of_peak) break;
    const double mismatch = std::abs(row.force_top - row.force_bottom) / r.peak_force;
    run.platen_force_mismatch = std::max(run.platen_force_mismatch, mismatch);
    if (rising) run.rising_branch_mismatch = std::max(run.rising_branch_mismatch, mismatch);
    rising = rising && row.force_average < rising_branch_fraction * r.peak_force;
  }
  for (const CurveRow& row : curves)
    if (row.any_damage_fraction * static_cast<double>(r.particles) >= damage_onset_particles - 0.5) {
      run.damage_onset_fraction = row.force_average / r.peak_force;
      run.damage_onset_before_peak = row.time <= r.time_of_peak;
      break;
    }
}

// The fractions of particles with field >= cracked_damage within platen_zone_depth of the
// top-most or bottom-most particle (first) and elsewhere (second).
std::pair<double, double> platen_zone_shares(const State& s, const std::vector<double>& field) {
  const double y_top = *std::max_element(s.y.begin(), s.y.end());
  const double y_bottom = *std::min_element(s.y.begin(), s.y.end());
  std::size_t zone = 0, zone_hits = 0, hits = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool in_zone = s.y[i] > y_top - platen_zone_depth || s.y[i] < y_bottom + platen_zone_depth;
    const bool hit = field[i] >= cracked_damage;
    zone += in_zone;
    zone_hits += in_zone && hit;
    hits += hit;
  }
  const std::size_t rest = s.size() - zone;
  return {zone ? static_cast<double>(zone_hits) / static_cast<double>(zone) : 0.0,
          rest ? static_cast<double>(hits - zone_hits) / static_cast<double>(rest) : 0.0};
}

void measure_final_state(const State& s, const RunResult& r, ReportRun& run) {
  const std::size_t n = s.size();
  if (n == 0) return;
  std::tie(run.platen_zone_cracked, run.interior_cracked) = platen_zone_shares(s, s.damage);
  std::tie(run.platen_zone_crushed, run.interior_crushed) =
      platen_zone_shares(s, crushing_damage(s, run.config.simulation.solver.material));
  double x_mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) x_mean += s.x[i] / static_cast<double>(n);

  const Components c = fragment_components(s, r.spacing, cracked_damage);
  std::vector<int> order(c.size.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return c.size[a] > c.size[b]; });
  for (int k : order)
    run.main_fragments += c.size[k] >= main_fragment_share * static_cast<double>(n);
  if (r.test == "brazilian" && run.main_fragments >= 2) {
    std::vector<double> centroid(c.size.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i)
      if (c.label[i] >= 0) centroid[c.label[i]] += s.x[i] / c.size[c.label[i]];
    run.split_along_loaded_diameter =
        (centroid[order[0]] - x_mean) * (centroid[order[1]] - x_mean) < 0.0;
  }
}

ReportRun load_run(const fs::path& dir) {
  ReportRun run;
  run.dir = dir;
  run.summary = read_run_summary(dir / "summary.json");
  const fs::path checkpoint = dir / "checkpoint.bin";
  if (!fs::exists(checkpoint))
    throw std::runtime_error(dir.string() + ": no checkpoint.bin (the report reads the curves and "
                             "the final state from it)");
  RunCheckpoint cp = read_checkpoint(checkpoint);
  run.curves = std::move(cp.curves);
  run.config = load_scenario_text(run.summary.config_toml, (dir / "summary.json").string()).config;
  const ScenarioConfig& config = run.config;
  // The specimen is built again (seconds at most) for the exact frame geometry.
  const Model model = build_model(config.simulation, build_specimen(config.simulation));
  run.tile_area = specimen_pixels(model, config);
  run.damage_frames = damage_frames(dir, run.summary, config);
  if (std::isfinite(run.summary.peak_force) && run.summary.peak_force > 0)
    measure_curves(run.curves, run.summary, run);
  measure_final_state(cp.state, run.summary, run);
  return run;
}

}  // namespace

std::vector<TestSeries> load_report_runs(const fs::path& dir) {
  std::map<std::string, std::vector<ReportRun>> by_test;
  for (const fs::path& folder : run_folders(dir)) {
    ReportRun run = load_run(folder);
    by_test[run.summary.test].push_back(std::move(run));
  }
  if (by_test.empty())
    throw std::runtime_error(dir.string() + ": no run folders (summary.json) found up to two "
                             "levels below it");
  std::vector<TestSeries> series;
  for (auto& [test, runs] : by_test) series.push_back(make_series(test, std::move(runs)));
  return series;
}

TestSeries make_series(const std::string& test, std::vector<ReportRun> runs) {
  std::stable_sort(runs.begin(), runs.end(), [](const ReportRun& a, const ReportRun& b) {
    return a.summary.strain_rate < b.summary.strain_rate;
  });
  TestSeries s;
  s.test = test;
  std::size_t first_dynamic = 0;
  // The lowest rate is the quasi-static reference when it is at most a tenth of the next and
  // at least two dynamic rates remain: with two rates only (an ensemble of 1 and 50 /s) the
  // lower one is the paper's normalisation ("DIF (lowest)"), and the rate checks need both.
  if (runs.size() >= 3 &&
      runs[0].summary.strain_rate <= 0.1 * runs[1].summary.strain_rate * (1 + 1e-9)) {
    s.reference = std::move(runs[0]);
    first_dynamic = 1;
  }
  for (std::size_t k = first_dynamic; k < runs.size(); ++k) s.dynamic.push_back(std::move(runs[k]));
  return s;
}

std::vector<const ReportRun*> TestSeries::all_runs() const {
  std::vector<const ReportRun*> runs;
  if (reference) runs.push_back(&*reference);
  for (const ReportRun& r : dynamic) runs.push_back(&r);
  return runs;
}

const TestSeries* find_series(const std::vector<TestSeries>& all, const std::string& test) {
  for (const TestSeries& s : all)
    if (s.test == test) return &s;
  return nullptr;
}

DifValues dif_of(const TestSeries& series, const ReportRun& run) {
  DifValues d;
  const RunResult& r = run.summary;
  if (const ReportRun* low = series.lowest()) {
    d.strength_by_lowest = r.strength / low->summary.strength;
    d.pressure_by_lowest = r.mean_pressure_at_peak / low->summary.mean_pressure_at_peak;
  }
  if (series.reference) {
    d.strength_by_reference = r.strength / series.reference->summary.strength;
    d.pressure_by_reference = r.mean_pressure_at_peak / series.reference->summary.mean_pressure_at_peak;
  }
  return d;
}

std::string rate_text(double rate) {
  std::ostringstream s;
  s << std::setprecision(3) << rate << " /s";
  return s.str();
}

double force_at(const std::vector<CurveRow>& curves, double t) {
  if (curves.empty()) return NAN;
  auto after = std::lower_bound(curves.begin(), curves.end(), t,
                                [](const CurveRow& row, double time) { return row.time < time; });
  if (after == curves.begin()) return after->force_average;
  if (after == curves.end()) return curves.back().force_average;
  const CurveRow& a = *(after - 1);
  const CurveRow& b = *after;
  const double w = b.time > a.time ? (t - a.time) / (b.time - a.time) : 1.0;
  return a.force_average + w * (b.force_average - a.force_average);
}

std::vector<RunFrame> sequence_frames(const ReportRun& run, int count) {
  const std::vector<RunFrame>& all = run.damage_frames;
  if (all.empty() || count <= 0) return {};
  const RunResult& r = run.summary;
  const double start_time = r.has_first_crack ? r.first_crack_time : r.time_of_peak;
  std::size_t first = 0;
  while (first + 1 < all.size() && all[first].time < start_time) ++first;
  const std::size_t last = all.size() - 1;
  std::vector<RunFrame> chosen;
  for (int k = 0; k < count; ++k) {
    const double w = count == 1 ? 0.0 : static_cast<double>(k) / (count - 1);
    const std::size_t i = first + static_cast<std::size_t>(std::lround(w * (last - first)));
    if (chosen.empty() || chosen.back().index != all[i].index) chosen.push_back(all[i]);
  }
  return chosen;
}

}  // namespace rockfrac::app

#include "app/study/ensemble_figures.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/sys/atomic_file.h"

namespace rockfrac::app {
namespace fs = std::filesystem;
namespace {

const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string colour(std::size_t k) { return colours[k % (sizeof colours / sizeof *colours)]; }

// The stress of P_avg at nominal strain e by linear interpolation of the curve rows [Pa].
double stress_at_strain(const ReportRun& run, double e) {
  const std::vector<CurveRow>& c = run.curves;
  const double k = stress_per_force(run.summary);
  auto after = std::lower_bound(c.begin(), c.end(), e,
                                [](const CurveRow& row, double s) { return row.nominal_strain < s; });
  if (after == c.begin()) return k * after->force_average;
  if (after == c.end()) return k * c.back().force_average;
  const CurveRow& a = *(after - 1);
  const double w = after->nominal_strain > a.nominal_strain
                       ? (e - a.nominal_strain) / (after->nominal_strain - a.nominal_strain)
                       : 1.0;
  return k * (a.force_average + w * (after->force_average - a.force_average));
}

// The members' runs of `test` at `rate`.
std::vector<const ReportRun*> runs_at(const std::vector<EnsembleMember>& members,
                                      const std::string& test, double rate) {
  std::vector<const ReportRun*> runs;
  for (const EnsembleMember& m : members)
    for (const TestSeries& s : m.series)
      if (s.test == test)
        for (const ReportRun* r : s.all_runs())
          if (std::abs(r->summary.strain_rate - rate) <= 1e-9 * rate && !r->curves.empty())
            runs.push_back(r);
  return runs;
}

fs::path write_band_data(const CurveBand& band, const std::string& name, const fs::path& data) {
  std::ostringstream s;
  s << "# " << name << ": strain_1e-3 mean_MPa mean-sd_MPa mean+sd_MPa\n";
  for (std::size_t k = 0; k < band.strain.size(); ++k)
    s << gp_number(band.strain[k] * 1e3) << ' ' << gp_number(band.mean[k] * 1e-6) << ' '
      << gp_number((band.mean[k] - band.sd[k]) * 1e-6) << ' '
      << gp_number((band.mean[k] + band.sd[k]) * 1e-6) << '\n';
  const fs::path file = data / (name + "_band.dat");
  write_file_atomically(file, s.str());
  return file;
}

std::string curves_script(const std::vector<EnsembleMember>& members,
                          const std::vector<EnsembleRow>& rows, const std::string& test,
                          const fs::path& png, const fs::path& data) {
  const bool disc = test == "brazilian";
  std::ostringstream s;
  s << gp_terminal(png, 1000, 650) << "set title \"" << (disc ? "Brazilian disc: tensile stress 2P_{avg}/({/Symbol p}D)" : "Compression block: stress P_{avg}/W")
    << " against nominal strain, mean over the seeds and ± 1 s.d. (paper Fig. " << (disc ? "6" : "10")
    << ")\"\nset xlabel 'nominal strain [10^{-3}]'\nset ylabel 'stress [MPa]'\nset key inside top right\n"
       "set style fill transparent solid 0.25 noborder\nplot ";
  std::size_t k = 0;
  for (const EnsembleRow& row : rows) {
    if (row.test != test) continue;
    const std::vector<const ReportRun*> runs = runs_at(members, test, row.strain_rate);
    if (runs.empty()) continue;
    const std::string name = test + "_" + gp_number(row.strain_rate);
    const fs::path file = write_band_data(curve_band(runs), name, data);
    s << (k ? ", " : "") << gp_quoted(file) << " u 1:3:4 w filledcurves lc rgb '" << colour(k)
      << "' notitle, '' u 1:2 w l lw 2 lc rgb '" << colour(k) << "' t '"
      << rate_text(row.strain_rate) << " (" << runs.size() << " seeds)'";
    ++k;
  }
  s << "\n";
  return s.str();
}

// Columns: rate, then mean, low, high of DIF by lowest, by reference, p DIF by lowest, by reference.
fs::path write_dif_band_data(const std::vector<EnsembleRow>& rows, const std::string& test,
                             const fs::path& data) {
  const std::vector<EnsembleMeasure>& m = ensemble_measures();
  std::vector<std::size_t> columns;
  for (const char* name : {"dif_by_lowest", "dif_by_reference", "pressure_dif_by_lowest",
                           "pressure_dif_by_reference"})
    for (std::size_t k = 0; k < m.size(); ++k)
      if (std::string(m[k].csv_name) == name) columns.push_back(k);
  std::ostringstream s;
  s << "# " << test << ": rate_per_s, then mean ci95_low ci95_high of dif_by_lowest "
       "dif_by_reference pressure_dif_by_lowest pressure_dif_by_reference\n";
  for (const EnsembleRow& row : rows) {
    if (row.test != test) continue;
    s << gp_number(row.strain_rate);
    for (std::size_t c : columns) {
      const Statistic& st = row.stats[c];
      const bool band = std::isfinite(st.ci_low);
      s << ' ' << gp_number(st.mean) << ' ' << gp_number(band ? st.ci_low : st.mean) << ' '
        << gp_number(band ? st.ci_high : st.mean);
    }
    s << '\n';
  }
  const fs::path file = data / ("dif_ensemble_" + test + ".dat");
  write_file_atomically(file, s.str());
  return file;
}

std::string dif_script(const std::vector<EnsembleRow>& rows,
                       const std::vector<ExperimentPoint>& experiments, const fs::path& png,
                       const fs::path& data) {
  const bool has_reference = std::any_of(rows.begin(), rows.end(), [](const EnsembleRow& r) { return r.reference; });
  const fs::path exp_file = write_experiment_data(experiments, data);
  std::ostringstream s;
  s << gp_terminal(png, has_reference ? 1400 : 800, 620)
    << "set key inside top left font ',10' box opaque\nset yrange [0:*]\nset logscale x\n"
       "set xrange [0.05:400]\nset xlabel 'strain rate [1/s]'\nset ylabel 'DIF'\n"
    << "set multiplot layout 1," << (has_reference ? 2 : 1)
    << " title 'Dynamic increase factors over the seeds: mean and 95 % interval (paper Fig. 14)' font ',14'\n";
  for (int panel = 0; panel < (has_reference ? 2 : 1); ++panel) {
    s << "set title '" << (panel == 0 ? "normalised by the lowest rate, as the paper" : "normalised by the quasi-static reference") << "'\nplot ";
    std::vector<std::string> items;
    for (const char* test : {"brazilian", "ucs"}) {
      if (std::none_of(rows.begin(), rows.end(), [&](const EnsembleRow& r) { return r.test == test; })) continue;
      const fs::path file = write_dif_band_data(rows, test, data);
      const bool disc = std::string(test) == "brazilian";
      const std::string c = disc ? "#d62728" : "#1f77b4";
      const int strength = 2 + 3 * panel, pressure = 8 + 3 * panel;
      auto cols = [](int k) { return std::to_string(k) + ":" + std::to_string(k + 1) + ":" + std::to_string(k + 2); };
      items.push_back(gp_quoted(file) + " u 1:" + cols(strength) + " w yerrorlines pt 7 lw 2 lc rgb '" + c +
                      "' t '" + (disc ? "tensile strength (Brazilian)" : "compressive strength (UCS)") + "'");
      items.push_back(gp_quoted(file) + " u 1:" + cols(pressure) + " w yerrorlines pt 6 dt 2 lc rgb '" + c +
                      "' t 'mean pressure at peak (" + (disc ? "Brazilian" : "UCS") + ")'");
    }
    if (!experiments.empty())
      items.push_back(gp_quoted(exp_file) + " u 1:2 w p pt 9 ps 1.5 lc rgb '#2ca02c' t 'granite tension, experiments (DIF vs static)'");
    for (std::size_t k = 0; k < items.size(); ++k) s << (k ? ", " : "") << items[k];
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace

CurveBand curve_band(const std::vector<const ReportRun*>& members, int points) {
  CurveBand band;
  if (members.empty() || points < 2) return band;
  double end = INFINITY;
  for (const ReportRun* r : members) end = std::min(end, r->curves.back().nominal_strain);
  for (int k = 0; k < points; ++k) {
    const double e = end * k / (points - 1);
    std::vector<double> values;
    for (const ReportRun* r : members) values.push_back(stress_at_strain(*r, e));
    const Statistic st = statistic_of(values);
    band.strain.push_back(e);
    band.mean.push_back(st.mean);
    band.sd.push_back(std::isfinite(st.sd) ? st.sd : 0.0);
  }
  return band;
}

std::vector<std::string> write_ensemble_figures(const std::vector<EnsembleMember>& members,
                                                const std::vector<EnsembleRow>& rows,
                                                const std::vector<ExperimentPoint>& experiments,
                                                const fs::path& out_dir,
                                                std::vector<std::string>& problems) {
  const fs::path data = out_dir / "data";
  fs::create_directories(data);
  std::vector<std::pair<std::string, std::string>> figures;  // name, script
  auto png = [&](const std::string& name) { return out_dir / (name + ".png"); };
  for (const auto& [test, name] : {std::pair{"brazilian", "fig06_brazilian_curves_ensemble"},
                                   std::pair{"ucs", "fig10_ucs_curves_ensemble"}})
    if (std::any_of(rows.begin(), rows.end(), [&](const EnsembleRow& r) { return r.test == test; }))
      figures.emplace_back(name, curves_script(members, rows, test, png(name), data));
  figures.emplace_back("fig14_dif_ensemble", dif_script(rows, experiments, png("fig14_dif_ensemble"), data));
  return plot_figures(figures, out_dir, problems);
}

}  // namespace rockfrac::app

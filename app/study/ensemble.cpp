#include "app/study/ensemble.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "app/study/strengths_table.h"
#include "engine/format.h"

namespace rockfrac::app {
namespace {

constexpr std::uint64_t default_seed = 20140808;  // polycrystal.seed's default (docs/specimen.md)

// t_{0.975, dof} for dof = 1..30.
constexpr std::array<double, 30> t_table = {
    12.7062047, 4.3026527, 3.1824463, 2.7764451, 2.5705818, 2.4469119, 2.3646243, 2.3060041,
    2.2621572,  2.2281389, 2.2009852, 2.1788128, 2.1603687, 2.1447867, 2.1314495, 2.1199053,
    2.1098155,  2.1009220, 2.0930241, 2.0859634, 2.0796138, 2.0738731, 2.0686576, 2.0638986,
    2.0595386,  2.0555294, 2.0518305, 2.0484071, 2.0452296, 2.0422725};

bool same_rate(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

// The configuration with what may differ between the members of an ensemble cleared.
ScenarioConfig comparable(ScenarioConfig c) {
  c.simulation.polycrystal.seed = 0;
  c.scenario.name.clear();
  c.run.threads = 0;
  return c;
}

// Every run of one test at one rate must differ only in the seed, and no two share one.
void check_members(const std::vector<const ReportRun*>& runs) {
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const ReportRun& a = *runs[j];
      const ReportRun& b = *runs[i];
      if (!same_rate(a.summary.strain_rate, b.summary.strain_rate)) continue;
      if (a.config.simulation.polycrystal.seed == b.config.simulation.polycrystal.seed)
        throw std::runtime_error(a.dir.string() + " and " + b.dir.string() +
                                 ": two runs of one test, rate and polycrystal.seed; an ensemble "
                                 "has one run per seed and rate");
      if (!(comparable(a.config) == comparable(b.config)))
        throw std::runtime_error(a.dir.string() + " and " + b.dir.string() +
                                 ": runs of one test and rate that differ in more than "
                                 "polycrystal.seed; an ensemble varies the seed only");
    }
}

double dif_lowest(const TestSeries& s, const ReportRun& r) { return dif_of(s, r).strength_by_lowest; }
double dif_reference(const TestSeries& s, const ReportRun& r) {
  return dif_of(s, r).strength_by_reference;
}
double pressure_lowest(const TestSeries& s, const ReportRun& r) {
  return dif_of(s, r).pressure_by_lowest;
}
double pressure_reference(const TestSeries& s, const ReportRun& r) {
  return dif_of(s, r).pressure_by_reference;
}

// A ReportRun of `series` at `rate`, nullptr when it has none.
const ReportRun* run_at(const TestSeries& series, double rate) {
  for (const ReportRun* r : series.all_runs())
    if (same_rate(r->summary.strain_rate, rate)) return r;
  return nullptr;
}

std::string csv_cell(double v) { return std::isfinite(v) ? format_number(v) : ""; }
std::string md_cell(double v, const EnsembleMeasure& m) {
  return std::isfinite(v) ? format_fixed(v * m.scale, m.decimals) : "-";
}

}  // namespace

double student_t_975(int dof) {
  if (dof < 1) return NAN;
  if (dof <= static_cast<int>(t_table.size())) return t_table[dof - 1];
  const double z = 1.959963985, v = dof;  // the normal quantile; Cornish-Fisher in 1/v
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v);
}

Statistic statistic_of(const std::vector<double>& values) {
  Statistic s;
  double sum = 0.0;
  for (double v : values)
    if (std::isfinite(v)) {
      sum += v;
      ++s.n;
    }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double squares = 0.0;
  for (double v : values)
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / (s.n - 1));
  const double half = student_t_975(s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

bool is_ensemble(const std::vector<TestSeries>& all) {
  for (const TestSeries& s : all) {
    const std::vector<const ReportRun*> runs = s.all_runs();
    for (std::size_t k = 1; k < runs.size(); ++k)
      if (same_rate(runs[k]->summary.strain_rate, runs[k - 1]->summary.strain_rate)) return true;
  }
  return false;
}

std::vector<EnsembleMember> split_by_seed(std::vector<TestSeries> all) {
  std::map<std::uint64_t, std::map<std::string, std::vector<ReportRun>>> by_seed;
  for (TestSeries& s : all) {
    check_members(s.all_runs());
    if (s.reference) by_seed[s.reference->config.simulation.polycrystal.seed][s.test].push_back(std::move(*s.reference));
    for (ReportRun& r : s.dynamic)
      by_seed[r.config.simulation.polycrystal.seed][s.test].push_back(std::move(r));
  }
  std::vector<EnsembleMember> members;
  for (auto& [seed, tests] : by_seed) {
    EnsembleMember m{seed, {}};
    for (auto& [test, runs] : tests) m.series.push_back(make_series(test, std::move(runs)));
    members.push_back(std::move(m));
  }
  std::stable_partition(members.begin(), members.end(),
                        [](const EnsembleMember& m) { return m.seed == default_seed; });
  return members;
}

double platen_difference_at_peak(const ReportRun& run) {
  const RunResult& r = run.summary;
  if (run.curves.empty() || !(r.peak_force > 0)) return NAN;
  const CurveRow* nearest = &run.curves.front();
  for (const CurveRow& row : run.curves)
    if (std::abs(row.time - r.time_of_peak) < std::abs(nearest->time - r.time_of_peak)) nearest = &row;
  return (nearest->force_top - nearest->force_bottom) / r.peak_force;
}

const std::vector<EnsembleMeasure>& ensemble_measures() {
  static const std::vector<EnsembleMeasure> all = {
      {"strength_Pa", "strength [MPa]", 1e-6, 2,
       [](const TestSeries&, const ReportRun& r) { return r.summary.strength; }},
      {"dif_by_lowest", "DIF (lowest)", 1, 3, dif_lowest},
      {"dif_by_reference", "DIF (ref.)", 1, 3, dif_reference},
      {"pressure_dif_by_lowest", "p DIF (lowest)", 1, 3, pressure_lowest},
      {"pressure_dif_by_reference", "p DIF (ref.)", 1, 3, pressure_reference},
      {"nominal_strain_at_peak", "strain at peak [1e-3]", 1e3, 3,
       [](const TestSeries&, const ReportRun& r) { return r.summary.nominal_strain_at_peak; }},
      {"first_crack_fraction_of_peak", "crack / peak force", 1, 3,
       [](const TestSeries&, const ReportRun& r) {
         return r.summary.has_first_crack ? r.summary.first_crack_fraction : NAN;
       }},
      {"fragments", "fragments", 1, 1,
       [](const TestSeries&, const ReportRun& r) { return static_cast<double>(r.summary.fragments); }},
      {"platen_force_mismatch", "max abs(P_top-P_bot) [% P_max]", 100, 1,
       [](const TestSeries&, const ReportRun& r) { return r.platen_force_mismatch; }},
      {"platen_difference_at_peak", "(P_top-P_bot) at peak [% P_max]", 100, 1,
       [](const TestSeries&, const ReportRun& r) { return platen_difference_at_peak(r); }},
  };
  return all;
}

std::vector<EnsembleRow> ensemble_rows(const std::vector<EnsembleMember>& members) {
  std::vector<EnsembleRow> rows;
  for (const EnsembleMember& m : members)  // every test and rate of any member, in order
    for (const TestSeries& s : m.series)
      for (const ReportRun* r : s.all_runs()) {
        const bool known = std::any_of(rows.begin(), rows.end(), [&](const EnsembleRow& row) {
          return row.test == s.test && same_rate(row.strain_rate, r->summary.strain_rate);
        });
        if (!known) rows.push_back({s.test, r->summary.strain_rate, s.reference && r == &*s.reference, {}, {}});
      }
  std::stable_sort(rows.begin(), rows.end(), [](const EnsembleRow& a, const EnsembleRow& b) {
    return a.test != b.test ? a.test < b.test : a.strain_rate < b.strain_rate;
  });
  for (EnsembleRow& row : rows) {
    std::vector<std::vector<double>> values(ensemble_measures().size());
    for (const EnsembleMember& m : members)
      for (const TestSeries& s : m.series) {
        if (s.test != row.test) continue;
        const ReportRun* r = run_at(s, row.strain_rate);
        if (!r) continue;
        row.seeds.push_back(m.seed);
        for (std::size_t k = 0; k < values.size(); ++k)
          values[k].push_back(ensemble_measures()[k].value(s, *r));
      }
    for (const std::vector<double>& v : values) row.stats.push_back(statistic_of(v));
  }
  return rows;
}

std::string ensemble_csv(const std::vector<EnsembleRow>& rows) {
  std::vector<std::string> header = {"test", "strain_rate_per_s", "reference", "seeds"};
  for (const EnsembleMeasure& m : ensemble_measures())
    for (const char* part : {"_mean", "_sd", "_ci95_low", "_ci95_high"})
      header.push_back(std::string(m.csv_name) + part);
  std::string text = join(header, ",") + "\n";
  for (const EnsembleRow& row : rows) {
    std::vector<std::string> cells = {row.test, format_number(row.strain_rate),
                                      row.reference ? "true" : "false",
                                      std::to_string(row.seeds.size())};
    for (const Statistic& s : row.stats)
      for (double v : {s.mean, s.sd, s.ci_low, s.ci_high}) cells.push_back(csv_cell(v));
    text += join(cells, ",") + "\n";
  }
  return text;
}

std::string ensemble_markdown(const std::vector<EnsembleRow>& rows) {
  std::vector<std::string> header = {"test", "strain rate [1/s]", "seeds"};
  for (const EnsembleMeasure& m : ensemble_measures()) header.emplace_back(m.md_name);
  std::vector<std::vector<std::string>> cells;
  for (const EnsembleRow& row : rows) {
    std::vector<std::string> line = {row.test + (row.reference ? " (ref.)" : ""),
                                     format_significant(row.strain_rate, 4),
                                     std::to_string(row.seeds.size())};
    for (std::size_t k = 0; k < row.stats.size(); ++k) {
      const Statistic& s = row.stats[k];
      const EnsembleMeasure& m = ensemble_measures()[k];
      std::string cell = md_cell(s.mean, m);
      if (std::isfinite(s.ci_high))
        cell += " ± " + md_cell(s.ci_high - s.mean, m) + " (s " + md_cell(s.sd, m) + ")";
      line.push_back(cell);
    }
    cells.push_back(std::move(line));
  }
  return markdown_table(header, cells);
}

}  // namespace rockfrac::app

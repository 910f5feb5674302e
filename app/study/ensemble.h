// Ensembles over microstructures for `rockfrac report` (app/study/report.h): the runs of a test
// that differ only in polycrystal.seed, split into one series per seed (each with its own
// reference and DIFs, as a single-specimen study), and their statistics per test and rate.
//
// For each measure the mean, the sample standard deviation s (n - 1 in the denominator) and
// the 95 % confidence interval of the mean, mean -+ t_{0.975, n-1} s / sqrt(n) (Student t; the
// seeds are independent draws of the specimen, docs/specimen.md), over the seeds that have
// the run (n); s and the interval are unknown (NaN) for n < 2. A value unknown in a run (no
// first crack, no reference) is left out of its n.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/study/report_runs.h"

namespace rockfrac::app {

// t_{0.975, dof}: the two-sided 95 % quantile of Student's t with `dof` >= 1 degrees of
// freedom (a table to dof = 30, beyond it the Cornish-Fisher expansion, within 1e-4).
double student_t_975(int dof);

struct Statistic {
  int n = 0;
  double mean = NAN, sd = NAN, ci_low = NAN, ci_high = NAN;
};
// The statistics of the finite values of `values`.
Statistic statistic_of(const std::vector<double>& values);

// One microstructure of an ensemble: its seed and the series of each test run on it.
struct EnsembleMember {
  std::uint64_t seed = 0;
  std::vector<TestSeries> series;  // by test name
};

// The members of `all` (load_report_runs' series) by seed, the default seed (20140808) first
// when present, then by increasing seed. Throws std::runtime_error naming the two run folders
// when two runs of one test and rate differ in anything but the seed (and their names and
// thread counts), or share their seed.
std::vector<EnsembleMember> split_by_seed(std::vector<TestSeries> all);

// Whether `all` holds more than one run of some test at one rate (an ensemble).
bool is_ensemble(const std::vector<TestSeries>& all);

// The signed difference of the platen forces at the peak, (P_top - P_bot) / P_max, from the
// curve row nearest the time of the peak (NaN without curves).
double platen_difference_at_peak(const ReportRun& run);

// A measure aggregated over the seeds: its CSV name, markdown name, display scale and decimals.
struct EnsembleMeasure {
  const char* csv_name;
  const char* md_name;
  double scale;  // markdown value = value * scale
  int decimals;
  double (*value)(const TestSeries&, const ReportRun&);
};
const std::vector<EnsembleMeasure>& ensemble_measures();

// One test and rate over the seeds: the statistics of every measure (ensemble_measures order).
struct EnsembleRow {
  std::string test;
  double strain_rate = 0.0;  // [1/s]
  bool reference = false;
  std::vector<std::uint64_t> seeds;
  std::vector<Statistic> stats;
};
std::vector<EnsembleRow> ensemble_rows(const std::vector<EnsembleMember>& members);

// strengths.csv (per measure: _mean, _sd, _ci95_low, _ci95_high; SI units, empty when unknown)
// and strengths.md (mean -+ half the interval, and s) of an ensemble.
std::string ensemble_csv(const std::vector<EnsembleRow>& rows);
std::string ensemble_markdown(const std::vector<EnsembleRow>& rows);

}  // namespace rockfrac::app

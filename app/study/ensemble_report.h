// `rockfrac report DIR` over an ensemble (runs of one test and rate that differ only in
// polycrystal.seed, app/study/ensemble.h): written by write_report (app/study/report.h) when
// the runs are one. In the output folder:
//   README.md       index: the ensemble table, the checks per seed, every figure
//   strengths.csv   one row per test and rate: mean, s.d. and 95 % interval of every measure
//   strengths.md    (ensemble_measures: strength, DIFs, strain at peak, first crack, fragments,
//                   platen force mismatch and the signed top/bottom difference at the peak)
//   runs.csv        one row per run, the columns of a single-specimen report's strengths.csv,
//   runs.md         each seed's DIFs over its own lowest rate and reference
//   fragments.csv   the size of every fragment of every run
//   checks.md       the checks of report_checks on each seed's series: holds in k of n seeds
//   fig*_ensemble.png  app/study/ensemble_figures.h
//   seed_<S>/       the single-specimen figures of the first seed (the default one when present)
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/study/ensemble.h"
#include "app/study/report.h"

namespace rockfrac::app {

// checks.md of an ensemble: per check, in how many seeds it holds and each seed's numbers.
std::vector<ReportCheck> ensemble_checks(const std::vector<EnsembleMember>& members);

int write_ensemble_report(const ReportOptions& options, const std::filesystem::path& out_dir,
                          std::vector<TestSeries> series, std::ostream& out, std::ostream& err);

}  // namespace rockfrac::app

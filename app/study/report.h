// `rockfrac report DIR [--out DIR/report] [--experiments CSV]`: the paper's figures and
// tables from the runs below DIR (scripts/reproduce.sh makes them; docs/reproduction.md).
//
// In the output folder:
//   README.md       index: the strengths table, the checks and every figure
//   strengths.csv   one row per run (app/study/strengths_table.h: paper Table 4 and more: DIFs,
//   strengths.md    first crack, fragments, platen force agreement, platen zone damage, wall time)
//   fragments.csv   the size of every fragment of every run
//   checks.md       the findings issue 7 asks to hold, measured (report_checks below)
//   fig*.png        app/study/report_figures.h, with their gnuplot scripts in figures/ and data in data/
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/study/report_runs.h"

namespace rockfrac::app {

struct ReportOptions {
  std::filesystem::path runs_dir;
  std::filesystem::path out_dir;           // default runs_dir / "report"
  std::filesystem::path experiments_csv;   // data/experiments/granite_dynamic_tensile.csv
};

// Writes the report; returns an exit code (app/cli/cli.h). Problems with single figures are
// listed and make it exit_run_failed after everything else is written.
int write_report(const ReportOptions& options, std::ostream& out, std::ostream& err);

// The end of a report's README.md: every figure, then the problems if any.
std::string figures_markdown(const std::vector<std::string>& pngs,
                             const std::vector<std::string>& problems);

std::string fragments_csv(const std::vector<TestSeries>& series);

// A finding of the paper (docs/engine.md §5.6) as issue 7 states it, measured on the runs.
struct ReportCheck {
  std::string id;         // "2", "3a", ...
  std::string statement;  // what should hold
  std::string measured;   // the numbers it was decided on
  bool holds = false;
};
std::vector<ReportCheck> report_checks(const std::vector<TestSeries>& series);
std::string checks_markdown(const std::vector<ReportCheck>& checks);

}  // namespace rockfrac::app

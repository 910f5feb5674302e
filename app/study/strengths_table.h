// The strengths table, strengths.csv and strengths.md, of `rockfrac sweep` (app/sweep_runner.h)
// and of `rockfrac report` (app/report.h): one column set, written by one writer.
//
// A sweep's rows come from each run's summary.json; a report's rows come from a study (the
// runs of app/report_runs.h, with their test, the quasi-static reference, the dynamic
// increase factors and the measures taken from each run's curves and final state). The
// columns in order (docs/usage.md "Strengths table"; * only in a study's table, + only in a
// sweep's table):
//   test*, run, <varied keys>+, strain_rate_per_s, reference*, peak_force_N_per_m, strength_Pa,
//   time_of_peak_s, first_crack_time_s, dif_by_lowest*, dif_by_reference*,
//   first_crack_fraction_of_peak, first_gap_fraction_of_peak, onset_centroid_over_D,
//   platen_imbalance_to_peak, mean_pressure_at_peak_Pa, pressure_dif_by_lowest*,
//   pressure_dif_by_reference*, fragments, status, stop_reason, nominal_strain_at_peak*,
//   strain_rate_at_peak_per_s*, first_crack_before_peak*, damage_onset_fraction_of_peak*,
//   main_fragments*, largest_fragment*, platen_force_mismatch*, rising_branch_mismatch*,
//   platen_zone_cracked*, interior_cracked*, platen_zone_crushed*, interior_crushed*,
//   particles*, steps*, wall_s*
// The CSV holds SI values (the shortest text that reads back exactly; ratios with 4
// decimals), an empty cell where a value is unknown; the markdown holds display units (kN/m,
// MPa, us; 4 significant digits) and "-" where a value is unknown.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/study/report_runs.h"
#include "app/run/run_summary.h"

namespace rockfrac::app {

// What a study adds to a row: the run's test and the measures of app/report_runs.h.
struct StudyRow {
  std::string test;
  bool reference = false;  // the test's quasi-static reference run
  DifValues dif;
  const ReportRun* run = nullptr;  // the derived measures; outlives the row
};

// One row of the strengths table.
struct StrengthRow {
  std::string run;
  std::vector<std::pair<std::string, std::string>> varied;  // key, plain value (sweeps)
  bool has_result = false;                                  // a summary.json was read
  RunResult result;
  std::optional<StudyRow> study = std::nullopt;  // set for every row of a study's table
};

// The study's rows: per test, the reference first, then the dynamic runs by rate. The rows point
// into `series` (StudyRow::run), so it must outlive them: a temporary is refused at compile time.
std::vector<StrengthRow> study_strength_rows(const std::vector<TestSeries>& series);
std::vector<StrengthRow> study_strength_rows(std::vector<TestSeries>&& series) = delete;

// The table of `rows` (all from a sweep or all from a study, as the first row says).
std::string strengths_csv(const std::vector<StrengthRow>& rows);
std::string strengths_markdown(const std::vector<StrengthRow>& rows);

// A markdown table: the header, the separator line, one line per row.
std::string markdown_table(const std::vector<std::string>& header,
                           const std::vector<std::vector<std::string>>& rows);

}  // namespace rockfrac::app

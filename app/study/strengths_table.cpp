#include "app/study/strengths_table.h"

#include <cmath>

#include "app/config/units.h"
#include "engine/format.h"

namespace rockfrac::app {
namespace {

// ---- cell formats ---------------------------------------------------------------------------

// CSV: an SI value as the shortest text that reads back exactly; empty when unknown.
std::string si(double v) { return std::isfinite(v) ? format_number(v) : ""; }
// CSV: a study's ratio (DIF, fraction) with `decimals` decimals; empty when unknown.
std::string decimals(double v, int n) { return std::isfinite(v) ? format_fixed(v, n) : ""; }
// Markdown: v in a display unit (v / unit) to 4 significant digits; "-" when unknown.
std::string shown(double v, double unit) {
  return std::isfinite(v) ? format_significant(v / unit, 4) : "-";
}
// Markdown: v with `n` decimals; "-" when unknown (the report's fixed()).
std::string shown_fixed(double v, int n) { return std::isfinite(v) ? format_fixed(v, n) : "-"; }
std::string yes_no(bool b, const char* yes, const char* no) { return b ? yes : no; }

const RunResult& res(const StrengthRow& row) { return row.result; }
const StudyRow& study(const StrengthRow& row) { return *row.study; }
const ReportRun& measured(const StrengthRow& row) { return *row.study->run; }

// ---- the columns ----------------------------------------------------------------------------

using Cell = std::string (*)(const StrengthRow&);

enum class Scope { every, study_only, sweep_varied };

// One column: its CSV name and cell (SI), its markdown name and cell (display units; no
// markdown name: CSV only), and in which tables it is.
struct Column {
  const char* csv_name;
  Cell csv;
  const char* md_name;
  Cell md;
  Scope scope = Scope::every;
  bool from_result = true;  // unknown for a run without a summary.json
};

// The order of docs/usage.md "Strengths table". The shared columns keep the sweep's cells,
// the study's own columns the report's decimals. A constant table (captureless lambdas are
// constexpr function pointers), not a function: one row per column, nothing else.
constexpr Column kColumns[] = {
    {"test", [](const StrengthRow& r) { return study(r).test; }, "test",
     [](const StrengthRow& r) { return study(r).test; }, Scope::study_only},
    {"run", [](const StrengthRow& r) { return r.run; }, "run",
     [](const StrengthRow& r) { return r.run; }, Scope::every, false},
    {"", nullptr, "", nullptr, Scope::sweep_varied},  // one column per varied key
    {"strain_rate_per_s", [](const StrengthRow& r) { return si(res(r).strain_rate); },
     "strain rate [1/s]", [](const StrengthRow& r) { return shown(res(r).strain_rate, 1.0); }},
    {"reference",
     [](const StrengthRow& r) { return yes_no(study(r).reference, "true", "false"); },
     "reference", [](const StrengthRow& r) { return yes_no(study(r).reference, "yes", "no"); },
     Scope::study_only},
    {"peak_force_N_per_m", [](const StrengthRow& r) { return si(res(r).peak_force); },
     "peak force [kN/m]", [](const StrengthRow& r) { return shown(res(r).peak_force, 1e3); }},
    {"strength_Pa", [](const StrengthRow& r) { return si(res(r).strength); }, "strength [MPa]",
     [](const StrengthRow& r) { return shown(res(r).strength, 1e6); }},
    {"time_of_peak_s", [](const StrengthRow& r) { return si(res(r).time_of_peak); },
     "time of peak [us]", [](const StrengthRow& r) { return shown(res(r).time_of_peak, 1e-6); }},
    {"first_crack_time_s", [](const StrengthRow& r) { return si(res(r).first_crack_time); },
     "first crack [us]",
     [](const StrengthRow& r) { return shown(res(r).first_crack_time, 1e-6); }},
    {"dif_by_lowest",
     [](const StrengthRow& r) { return decimals(study(r).dif.strength_by_lowest, 4); },
     "DIF (lowest)",
     [](const StrengthRow& r) { return shown_fixed(study(r).dif.strength_by_lowest, 3); },
     Scope::study_only},
    {"dif_by_reference",
     [](const StrengthRow& r) { return decimals(study(r).dif.strength_by_reference, 4); },
     "DIF (ref.)",
     [](const StrengthRow& r) { return shown_fixed(study(r).dif.strength_by_reference, 3); },
     Scope::study_only},
    {"first_crack_fraction_of_peak",
     [](const StrengthRow& r) { return si(res(r).first_crack_fraction); }, "crack / peak force",
     [](const StrengthRow& r) { return shown(res(r).first_crack_fraction, 1.0); }},
    {"first_gap_fraction_of_peak",
     [](const StrengthRow& r) { return si(res(r).first_gap_fraction); }, "gap / peak force",
     [](const StrengthRow& r) { return shown(res(r).first_gap_fraction, 1.0); }},
    {"onset_centroid_over_D", [](const StrengthRow& r) { return si(res(r).onset_distance); },
     "onset centroid [D]",
     [](const StrengthRow& r) { return shown_fixed(res(r).onset_distance, 3); }},
    {"platen_imbalance_to_peak", [](const StrengthRow& r) { return si(res(r).platen_imbalance); },
     "P_top-P_bot to peak [% P_max]",
     [](const StrengthRow& r) { return shown_fixed(100 * res(r).platen_imbalance, 1); }},
    {"mean_pressure_at_peak_Pa",
     [](const StrengthRow& r) { return si(res(r).mean_pressure_at_peak); },
     "mean pressure at peak [MPa]",
     [](const StrengthRow& r) { return shown(res(r).mean_pressure_at_peak, 1e6); }},
    {"pressure_dif_by_lowest",
     [](const StrengthRow& r) { return decimals(study(r).dif.pressure_by_lowest, 4); },
     "p DIF (lowest)",
     [](const StrengthRow& r) { return shown_fixed(study(r).dif.pressure_by_lowest, 3); },
     Scope::study_only},
    {"pressure_dif_by_reference",
     [](const StrengthRow& r) { return decimals(study(r).dif.pressure_by_reference, 4); },
     "p DIF (ref.)",
     [](const StrengthRow& r) { return shown_fixed(study(r).dif.pressure_by_reference, 3); },
     Scope::study_only},
    {"fragments", [](const StrengthRow& r) { return std::to_string(res(r).fragments); },
     "fragments", [](const StrengthRow& r) { return std::to_string(res(r).fragments); }},
    {"status", [](const StrengthRow& r) { return res(r).status; }, "status",
     [](const StrengthRow& r) { return res(r).status + " (" + res(r).stop_reason + ")"; }},
    {"stop_reason", [](const StrengthRow& r) { return res(r).stop_reason; }, nullptr, nullptr},
    {"nominal_strain_at_peak",
     [](const StrengthRow& r) { return decimals(res(r).nominal_strain_at_peak, 7); },
     "strain at peak [1e-3]",
     [](const StrengthRow& r) { return shown_fixed(res(r).nominal_strain_at_peak * 1e3, 3); },
     Scope::study_only},
    {"strain_rate_at_peak_per_s",
     [](const StrengthRow& r) { return decimals(res(r).strain_rate_at_peak, 4); }, nullptr,
     nullptr, Scope::study_only},
    {"first_crack_before_peak",
     [](const StrengthRow& r) {
       return res(r).has_first_crack ? yes_no(res(r).first_crack_before_peak, "true", "false")
                                     : "";
     },
     "crack before peak",
     [](const StrengthRow& r) {
       return res(r).has_first_crack ? yes_no(res(r).first_crack_before_peak, "yes", "no") : "-";
     },
     Scope::study_only},
    {"damage_onset_fraction_of_peak",
     [](const StrengthRow& r) { return decimals(measured(r).damage_onset_fraction, 4); },
     "damage onset [P/P_max]",
     [](const StrengthRow& r) { return shown_fixed(measured(r).damage_onset_fraction, 2); },
     Scope::study_only},
    {"main_fragments",
     [](const StrengthRow& r) { return std::to_string(measured(r).main_fragments); },
     "main fragments",
     [](const StrengthRow& r) { return std::to_string(measured(r).main_fragments); },
     Scope::study_only},
    {"largest_fragment",
     [](const StrengthRow& r) {
       const auto& sizes = res(r).fragment_sizes;
       return sizes.empty() ? std::string("0") : std::to_string(sizes.front());
     },
     nullptr, nullptr, Scope::study_only},
    {"platen_force_mismatch",
     [](const StrengthRow& r) { return decimals(measured(r).platen_force_mismatch, 4); },
     "P_top-P_bot [% P_max]",
     [](const StrengthRow& r) { return shown_fixed(100 * measured(r).platen_force_mismatch, 1); },
     Scope::study_only},
    {"rising_branch_mismatch",
     [](const StrengthRow& r) { return decimals(measured(r).rising_branch_mismatch, 4); },
     "rising branch [% P_max]",
     [](const StrengthRow& r) {
       return shown_fixed(100 * measured(r).rising_branch_mismatch, 1);
     },
     Scope::study_only},
    {"platen_zone_cracked",
     [](const StrengthRow& r) { return decimals(measured(r).platen_zone_cracked, 4); },
     "cracked at platens [%]",
     [](const StrengthRow& r) { return shown_fixed(100 * measured(r).platen_zone_cracked, 1); },
     Scope::study_only},
    {"interior_cracked",
     [](const StrengthRow& r) { return decimals(measured(r).interior_cracked, 4); }, nullptr,
     nullptr, Scope::study_only},
    {"platen_zone_crushed",
     [](const StrengthRow& r) { return decimals(measured(r).platen_zone_crushed, 4); },
     "crushed at platens [%]",
     [](const StrengthRow& r) { return shown_fixed(100 * measured(r).platen_zone_crushed, 1); },
     Scope::study_only},
    {"interior_crushed",
     [](const StrengthRow& r) { return decimals(measured(r).interior_crushed, 4); }, nullptr,
     nullptr, Scope::study_only},
    {"particles", [](const StrengthRow& r) { return std::to_string(res(r).particles); }, nullptr,
     nullptr, Scope::study_only},
    {"steps", [](const StrengthRow& r) { return std::to_string(res(r).steps); }, nullptr, nullptr,
     Scope::study_only},
    {"wall_s", [](const StrengthRow& r) { return decimals(res(r).wall_seconds, 1); }, "wall [s]",
       [](const StrengthRow& r) { return shown_fixed(res(r).wall_seconds, 0); }, Scope::study_only},
};

// ---- the writer -----------------------------------------------------------------------------

// The cells of a table: a header and one line per row.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// Whether `column` is in the table of `rows` (a study's when its first row has a study).
bool in_table(const Column& column, const std::vector<StrengthRow>& rows, bool markdown) {
  if (markdown && column.md_name == nullptr) return false;
  const bool study_table = !rows.empty() && rows.front().study.has_value();
  if (column.scope == Scope::study_only) return study_table;
  if (column.scope == Scope::sweep_varied) return !study_table;
  return true;
}

// A row's cell of `column`; a row without a result (a sweep run that wrote no summary)
// is "missing" in the status column and unknown everywhere else.
std::string cell_of(const Column& column, const StrengthRow& row, bool markdown) {
  const bool status = std::string(column.csv_name) == "status";
  if (!row.has_result && column.from_result) return status ? "missing" : markdown ? "-" : "";
  return markdown ? column.md(row) : column.csv(row);
}

Table table_of(const std::vector<StrengthRow>& rows, bool markdown) {
  Table t;
  for (const Column& column : kColumns) {
    if (!in_table(column, rows, markdown)) continue;
    if (column.scope == Scope::sweep_varied) {
      if (!rows.empty())
        for (const auto& [key, value] : rows.front().varied) t.header.push_back(key);
      continue;
    }
    t.header.emplace_back(markdown ? column.md_name : column.csv_name);
  }
  for (const StrengthRow& row : rows) {
    std::vector<std::string> cells;
    for (const Column& column : kColumns) {
      if (!in_table(column, rows, markdown)) continue;
      if (column.scope == Scope::sweep_varied) {
        for (const auto& [key, value] : row.varied)
          cells.push_back(markdown ? value : "\"" + value + "\"");
        continue;
      }
      cells.push_back(cell_of(column, row, markdown));
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

}  // namespace

std::string markdown_table(const std::vector<std::string>& header,
                           const std::vector<std::vector<std::string>>& rows) {
  std::string text = "| " + join(header, " | ") + " |\n|";
  for (std::size_t k = 0; k < header.size(); ++k) text += "---|";
  text += "\n";
  for (const auto& row : rows) text += "| " + join(row, " | ") + " |\n";
  return text;
}

std::vector<StrengthRow> study_strength_rows(const std::vector<TestSeries>& all) {
  std::vector<StrengthRow> rows;
  for (const TestSeries& s : all)
    for (const ReportRun* run : s.all_runs()) {
      const bool reference = s.reference && run == &*s.reference;
      rows.push_back({run->summary.scenario,
                      {},
                      true,
                      run->summary,
                      StudyRow{s.test, reference, dif_of(s, *run), run}});
    }
  return rows;
}

std::string strengths_csv(const std::vector<StrengthRow>& rows) {
  const Table t = table_of(rows, false);
  std::string text = join(t.header, ",") + "\n";
  for (const auto& cells : t.rows) text += join(cells, ",") + "\n";
  return text;
}

std::string strengths_markdown(const std::vector<StrengthRow>& rows) {
  const Table t = table_of(rows, true);
  return markdown_table(t.header, t.rows);
}

}  // namespace rockfrac::app

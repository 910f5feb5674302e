#include "app/study/report.h"

#include <cmath>
#include <ostream>
#include <sstream>

#include "app/cli/requests.h"
#include "app/study/ensemble_report.h"
#include "app/study/report_figures.h"
#include "app/sys/atomic_file.h"
#include "app/study/strengths_table.h"
#include "engine/format.h"

namespace rockfrac::app {
namespace fs = std::filesystem;
namespace {

// v with `decimals` decimals; "-" when unknown (NaN).
std::string fixed(double v, int decimals) {
  return std::isfinite(v) ? format_fixed(v, decimals) : "-";
}

// ---- checks ---------------------------------------------------------------------------------

ReportCheck strengths_increase(const TestSeries& s) {
  ReportCheck c{"2-" + s.test, s.test + ": the strength increases with the strain rate across "
                "the default rates", "", s.dynamic.size() >= 2};
  std::vector<std::string> values;
  for (std::size_t k = 0; k < s.dynamic.size(); ++k) {
    const RunResult& r = s.dynamic[k].summary;
    values.push_back(fixed(r.strength * 1e-6, 2) + " MPa at " + rate_text(r.strain_rate));
    if (k > 0 && !(r.strength > s.dynamic[k - 1].summary.strength)) c.holds = false;
  }
  c.measured = join(values, "; ");
  return c;
}

std::vector<ReportCheck> disc_fragments(const TestSeries& s) {
  std::vector<ReportCheck> checks;
  if (s.dynamic.empty()) return checks;
  const ReportRun& low = s.dynamic.front();
  const ReportRun& high = s.dynamic.back();
  ReportCheck split{"3a", "at the lowest default rate the disc splits along the loaded diameter "
                    "into two main fragments", "", false};
  split.holds = low.main_fragments == 2 && low.split_along_loaded_diameter;
  split.measured = rate_text(low.summary.strain_rate) + ": " + std::to_string(low.main_fragments) +
                   " main fragments (>= 10 % of the particles each), the two largest " +
                   (low.split_along_loaded_diameter ? "on opposite sides" : "not on opposite sides") +
                   " of the loaded diameter; " + std::to_string(low.summary.fragments) +
                   " fragments of >= " + std::to_string(low.summary.fragment_min_particles) +
                   " particles";
  checks.push_back(split);
  // "Crushed zones at the two loading boundaries": UTSS (shear/crushing) damage, not the split
  // crack, which crosses both platen zones at every rate (report_runs.h).
  ReportCheck more{"3b", "at the highest rate the disc breaks into more fragments, with crushed "
                   "zones at the platens", "", false};
  more.holds = high.summary.fragments > low.summary.fragments &&
               high.platen_zone_crushed > low.platen_zone_crushed &&
               high.platen_zone_crushed > high.interior_crushed;
  auto percent = [](double share) { return fixed(100 * share, 1) + " %"; };
  more.measured = "fragments " + std::to_string(high.summary.fragments) + " at " +
                  rate_text(high.summary.strain_rate) + " vs " +
                  std::to_string(low.summary.fragments) + " at " +
                  rate_text(low.summary.strain_rate) + "; crushed (D_s >= 0.99) within 5 mm of "
                  "the platens " + percent(high.platen_zone_crushed) + " vs " +
                  percent(low.platen_zone_crushed) + ", elsewhere " +
                  percent(high.interior_crushed) + " vs " + percent(low.interior_crushed) +
                  "; cracked (D >= 0.99) within 5 mm " + percent(high.platen_zone_cracked) +
                  " vs " + percent(low.platen_zone_cracked) + ", elsewhere " +
                  percent(high.interior_cracked) + " vs " + percent(low.interior_cracked);
  checks.push_back(more);
  return checks;
}

ReportCheck first_crack_earlier(const TestSeries& s) {
  ReportCheck c{"4-" + s.test, s.test + ": the first visible crack comes at a lower fraction "
                "of the peak load at the highest rate than at the lowest", "", false};
  if (s.dynamic.size() < 2) return c;
  auto describe = [](const RunResult& r) {
    if (!r.has_first_crack) return rate_text(r.strain_rate) + ": no crack";
    return rate_text(r.strain_rate) + ": " + fixed(r.first_crack_fraction, 3) + " of the peak" +
           (r.first_crack_before_peak ? "" : " (after the peak)");
  };
  const RunResult& low = s.dynamic.front().summary;
  const RunResult& high = s.dynamic.back().summary;
  // The high-rate crack must come before its peak (the paper's 58-85 % of P_max). It is earlier
  // than a low-rate crack that comes after its own peak (on the falling branch, whatever the
  // fraction there), and than one before the peak at a higher fraction.
  c.holds = high.has_first_crack && high.first_crack_before_peak &&
            (!low.has_first_crack || !low.first_crack_before_peak ||
             high.first_crack_fraction < low.first_crack_fraction);
  std::vector<std::string> all;
  for (const ReportRun& r : s.dynamic) all.push_back(describe(r.summary));
  c.measured = join(all, "; ");
  return c;
}

// Every run's platen force mismatch (a member of ReportRun, a fraction of P_max) within 5 %.
ReportCheck forces_agree(const TestSeries& s, const std::string& id, const std::string& statement,
                         double ReportRun::*mismatch) {
  ReportCheck c{id + "-" + s.test, s.test + statement, "", true};
  std::vector<std::string> values;
  for (const ReportRun* r : s.all_runs()) {
    values.push_back(fixed(100 * r->*mismatch, 1) + " % at " + rate_text(r->summary.strain_rate));
    if (!(r->*mismatch <= 0.05)) c.holds = false;
  }
  c.measured = join(values, "; ");
  return c;
}

// Beyond issue 7: the damage onset (report_runs.h) instead of the D >= 0.99 crack.
ReportCheck damage_onset_earlier(const TestSeries& s) {
  ReportCheck c{"4b-" + s.test, s.test + " (extra): damage starts (50 particles with D > 0) at a "
                "lower fraction of the peak load at the highest rate than at the lowest", "", false};
  if (s.dynamic.size() < 2) return c;
  const ReportRun& low = s.dynamic.front();
  const ReportRun& high = s.dynamic.back();
  c.holds = low.damage_onset_before_peak && high.damage_onset_before_peak &&
            high.damage_onset_fraction < low.damage_onset_fraction;
  std::vector<std::string> all;
  for (const ReportRun& r : s.dynamic)
    all.push_back(rate_text(r.summary.strain_rate) + ": " + fixed(r.damage_onset_fraction, 2));
  c.measured = join(all, "; ");
  return c;
}

ReportCheck reference_done(const TestSeries& s) {
  ReportCheck c{"6-" + s.test, s.test + ": the quasi-static reference run completes and both DIF "
                "normalisations are given", "", false};
  if (!s.reference) {
    c.measured = "no reference run (a rate at most a tenth of the next, with two higher rates)";
    return c;
  }
  const RunResult& r = s.reference->summary;
  bool all_finite = std::isfinite(r.strength) && r.strength > 0;
  for (const ReportRun& run : s.dynamic) {
    const DifValues d = dif_of(s, run);
    all_finite = all_finite && std::isfinite(d.strength_by_lowest) &&
                 std::isfinite(d.strength_by_reference);
  }
  c.holds = r.status == "complete" && all_finite;
  c.measured = rate_text(r.strain_rate) + ": " + r.status + " (stop: " + r.stop_reason + "), " +
               std::to_string(r.steps) + " steps, strength " + fixed(r.strength * 1e-6, 2) +
               " MPa; DIF at the highest rate " +
               (s.dynamic.empty() ? std::string("-")
                                  : fixed(dif_of(s, s.dynamic.back()).strength_by_lowest, 2) +
                                        " (by the lowest rate), " +
                                        fixed(dif_of(s, s.dynamic.back()).strength_by_reference, 2) +
                                        " (by the reference)");
  return c;
}

}  // namespace

std::vector<ReportCheck> report_checks(const std::vector<TestSeries>& all) {
  std::vector<ReportCheck> checks;
  for (const TestSeries& s : all) checks.push_back(strengths_increase(s));
  if (const TestSeries* disc = find_series(all, "brazilian"))
    for (ReportCheck& c : disc_fragments(*disc)) checks.push_back(std::move(c));
  for (const TestSeries& s : all) checks.push_back(first_crack_earlier(s));
  for (const TestSeries& s : all) checks.push_back(damage_onset_earlier(s));
  for (const TestSeries& s : all)
    checks.push_back(forces_agree(s, "5", ": before the peak the upper and lower platen forces "
                                  "agree within 5 % (max abs(P_top - P_bot) / P_max) at every rate",
                                  &ReportRun::platen_force_mismatch));
  // Beyond issue 7: the same on the rising branch only (up to 0.8 P_max).
  for (const TestSeries& s : all)
    checks.push_back(forces_agree(s, "5b", " (extra): on the rising branch (up to 0.8 P_max) the "
                                  "platen forces agree within 5 % of P_max at every rate",
                                  &ReportRun::rising_branch_mismatch));
  for (const TestSeries& s : all) checks.push_back(reference_done(s));
  return checks;
}

std::string fragments_csv(const std::vector<TestSeries>& all) {
  std::string out = "test,run,strain_rate_per_s,rank,particles\n";
  for (const TestSeries& s : all)
    for (const ReportRun* run : s.all_runs()) {
      const RunResult& r = run->summary;
      for (std::size_t k = 0; k < r.fragment_sizes.size(); ++k)
        out += s.test + "," + r.scenario + "," + fixed(r.strain_rate, 6) + "," +
               std::to_string(k + 1) + "," + std::to_string(r.fragment_sizes[k]) + "\n";
    }
  return out;
}

std::string checks_markdown(const std::vector<ReportCheck>& checks) {
  std::vector<std::vector<std::string>> rows;
  for (const ReportCheck& c : checks)
    rows.push_back({c.id, c.statement, c.measured, c.holds ? "holds" : "**does not hold**"});
  return markdown_table({"#", "finding", "measured", ""}, rows);
}

std::string figures_markdown(const std::vector<std::string>& pngs,
                             const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& png : pngs) text += "![" + png + "](" + png + ")\n\n";
  if (!problems.empty()) {
    text += "## Problems\n\n";
    for (const std::string& p : problems) text += "- " + p + "\n";
  }
  return text;
}

int write_report(const ReportOptions& options, std::ostream& out, std::ostream& err) {
  const fs::path out_dir = options.out_dir.empty() ? options.runs_dir / "report" : options.out_dir;
  std::vector<TestSeries> series;
  try {
    series = load_report_runs(options.runs_dir);
  } catch (const std::exception& e) {
    err << "rockfrac report: " << e.what() << "\n";
    return exit_usage;
  }
  fs::create_directories(out_dir);
  if (is_ensemble(series))
    return write_ensemble_report(options, out_dir, std::move(series), out, err);
  std::vector<std::string> problems;
  FigureInputs figures{&series, {}};
  try {
    if (!options.experiments_csv.empty())
      figures.tensile_experiments = read_experiment_points(options.experiments_csv);
  } catch (const std::exception& e) {
    problems.push_back(std::string("experiments: ") + e.what() + " (fig14 goes without them)");
  }
  const std::vector<ReportCheck> checks = report_checks(series);
  const std::vector<StrengthRow> strengths = study_strength_rows(series);
  write_file_atomically(out_dir / "strengths.csv", strengths_csv(strengths));
  write_file_atomically(out_dir / "strengths.md", strengths_markdown(strengths));
  write_file_atomically(out_dir / "fragments.csv", fragments_csv(series));
  write_file_atomically(out_dir / "checks.md", checks_markdown(checks));
  const std::vector<std::string> pngs = write_figures(figures, out_dir, problems);

  std::ostringstream index;
  index << "# rockfrac report of " << options.runs_dir.string() << "\n\n"
        << "Made by `rockfrac report`; docs/reproduction.md defines every column and check.\n\n"
        << "## Strengths (paper Table 4)\n\n" << strengths_markdown(strengths)
        << "\nDIF (lowest): over the lowest default rate, as the paper; DIF (ref.): over the "
           "quasi-static reference. p: volume-mean pressure at the peak (docs/engine.md §5.7).\n\n"
        << "## Checks (issue 7)\n\n"
        << checks_markdown(checks) << "\n## Figures\n\n";
  index << figures_markdown(pngs, problems);
  write_file_atomically(out_dir / "README.md", index.str());

  int holding = 0;
  for (const ReportCheck& c : checks) holding += c.holds;
  out << "rockfrac report: " << series.size() << " tests, " << pngs.size() << " figures, "
      << holding << " of " << checks.size() << " checks hold; " << (out_dir / "README.md").string()
      << "\n";
  for (const std::string& p : problems) err << "rockfrac report: " << p << "\n";
  return problems.empty() ? exit_ok : exit_run_failed;
}

}  // namespace rockfrac::app

#include "app/study/ensemble_report.h"

#include <ostream>
#include <sstream>

#include "app/cli/requests.h"
#include "app/study/ensemble_figures.h"
#include "app/study/strengths_table.h"
#include "app/sys/atomic_file.h"
#include "engine/format.h"

namespace rockfrac::app {
namespace fs = std::filesystem;

std::vector<ReportCheck> ensemble_checks(const std::vector<EnsembleMember>& members) {
  std::vector<ReportCheck> merged;
  std::vector<int> holding;
  for (const EnsembleMember& m : members) {
    const std::vector<ReportCheck> checks = report_checks(m.series);
    for (std::size_t k = 0; k < checks.size(); ++k) {
      if (k == merged.size()) {
        merged.push_back({checks[k].id, checks[k].statement, "", true});
        holding.push_back(0);
      }
      ReportCheck& c = merged[k];
      c.measured += std::string(c.measured.empty() ? "" : "<br>") + "seed " +
                    std::to_string(m.seed) + (checks[k].holds ? " (holds): " : " (does not hold): ") +
                    checks[k].measured;
      c.holds = c.holds && checks[k].holds;
      holding[k] += checks[k].holds;
    }
  }
  for (std::size_t k = 0; k < merged.size(); ++k)
    merged[k].statement += " [holds in " + std::to_string(holding[k]) + " of " +
                           std::to_string(members.size()) + " seeds]";
  return merged;
}

int write_ensemble_report(const ReportOptions& options, const fs::path& out_dir,
                          std::vector<TestSeries> series, std::ostream& out, std::ostream& err) {
  std::vector<EnsembleMember> members;
  try {
    members = split_by_seed(std::move(series));
  } catch (const std::exception& e) {
    err << "rockfrac report: " << e.what() << "\n";
    return exit_usage;
  }
  std::vector<std::string> problems;
  std::vector<ExperimentPoint> experiments;
  try {
    if (!options.experiments_csv.empty()) experiments = read_experiment_points(options.experiments_csv);
  } catch (const std::exception& e) {
    problems.push_back(std::string("experiments: ") + e.what() + " (fig14 goes without them)");
  }
  const std::vector<EnsembleRow> rows = ensemble_rows(members);
  std::vector<StrengthRow> runs;
  std::string fragments;
  for (const EnsembleMember& m : members) {
    for (StrengthRow& r : study_strength_rows(m.series)) runs.push_back(std::move(r));
    const std::string csv = fragments_csv(m.series);
    fragments += fragments.empty() ? csv : csv.substr(csv.find('\n') + 1);
  }
  const std::vector<ReportCheck> checks = ensemble_checks(members);
  write_file_atomically(out_dir / "strengths.csv", ensemble_csv(rows));
  write_file_atomically(out_dir / "strengths.md", ensemble_markdown(rows));
  write_file_atomically(out_dir / "runs.csv", strengths_csv(runs));
  write_file_atomically(out_dir / "runs.md", strengths_markdown(runs));
  write_file_atomically(out_dir / "fragments.csv", fragments);
  write_file_atomically(out_dir / "checks.md", checks_markdown(checks));
  std::vector<std::string> pngs = write_ensemble_figures(members, rows, experiments, out_dir, problems);
  const std::string first = "seed_" + std::to_string(members.front().seed);
  FigureInputs single{&members.front().series, experiments};
  for (const std::string& png : write_figures(single, out_dir / first, problems))
    pngs.push_back(first + "/" + png);

  std::ostringstream index;
  index << "# rockfrac report of the ensemble in " << options.runs_dir.string() << "\n\n"
        << members.size() << " microstructures (polycrystal.seed";
  for (const EnsembleMember& m : members) index << " " << m.seed;
  index << "). Per test and rate: the mean over the seeds ± half its 95 % interval (Student t), "
           "and the standard deviation s; docs/reproduction.md (\"Ensembles over "
           "microstructures\") defines them.\n\n"
        << "## Strengths over the seeds\n\n" << ensemble_markdown(rows)
        << "\n## Every run\n\n" << strengths_markdown(runs) << "\n## Checks (issue 7), per seed\n\n"
        << checks_markdown(checks) << "\n## Figures\n\n";
  index << figures_markdown(pngs, problems);
  write_file_atomically(out_dir / "README.md", index.str());
  out << "rockfrac report: an ensemble of " << members.size() << " seeds, " << rows.size()
      << " rows (test, rate), " << pngs.size() << " figures; " << (out_dir / "README.md").string() << "\n";
  for (const std::string& p : problems) err << "rockfrac report: " << p << "\n";
  return problems.empty() ? exit_ok : exit_run_failed;
}

}  // namespace rockfrac::app

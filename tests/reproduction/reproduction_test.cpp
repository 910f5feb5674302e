// Issue 7's acceptance on the outputs of scripts/reproduce.sh (ROCKFRAC_REPRODUCTION_DIR):
// the report exists with every figure and table, and each finding of report_checks
// (app/study/report.h) holds. A finding that does not hold fails here with the numbers it was
// decided on; docs/reproduction.md discusses them.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/study/report.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;

const fs::path study_dir = ROCKFRAC_REPRODUCTION_DIR;

const std::vector<TestSeries>& study() {
  static const std::vector<TestSeries> series = load_report_runs(study_dir);
  return series;
}

const std::vector<ReportCheck>& checks() {
  static const std::vector<ReportCheck> all = report_checks(study());
  return all;
}

void expect_holds(const std::string& id) {
  for (const ReportCheck& c : checks())
    if (c.id == id) {
      EXPECT_TRUE(c.holds) << c.statement << "\n  measured: " << c.measured;
      return;
    }
  ADD_FAILURE() << "no check '" << id << "' in the report of " << study_dir;
}

// 1. One command made everything: every run complete, every figure and table there.
TEST(Reproduction, OneCommandMadeEveryRunFigureAndTable) {
  ASSERT_EQ(study().size(), 2u) << "expected the brazilian and ucs sweeps in " << study_dir;
  for (const TestSeries& s : study()) {
    EXPECT_EQ(s.dynamic.size(), 5u) << s.test << ": the five default rates of docs/engine.md §5.3";
    for (const ReportRun& r : s.dynamic) EXPECT_EQ(r.summary.status, "complete") << r.dir;
  }
  const fs::path report = study_dir / "report";
  for (const char* file :
       {"README.md", "strengths.csv", "strengths.md", "fragments.csv", "checks.md",
        "fig06_brazilian_force_displacement.png", "fig07_brazilian_fracture_process.png",
        "fig09_brazilian_failure_patterns.png", "fig10_ucs_stress_strain.png",
        "fig11_ucs_fracture_process.png", "fig12_ucs_all_curves.png",
        "fig13_ucs_failure_patterns.png", "fig14_dif.png", "fragments.png"})
    EXPECT_TRUE(fs::is_regular_file(report / file)) << report / file;
  EXPECT_TRUE(fs::is_regular_file(study_dir / "timings.md"));
}

TEST(Reproduction, TensileStrengthIncreasesWithRate) { expect_holds("2-brazilian"); }
TEST(Reproduction, CompressiveStrengthIncreasesWithRate) { expect_holds("2-ucs"); }
TEST(Reproduction, LowestRateDiscSplitsIntoTwoAlongTheLoadedDiameter) { expect_holds("3a"); }
TEST(Reproduction, HighestRateDiscHasMoreFragmentsAndDamageAtThePlatens) { expect_holds("3b"); }
TEST(Reproduction, DiscFirstCrackAtALowerFractionOfPeakAtTheHighestRate) {
  expect_holds("4-brazilian");
}
TEST(Reproduction, BlockFirstCrackAtALowerFractionOfPeakAtTheHighestRate) {
  expect_holds("4-ucs");
}
TEST(Reproduction, DiscPlatenForcesAgreeBeforeThePeak) { expect_holds("5-brazilian"); }
TEST(Reproduction, BlockPlatenForcesAgreeBeforeThePeak) { expect_holds("5-ucs"); }
TEST(Reproduction, DiscQuasiStaticReferenceAndBothDifs) { expect_holds("6-brazilian"); }
TEST(Reproduction, BlockQuasiStaticReferenceAndBothDifs) { expect_holds("6-ucs"); }

}  // namespace
}  // namespace rockfrac::app

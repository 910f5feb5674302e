// The pieces of `rockfrac report` that need no run: experimental points, interpolation of
// the curves, the frames of a fracture sequence, the DIFs and the checks of issue 7.
#include "app/study/report.h"

#include <gtest/gtest.h>

#include "app/study/report_figures.h"
#include "tests/app/support/test_support.h"
#include "app/study/strengths_table.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

TEST(ReportExperiments, ReadsTheShippedTensileDifs) {
  const auto points =
      read_experiment_points(test::source_dir() / "data/experiments/granite_dynamic_tensile.csv");
  ASSERT_EQ(points.size(), 7u);
  EXPECT_DOUBLE_EQ(points.front().strain_rate, 6.7);
  EXPECT_DOUBLE_EQ(points.front().dif, 2.13);
  EXPECT_NE(points.front().source.find("Saksala"), std::string::npos);
}

TEST(ReportExperiments, ErrorsNameTheFileTheLineAndTheColumn) {
  ScratchDir dir;
  const fs::path no_dif = dir.write("a.csv", "source,strain_rate_per_s\nx,1\n");
  try {
    read_experiment_points(no_dif);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a.csv: no column 'dif'"), std::string::npos) << e.what();
  }
  const fs::path bad = dir.write("b.csv", "source,strain_rate_per_s,dif\n\"x, y\",1,2\nz,fast,2\n");
  try {
    read_experiment_points(bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv:3: strain_rate_per_s and dif must be numbers"),
              std::string::npos) << e.what();
  }
}

CurveRow row(double t, double top, double bottom) {
  CurveRow r;
  r.time = t;
  r.force_top = top;
  r.force_bottom = bottom;
  r.force_average = 0.5 * (top + bottom);
  return r;
}

TEST(ReportCurves, ForceAtInterpolatesAndHoldsTheEnds) {
  const std::vector<CurveRow> c = {row(0, 0, 0), row(1, 10, 10), row(3, 30, 10)};
  EXPECT_DOUBLE_EQ(force_at(c, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(force_at(c, 0.5), 5.0);
  EXPECT_DOUBLE_EQ(force_at(c, 2.0), 15.0);
  EXPECT_DOUBLE_EQ(force_at(c, 9.0), 20.0);
}

// 20 frames at 1 us; a crack at 5.5 us starts the sequence at frame 6 and it ends at 19.
ReportRun run_with_frames(double rate, double strength) {
  ReportRun run;
  run.summary.test = "brazilian";
  run.summary.scenario = "disc";
  run.summary.strain_rate = rate;
  run.summary.strength = strength;
  run.summary.mean_pressure_at_peak = 0.5 * strength;
  run.summary.peak_force = 1.0;
  run.summary.status = "complete";
  run.summary.has_first_crack = true;
  run.summary.first_crack_before_peak = true;
  run.summary.first_crack_time = 5.5e-6;
  run.summary.first_crack_fraction = 0.9;
  for (int k = 0; k < 20; ++k) run.damage_frames.push_back({"f.png", k, k * 1e-6});
  return run;
}

TEST(ReportFrames, TheSequenceRunsFromTheFirstCrackToTheLastFrame) {
  const std::vector<RunFrame> seq = sequence_frames(run_with_frames(1, 1), 5);
  ASSERT_EQ(seq.size(), 5u);
  EXPECT_EQ(seq.front().index, 6);
  EXPECT_EQ(seq.back().index, 19);
  for (std::size_t k = 1; k < seq.size(); ++k) EXPECT_GT(seq[k].index, seq[k - 1].index);
}

TestSeries study(std::vector<double> strengths) {
  TestSeries s;
  s.test = "brazilian";
  s.reference = run_with_frames(0.1, 2.0);
  double rate = 1.0;
  for (double strength : strengths) {
    s.dynamic.push_back(run_with_frames(rate, strength));
    rate *= 10;
  }
  return s;
}

const ReportCheck& check(const std::vector<ReportCheck>& checks, const std::string& id) {
  for (const ReportCheck& c : checks)
    if (c.id == id) return c;
  throw std::runtime_error("no check " + id);
}

TEST(ReportDif, BothNormalisations) {
  const TestSeries s = study({4.0, 6.0});
  const DifValues d = dif_of(s, s.dynamic[1]);
  EXPECT_DOUBLE_EQ(d.strength_by_lowest, 1.5);
  EXPECT_DOUBLE_EQ(d.strength_by_reference, 3.0);
  EXPECT_DOUBLE_EQ(d.pressure_by_lowest, 1.5);
  EXPECT_DOUBLE_EQ(d.pressure_by_reference, 3.0);
}

// The study's strengths table: the sweep's columns (SI) with the study's among them.
TEST(ReportStrengths, TheStudyTableHasTheSweepColumnsAndItsOwn) {
  const std::vector<TestSeries> series = {study({4.0, 6.0})};  // the rows point into it
  const std::vector<StrengthRow> rows = study_strength_rows(series);
  ASSERT_EQ(rows.size(), 3u);
  const std::string csv = strengths_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find(",fragments,")),
            "test,run,strain_rate_per_s,reference,peak_force_N_per_m,strength_Pa,time_of_peak_s,"
            "first_crack_time_s,dif_by_lowest,dif_by_reference,first_crack_fraction_of_peak,"
            "first_gap_fraction_of_peak,onset_centroid_over_D,platen_imbalance_to_peak,"
            "mean_pressure_at_peak_Pa,pressure_dif_by_lowest,pressure_dif_by_reference");
  // the reference first; DIF 1 at the lowest dynamic rate; an SI strength of 6 Pa
  // (issue 11's columns unknown: empty)
  EXPECT_NE(csv.find("\nbrazilian,disc,0.1,true,1,2,0,5.5e-6,0.5000,1.0000,0.9,,,,1,"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\nbrazilian,disc,10,false,1,6,0,5.5e-6,1.5000,3.0000,0.9,,,,3,"),
            std::string::npos)
      << csv;
  const std::string md = strengths_markdown(rows);
  EXPECT_NE(md.find("| brazilian | disc | 1 | no | 0.001 | 4e-06 |"), std::string::npos) << md;
}

TEST(ReportChecks, EachFindingCanFail) {
  TestSeries rising = study({4.0, 5.0, 6.0});
  rising.dynamic.back().summary.first_crack_fraction = 0.6;
  rising.dynamic.back().summary.fragments = 9;
  rising.dynamic.back().platen_zone_cracked = 0.3;
  rising.dynamic.back().interior_cracked = 0.1;
  rising.dynamic.back().platen_zone_crushed = 0.2;  // A3's crushed zones (3b)
  rising.dynamic.back().interior_crushed = 0.05;
  rising.dynamic.front().main_fragments = 2;
  rising.dynamic.front().split_along_loaded_diameter = true;
  rising.dynamic.front().summary.fragments = 2;
  const auto good = report_checks({rising});
  for (const char* id : {"2-brazilian", "3a", "3b", "4-brazilian", "5-brazilian", "6-brazilian"})
    EXPECT_TRUE(check(good, id).holds) << id << ": " << check(good, id).measured;

  TestSeries bad = rising;
  bad.dynamic[1].summary.strength = 3.0;                     // not increasing
  bad.dynamic.front().split_along_loaded_diameter = false;   // no split
  bad.dynamic.back().summary.first_crack_before_peak = false;  // crack after the peak
  bad.dynamic.back().summary.fragments = 2;                  // no more fragments
  bad.dynamic[1].platen_force_mismatch = 0.06;               // above 5 %
  bad.reference->summary.status = "interrupted";
  const auto failing = report_checks({bad});
  for (const char* id : {"2-brazilian", "3a", "3b", "4-brazilian", "5-brazilian", "6-brazilian"})
    EXPECT_FALSE(check(failing, id).holds) << id << ": " << check(failing, id).measured;
  EXPECT_NE(check(failing, "5-brazilian").measured.find("6.0 % at 10 /s"), std::string::npos)
      << check(failing, "5-brazilian").measured;
}

// A4: a crack before the peak at the highest rate is earlier than one after the peak at the
// lowest rate, whatever the fraction of the peak on the falling branch; one after the peak at
// the highest rate is never earlier.
TEST(ReportChecks, ACrackBeforeThePeakIsEarlierThanOneAfterIt) {
  TestSeries s = study({4.0, 5.0, 6.0});
  RunResult& low = s.dynamic.front().summary;
  RunResult& high = s.dynamic.back().summary;
  low.first_crack_before_peak = false;
  low.first_crack_fraction = 0.5;  // after the peak, on the falling branch
  high.first_crack_fraction = 0.7;
  EXPECT_TRUE(check(report_checks({s}), "4-brazilian").holds);
  high.first_crack_before_peak = false;
  EXPECT_FALSE(check(report_checks({s}), "4-brazilian").holds);
  high.first_crack_before_peak = true;
  low.first_crack_before_peak = true;  // both before: the fractions decide
  EXPECT_FALSE(check(report_checks({s}), "4-brazilian").holds);
  low.first_crack_fraction = 0.9;
  EXPECT_TRUE(check(report_checks({s}), "4-brazilian").holds);
  high.has_first_crack = false;
  EXPECT_FALSE(check(report_checks({s}), "4-brazilian").holds);
}

// A3's crushed zones are the UTSS (shear/crushing) damage at the platens: a high-rate disc whose
// platen zones hold more of the split crack (D >= 0.99) but less crushing does not show them.
TEST(ReportChecks, CrushedZonesAreShearDamageNotTheSplitCrack) {
  TestSeries s = study({4.0, 5.0, 6.0});
  s.dynamic.back().summary.fragments = 9;
  s.dynamic.front().summary.fragments = 2;
  s.dynamic.back().platen_zone_cracked = 0.4;  // more cracked at the platens than at the low rate
  s.dynamic.front().platen_zone_cracked = 0.2;
  s.dynamic.back().platen_zone_crushed = 0.01;  // but less crushed
  s.dynamic.front().platen_zone_crushed = 0.02;
  EXPECT_FALSE(check(report_checks({s}), "3b").holds) << check(report_checks({s}), "3b").measured;
  s.dynamic.back().platen_zone_crushed = 0.05;
  s.dynamic.back().interior_crushed = 0.06;  // crushed everywhere, not at the platens
  EXPECT_FALSE(check(report_checks({s}), "3b").holds);
  s.dynamic.back().interior_crushed = 0.001;
  const ReportCheck held = check(report_checks({s}), "3b");
  EXPECT_TRUE(held.holds) << held.measured;
  EXPECT_NE(held.measured.find("crushed (D_s >= 0.99) within 5 mm of the platens 5.0 % vs 2.0 %"),
            std::string::npos) << held.measured;
}

}  // namespace
}  // namespace rockfrac::app

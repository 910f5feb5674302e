// The statistics of an ensemble report (app/study/ensemble.h) on hand-made runs: Student t,
// mean, s.d. and interval, the split by seed and its refusals, the rows per test and rate,
// and the band of the curves (app/study/ensemble_figures.h).
#include "app/study/ensemble.h"

#include <gtest/gtest.h>

#include "app/study/ensemble_figures.h"

namespace rockfrac::app {
namespace {

TEST(Ensemble, StudentTQuantilesMatchTheTableAndTheExpansion) {
  EXPECT_NEAR(student_t_975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t_975(3), 3.182, 1e-3);
  EXPECT_NEAR(student_t_975(7), 2.365, 1e-3);
  EXPECT_NEAR(student_t_975(30), 2.042, 1e-3);
  EXPECT_NEAR(student_t_975(40), 2.021, 1e-3);   // published tables
  EXPECT_NEAR(student_t_975(120), 1.980, 1e-3);
  EXPECT_NEAR(student_t_975(1000000), 1.960, 1e-3);
  for (int dof = 1; dof < 200; ++dof) EXPECT_GT(student_t_975(dof), student_t_975(dof + 1));
  EXPECT_TRUE(std::isnan(student_t_975(0)));
}

TEST(Ensemble, StatisticsOfFourValues) {
  // 1, 2, 3, 6: mean 3, s^2 = (4 + 1 + 0 + 9) / 3, half width t_3 s / 2.
  const Statistic s = statistic_of({1, 2, 3, 6});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.sd, std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_NEAR(s.ci_high - s.mean, 3.1824463 * std::sqrt(14.0 / 3.0) / 2.0, 1e-6);
  EXPECT_NEAR(s.mean - s.ci_low, s.ci_high - s.mean, 1e-12);
}

TEST(Ensemble, UnknownValuesAreLeftOutAndOneValueHasNoInterval) {
  const Statistic s = statistic_of({NAN, 4.0, NAN});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_TRUE(std::isnan(s.sd));
  EXPECT_TRUE(std::isnan(s.ci_low));
  EXPECT_EQ(statistic_of({}).n, 0);
}

// A run of `test` at `rate` on `seed`: strength, mean pressure and a three-row curve.
ReportRun run_of(const std::string& test, double rate, std::uint64_t seed, double strength) {
  ReportRun r;
  r.dir = test + "_" + std::to_string(rate) + "_" + std::to_string(seed);
  r.summary.test = test;
  r.summary.scenario = r.dir.string();
  r.summary.strain_rate = rate;
  r.summary.strength = strength;
  r.summary.peak_force = strength;
  r.summary.mean_pressure_at_peak = 0.5 * strength;
  r.summary.time_of_peak = 2.0;
  r.summary.fragments = static_cast<int>(seed);
  r.summary.loaded_width = 1.0;  // the block: stress = P / W
  r.config.simulation.loading.strain_rate = rate;
  r.config.simulation.polycrystal.seed = seed;
  r.config.scenario.name = r.dir.string();
  for (double t : {0.0, 1.0, 2.0}) {
    CurveRow row;
    row.time = t;
    row.nominal_strain = 1e-3 * t * (1.0 + 0.1 * static_cast<double>(seed));
    row.force_average = strength * t / 2.0;
    row.force_top = row.force_average * (1.0 + 0.01 * static_cast<double>(seed));
    row.force_bottom = row.force_average;
    r.curves.push_back(row);
  }
  return r;
}

std::vector<TestSeries> ucs_ensemble() {
  std::vector<ReportRun> runs;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    runs.push_back(run_of("ucs", 10.0, seed, 100.0 + seed));
    runs.push_back(run_of("ucs", 50.0, seed, 200.0 + 2 * seed));
  }
  return {make_series("ucs", std::move(runs))};
}

// The lowest rate is a quasi-static reference only with two dynamic rates above it: an
// ensemble of 1 and 50 /s normalises by its 1 /s runs as the lowest rate, and its rate
// checks compare 1 with 50 /s (with 1 /s as a reference they had one rate to compare).
TEST(Ensemble, TwoRatesAFactorFiftyApartHaveNoReference) {
  std::vector<ReportRun> two;
  two.push_back(run_of("ucs", 1.0, 1, 100.0));
  two.push_back(run_of("ucs", 50.0, 1, 150.0));
  const TestSeries pair = make_series("ucs", std::move(two));
  EXPECT_FALSE(pair.reference.has_value());
  ASSERT_EQ(pair.dynamic.size(), 2u);
  EXPECT_DOUBLE_EQ(dif_of(pair, pair.dynamic[1]).strength_by_lowest, 1.5);

  std::vector<ReportRun> three;
  for (double rate : {0.1, 1.0, 50.0}) three.push_back(run_of("ucs", rate, 1, 100.0 + rate));
  const TestSeries study = make_series("ucs", std::move(three));
  ASSERT_TRUE(study.reference.has_value());
  EXPECT_DOUBLE_EQ(study.reference->summary.strain_rate, 0.1);
  EXPECT_EQ(study.dynamic.size(), 2u);
}

TEST(Ensemble, RunsSplitBySeedWithTheirOwnDifs) {
  const std::vector<TestSeries> all = ucs_ensemble();
  EXPECT_TRUE(is_ensemble(all));
  const std::vector<EnsembleMember> members = split_by_seed(all);
  ASSERT_EQ(members.size(), 3u);
  EXPECT_EQ(members[0].seed, 1u);
  ASSERT_EQ(members[1].series.size(), 1u);
  ASSERT_EQ(members[1].series[0].dynamic.size(), 2u);
  EXPECT_DOUBLE_EQ(dif_of(members[1].series[0], members[1].series[0].dynamic[1]).strength_by_lowest,
                   204.0 / 102.0);

  const std::vector<EnsembleRow> rows = ensemble_rows(members);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].seeds.size(), 3u);
  const std::vector<EnsembleMeasure>& m = ensemble_measures();
  auto stat = [&](const EnsembleRow& row, const std::string& name) {
    for (std::size_t k = 0; k < m.size(); ++k)
      if (m[k].csv_name == name) return row.stats[k];
    ADD_FAILURE() << "no measure " << name;
    return Statistic{};
  };
  EXPECT_DOUBLE_EQ(stat(rows[1], "strength_Pa").mean, 204.0);
  EXPECT_DOUBLE_EQ(stat(rows[1], "strength_Pa").sd, 2.0);
  EXPECT_DOUBLE_EQ(stat(rows[0], "dif_by_lowest").mean, 1.0);
  EXPECT_NEAR(stat(rows[1], "dif_by_lowest").mean, (202.0 / 101 + 204.0 / 102 + 206.0 / 103) / 3, 1e-12);
  EXPECT_EQ(stat(rows[1], "dif_by_reference").n, 0);  // no reference run
  EXPECT_DOUBLE_EQ(stat(rows[1], "fragments").mean, 2.0);
  EXPECT_NEAR(stat(rows[1], "platen_difference_at_peak").mean, 0.02, 1e-12);  // 1, 2, 3 %
  const std::string csv = ensemble_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')).find("test,strain_rate_per_s,reference,seeds,strength_Pa_mean,"
                                               "strength_Pa_sd,strength_Pa_ci95_low"), 0u);
  EXPECT_NE(csv.find("ucs,50,false,3,204,2,"), std::string::npos) << csv;
  EXPECT_NE(ensemble_markdown(rows).find("| ucs | 50 | 3 |"), std::string::npos);
}

TEST(Ensemble, RunsThatDifferInMoreThanTheSeedAreRefused) {
  std::vector<TestSeries> all = ucs_ensemble();
  all[0].dynamic[1].config.simulation.lattice.spacing = 1e-3;
  try {
    split_by_seed(all);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("differ in more than polycrystal.seed"), std::string::npos)
        << e.what();
  }
  all = ucs_ensemble();
  all[0].dynamic[1].config.simulation.polycrystal.seed = all[0].dynamic[0].config.simulation.polycrystal.seed;
  EXPECT_THROW(split_by_seed(all), std::runtime_error);
}

TEST(Ensemble, TheDefaultSeedComesFirst) {
  std::vector<ReportRun> runs = {run_of("ucs", 10.0, 3, 1.0), run_of("ucs", 10.0, 20140808, 1.0)};
  const std::vector<EnsembleMember> members = split_by_seed({make_series("ucs", std::move(runs))});
  ASSERT_EQ(members.size(), 2u);
  EXPECT_EQ(members[0].seed, 20140808u);
}

TEST(Ensemble, TheBandIsTheMeanAndSpreadOfTheCurvesOnACommonStrainGrid) {
  const ReportRun a = run_of("ucs", 10.0, 0, 100.0);  // strain 0, 1e-3, 2e-3; stress 0, 50, 100
  ReportRun b = run_of("ucs", 10.0, 0, 200.0);        // the same strains, twice the stress
  b.curves.back().nominal_strain = 3e-3;               // longer: the grid ends at a's 2e-3
  const CurveBand band = curve_band({&a, &b}, 5);
  ASSERT_EQ(band.strain.size(), 5u);
  EXPECT_DOUBLE_EQ(band.strain.back(), 2e-3);
  EXPECT_NEAR(band.mean[2], (50.0 + 100.0) / 2, 1e-9);  // at 1e-3
  EXPECT_NEAR(band.sd[2], std::sqrt(2.0) * 25.0, 1e-9);
  // at 2e-3: a 100; b between (1e-3, 100) and (3e-3, 200): 150
  EXPECT_NEAR(band.mean[4], 125.0, 1e-9);
}

}  // namespace
}  // namespace rockfrac::app

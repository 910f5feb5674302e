// Per-particle Weibull scatter of strength (and optionally modulus), docs/specimen.md §6.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/specimen/weibull.h"
#include "tests/specimen/specimen_fixture.h"

namespace rockfrac {
namespace {

struct Moments {
  double mean = 0.0, sd = 0.0;
  int n = 0;
};

Moments moments_of_mineral(const std::vector<double>& w, const std::vector<int>& mineral, int k) {
  Moments m;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i)
    if (mineral[i] == k) sum += w[i], ++m.n;
  m.mean = sum / m.n;
  for (std::size_t i = 0; i < w.size(); ++i)
    if (mineral[i] == k) sum2 += (w[i] - m.mean) * (w[i] - m.mean);
  m.sd = std::sqrt(sum2 / (m.n - 1));
  return m;
}

// The closed-form coefficients of variation quoted in docs/specimen.md §6 (to their 3 decimals).
TEST(Weibull, CoefficientOfVariationMatchesTheQuotedValues) {
  EXPECT_NEAR(weibull_cv(50.0), 0.025, 0.0005);
  EXPECT_NEAR(weibull_cv(5.0), 0.229, 0.0005);
  EXPECT_NEAR(weibull_cv(10.0), 0.120, 0.0005);
}

// The inverse CDF: w(xi) at the median xi = 1/2 is (ln 2)^(1/m) / Gamma(1 + 1/m).
TEST(Weibull, ScaleAtTheMedianDraw) {
  EXPECT_DOUBLE_EQ(weibull_scale(0.5, 5.0, WeibullConvention::scale_equals_mean),
                   std::pow(std::log(2.0), 0.2));
  EXPECT_DOUBLE_EQ(weibull_scale(0.5, 5.0, WeibullConvention::mean_preserving),
                   std::pow(std::log(2.0), 0.2) / std::tgamma(1.2));
}

// Acceptance 5: per mineral, the sample mean of w is within 3 standard errors of 1 and the
// sample CV within 10 % of cv(m) (feldspar m = 50, quartz 5, biotite 10 [P]).
TEST(Weibull, StrengthScaleOfN1HasMeanOneAndTheWeibullSpreadPerMineral) {
  const testing::DefaultSamples s;
  for (int k = 0; k < 3; ++k) {
    const double m = s.config.minerals[k].weibull_m;
    const Moments w = moments_of_mineral(s.n1.strength_scale, s.n1.mineral, k);
    const double standard_error = w.sd / std::sqrt(w.n);
    std::printf("%-8s m = %4.0f: n = %5d, mean %.5f (SE %.5f), cv %.4f (Weibull %.4f)\n",
                s.config.minerals[k].name.c_str(), m, w.n, w.mean, standard_error, w.sd / w.mean,
                weibull_cv(m));
    EXPECT_LE(std::abs(w.mean - 1.0), 3.0 * standard_error) << s.config.minerals[k].name;
    EXPECT_NEAR(w.sd / w.mean / weibull_cv(m), 1.0, 0.10) << s.config.minerals[k].name;
  }
}

// The RFPA convention: mean Gamma(1 + 1/m) (0.918 for m = 5), same CV.
TEST(Weibull, ScaleEqualsMeanConventionHasMeanGamma) {
  SimulationConfig config;
  config.polycrystal.weibull = WeibullConvention::scale_equals_mean;
  const Specimen n1 = build_n1_specimen(config);
  for (int k = 0; k < 3; ++k) {
    const double m = config.minerals[k].weibull_m;
    const Moments w = moments_of_mineral(n1.strength_scale, n1.mineral, k);
    EXPECT_LE(std::abs(w.mean - std::tgamma(1.0 + 1.0 / m)), 3.0 * w.sd / std::sqrt(w.n)) << k;
  }
}

// Defaults: strength scattered, modulus not. With scatter_modulus the modulus gets its own
// draw: same distribution, uncorrelated with the strength (quartz: |r| < 4 / sqrt(n) ~ 0.04).
TEST(Weibull, ModulusScatterIsOptionalAndIndependent) {
  const testing::DefaultSamples plain;
  for (double e : plain.n1.modulus_scale) ASSERT_EQ(e, 1.0);
  SimulationConfig config;
  config.polycrystal.scatter_modulus = true;
  const Specimen n1 = build_n1_specimen(config);
  EXPECT_EQ(n1.strength_scale, plain.n1.strength_scale);  // the strength stream is unchanged
  const Moments w = moments_of_mineral(n1.strength_scale, n1.mineral, 1);
  const Moments e = moments_of_mineral(n1.modulus_scale, n1.mineral, 1);
  EXPECT_NEAR(e.sd / e.mean / weibull_cv(5.0), 1.0, 0.10);
  double covariance = 0.0;
  for (std::size_t i = 0; i < n1.size(); ++i)
    if (n1.mineral[i] == 1) covariance += (n1.strength_scale[i] - w.mean) * (n1.modulus_scale[i] - e.mean);
  const double r = covariance / (w.n - 1) / (w.sd * e.sd);
  EXPECT_LT(std::abs(r), 4.0 / std::sqrt(w.n)) << "strength-modulus correlation " << r;

  config.polycrystal.scatter_strength = false;
  for (double v : build_n1_specimen(config).strength_scale) ASSERT_EQ(v, 1.0);
}

TEST(Weibull, RejectsANonPositiveModulusNamingTheMineral) {
  SimulationConfig config;
  config.minerals[2].weibull_m = 0.0;
  try {
    build_n1_specimen(config);
    FAIL() << "weibull_m = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("minerals.biotite.weibull_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace rockfrac

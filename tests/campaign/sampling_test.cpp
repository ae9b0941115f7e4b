// Sampling designs and distributions against independent facts: published quantiles, the
// unscrambled Sobol' points SciPy prints, the net property of scrambled points, one sample per
// stratum for Latin hypercubes, exact run counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "fdi/sampling/design.hpp"
#include "fdi/sampling/distribution.hpp"
#include "fdi/sampling/sobol.hpp"

namespace fdi {
namespace sampling_test {

TEST(Distribution, NormalQuantileMatchesTables) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.841344746068543), 1.0, 1e-13);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-10);
  for (double u = 1e-12; u < 1.0; u = u < 0.5 ? u * 3.0 : 1.0 - (1.0 - u) / 3.0) {
    EXPECT_NEAR(normal_cdf(normal_quantile(u)), u, 1e-14 * std::max(1.0, u / (1.0 - u))) << u;
    if (1.0 - u < 1e-12) break;
  }
}

TEST(Distribution, TruncatedNormalStaysInsideWithTheTheoreticalMean) {
  Distribution d{Distribution::Kind::truncated_normal, 25.0, 3.0, 15.0, 28.0, {}};
  ASSERT_TRUE(d.is_valid(nullptr));
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = d.quantile((i + 0.5) / n);
    ASSERT_GE(x, 15.0);
    ASSERT_LE(x, 28.0);
    sum += x;
  }
  const double alpha = (15.0 - 25.0) / 3.0, beta = (28.0 - 25.0) / 3.0;
  const auto pdf = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); };
  const double mean = 25.0 + 3.0 * (pdf(alpha) - pdf(beta)) / (normal_cdf(beta) - normal_cdf(alpha));
  EXPECT_NEAR(sum / n, mean, 1e-3);
}

TEST(Distribution, LogUniformAndChoice) {
  Distribution lu{Distribution::Kind::log_uniform, 1.0, 100.0, 0, 0, {}};
  EXPECT_NEAR(lu.quantile(0.5), 10.0, 1e-12);
  Distribution c{Distribution::Kind::choice, 0, 0, 0, 0, {3.0, 5.0, 7.0}};
  EXPECT_EQ(c.quantile(0.01), 3.0);
  EXPECT_EQ(c.quantile(0.5), 5.0);
  EXPECT_EQ(c.quantile(0.999), 7.0);
  std::string why;
  EXPECT_FALSE((Distribution{Distribution::Kind::log_uniform, 0.0, 1.0, 0, 0, {}}).is_valid(&why));
  EXPECT_EQ(why, "log_uniform needs [low, high] with 0 < low < high, got [0, 1]");
}

TEST(Sobol, UnscrambledPointsAreSciPys) {
  // scipy.stats.qmc.Sobol(d=3, scramble=False).random(8)
  const double expected[8][3] = {{0, 0, 0},         {0.5, 0.5, 0.5},       {0.75, 0.25, 0.25},
                                 {0.25, 0.75, 0.75}, {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125},
                                 {0.625, 0.125, 0.875}, {0.125, 0.625, 0.375}};
  const SobolSequence s(3, false, 0);
  for (std::uint32_t i = 0; i < 8; ++i) {
    const auto p = s.point(i);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(p[j], expected[i][j]) << i << "," << j;
  }
}

TEST(Sobol, ScrambledPointsKeepTheNetProperty) {
  // First two dimensions of Sobol' are a (0, m, 2)-net in base 2: every box of 2^a x 2^(m-a)
  // equal parts holds exactly one of the first 2^m points; the scramble must keep that.
  const int m = 8, n = 1 << m;
  const SobolSequence s(5, true, 1234);
  std::vector<std::vector<double>> pts;
  for (int i = 0; i < n; ++i) pts.push_back(s.point(static_cast<std::uint32_t>(i)));
  for (int a = 0; a <= m; ++a) {
    std::set<std::pair<int, int>> boxes;
    for (const auto& p : pts) boxes.insert({static_cast<int>(p[0] * (1 << a)), static_cast<int>(p[1] * (1 << (m - a)))});
    EXPECT_EQ(static_cast<int>(boxes.size()), n) << "a = " << a;
  }
  for (int j = 0; j < 5; ++j) {  // each dimension alone: one point per 1/n stratum
    std::set<int> strata;
    for (const auto& p : pts) strata.insert(static_cast<int>(p[j] * n));
    EXPECT_EQ(static_cast<int>(strata.size()), n) << "dimension " << j;
  }
  const SobolSequence other(5, true, 1235);
  EXPECT_NE(other.point(3)[0], pts[3][0]);
  EXPECT_THROW(SobolSequence(kSobolMaxDimensions + 1, true, 0), std::invalid_argument);
}

MonteCarloDesign two_parameter_design(MonteCarloDesign::Sampler sampler, int runs) {
  MonteCarloDesign d;
  d.runs = runs;
  d.sampler = sampler;
  d.draws = {{"mass_kg", {Distribution::Kind::uniform, 250000.0, 330000.0, 0, 0, {}}},
             {"xcg_pct_mac", {Distribution::Kind::truncated_normal, 25.0, 3.0, 15.0, 33.0, {}}}};
  return d;
}

TEST(MonteCarlo, LatinHypercubeHasOneSamplePerStratum) {
  const int n = 100;
  const auto samples = draw_monte_carlo(two_parameter_design(MonteCarloDesign::Sampler::latin_hypercube, n), 7);
  ASSERT_EQ(static_cast<int>(samples.size()), n);
  std::set<int> strata;
  for (const auto& s : samples) strata.insert(static_cast<int>((s.values[0].value - 250000.0) / 80000.0 * n));
  EXPECT_EQ(static_cast<int>(strata.size()), n);
}

TEST(MonteCarlo, RandomDrawsAreReproducibleAndStableWhenRunsAreAdded) {
  const auto a = draw_monte_carlo(two_parameter_design(MonteCarloDesign::Sampler::random, 10), 42);
  const auto b = draw_monte_carlo(two_parameter_design(MonteCarloDesign::Sampler::random, 20), 42);
  const auto c = draw_monte_carlo(two_parameter_design(MonteCarloDesign::Sampler::random, 10), 43);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].values[0].value, b[i].values[0].value);
    EXPECT_EQ(a[i].values[1].value, b[i].values[1].value);
  }
  EXPECT_NE(a[0].values[0].value, c[0].values[0].value);
  // Uniform mean and truncation, statistically: mean within 5 sigma / sqrt(N).
  const auto big = draw_monte_carlo(two_parameter_design(MonteCarloDesign::Sampler::random, 4000), 1);
  double sum = 0.0;
  for (const auto& s : big) {
    sum += s.values[0].value;
    EXPECT_GE(s.values[1].value, 15.0);
    EXPECT_LE(s.values[1].value, 33.0);
  }
  const double sigma = 80000.0 / std::sqrt(12.0);
  EXPECT_NEAR(sum / 4000.0, 290000.0, 5.0 * sigma / std::sqrt(4000.0));
}

TEST(Parametric, SeedZeroCountOf152AndCornerOrder) {
  ParametricDesign d;
  for (int i = 0; i < 19; ++i) d.points.push_back({{"altitude_ft", 20000.0 + 1000.0 * i}});
  d.extremes = ParametricDesign::Extremes::corners;
  d.extremes_over = {{"cl_alpha_scale", {0.9, 1.1}}, {"alpha_bias_deg", {-0.3, 0.3}}, {"iru_bias_scale", {-1.0, 1.0}}};
  EXPECT_EQ(d.size(), 152u);
  const auto s = expand_parametric(d);
  ASSERT_EQ(s.size(), 152u);
  EXPECT_EQ(s[0].key, "p000");
  EXPECT_EQ(s[151].key, "p151");
  // Corner c: bit k picks the high value of parameter k.
  ASSERT_EQ(s[5].values.size(), 4u);
  EXPECT_EQ(s[5].values[0].value, 20000.0);
  EXPECT_EQ(s[5].values[1].value, 1.1);   // bit 0 of 5
  EXPECT_EQ(s[5].values[2].value, -0.3);  // bit 1
  EXPECT_EQ(s[5].values[3].value, 1.0);   // bit 2
  EXPECT_EQ(s[8].values[0].value, 21000.0);
  std::set<std::vector<double>> distinct;
  for (const auto& x : s) {
    std::vector<double> v;
    for (const auto& p : x.values) v.push_back(p.value);
    distinct.insert(v);
  }
  EXPECT_EQ(distinct.size(), 152u);
}

TEST(Parametric, GridIsTheCartesianProductAndMinMaxTwoRuns) {
  ParametricDesign d;
  d.grid = {{"altitude_ft", {25000, 35000}}, {"mach", {0.7, 0.8, 0.85}}};
  d.extremes = ParametricDesign::Extremes::min_max;
  d.extremes_over = {{"mass_kg", {250000, 330000}}, {"xcg_pct_mac", {15, 33}}};
  const auto s = expand_parametric(d);
  ASSERT_EQ(s.size(), 12u);
  EXPECT_EQ(s[0].values[0].value, 25000);
  EXPECT_EQ(s[0].values[1].value, 0.7);
  EXPECT_EQ(s[0].values[2].value, 250000);
  EXPECT_EQ(s[1].values[2].value, 330000);
  EXPECT_EQ(s[1].values[3].value, 33);
  EXPECT_EQ(s[2].values[1].value, 0.8);
  EXPECT_EQ(s[11].values[0].value, 35000);
  EXPECT_EQ(s[11].values[1].value, 0.85);
}

}  // namespace sampling_test
}  // namespace fdi

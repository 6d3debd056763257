// framework/engine/random.hpp (SplitMix64, uniforms, Box-Muller normals) and BandLimitedWhiteNoise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "blocks/generic/band_limited_white_noise.hpp"
#include "framework/engine/random.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::noise_test {
namespace {

using testing::BlockHarness;
using testing::make_block;

// An independent, straightforward implementation of docs/scenario.md section 2.
struct ReferenceGenerator {
  std::uint64_t s;
  std::uint64_t next() {
    s += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>((next() >> 11) + 1) * std::ldexp(1.0, -53); }
  double normal() {
    const double u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
};

TEST(SplitMix64, PublishedReferenceOutputs) {
  // The first five outputs for seed 1234567 (Rosetta Code, "Pseudo-random numbers/Splitmix64").
  SplitMix64 g(1234567);
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                    9817491932198370423ULL, 4593380528125082431ULL,
                                    16408922859458223821ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(g.next(), e);
  // The first output for seed 0.
  EXPECT_EQ(SplitMix64(0).next(), 0xE220A8397B1DCDAFULL);
}

TEST(SplitMix64, MatchesTheReferenceLoop) {
  for (std::uint64_t seed :
       {std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{123456789}, ~std::uint64_t{0}}) {
    SplitMix64 a(seed), b(seed), c(seed);
    ReferenceGenerator ra{seed}, rb{seed}, rc{seed};
    for (int i = 0; i < 1000; ++i) {
      ASSERT_EQ(a.next(), ra.next()) << "seed " << seed << ", draw " << i;
      ASSERT_EQ(b.uniform(), rb.uniform()) << "seed " << seed << ", draw " << i;
      ASSERT_EQ(c.normal(), rc.normal()) << "seed " << seed << ", draw " << i;
    }
    // The state after m calls is seed + m * gamma (mod 2^64).
    EXPECT_EQ(a.state(), seed + 1000 * 0x9E3779B97F4A7C15ULL);
  }
}

TEST(SplitMix64, FirstNormalsOfSeedOne) {
  // Computed from the exact uniforms with 200-bit arithmetic (Python mpmath), independently
  // of any libm: the first three normals of the scenario's seed.
  const double expected[] = {-0.028249746095854197771, -0.22791952286763477528,
                             0.10309095168574070512};
  SplitMix64 g(1);
  for (int i = 0; i < 3; ++i) {
    const double n = g.normal();
    std::printf("seed 1, normal %d: %.17g\n", i, n);
    EXPECT_NEAR(n, expected[i], 1e-15) << "normal " << i;
  }
}

TEST(SplitMix64, UniformIsInTheHalfOpenUnitInterval) {
  // The extremes of ((bits >> 11) + 1) * 2^-53: 2^-53 (never 0) and exactly 1.
  EXPECT_EQ(random_detail::to_uniform(0), std::ldexp(1.0, -53));
  EXPECT_EQ(random_detail::to_uniform(~std::uint64_t{0}), 1.0);
  EXPECT_EQ(random_detail::to_uniform(std::uint64_t{1} << 63), 0.5 + std::ldexp(1.0, -53));
  SplitMix64 g(7);
  for (int i = 0; i < 10000; ++i) {
    const double u = g.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LE(u, 1.0);
  }
}

TEST(SplitMix64, CounterBasedDrawsEqualTheStream) {
  for (std::uint64_t seed : {std::uint64_t{1}, std::uint64_t{5}, ~std::uint64_t{0} - 3}) {
    SplitMix64 bits(seed), uniforms(seed), normals(seed);
    for (std::uint64_t m = 0; m < 2000; ++m) {
      ASSERT_EQ(splitmix64_at(seed, m), bits.next()) << "seed " << seed << ", index " << m;
      ASSERT_EQ(uniform_at(seed, m), uniforms.uniform()) << "seed " << seed << ", index " << m;
      ASSERT_EQ(normal_at(seed, m), normals.normal()) << "seed " << seed << ", index " << m;
    }
  }
  // Far into the stream: index 10^12 without drawing 10^12 values.
  const std::uint64_t m = 1000000000000ULL;
  SplitMix64 g(1 + m * 0x9E3779B97F4A7C15ULL);  // the state after m draws from seed 1
  EXPECT_EQ(splitmix64_at(1, m), g.next());
  static_assert(splitmix64_at(1234567, 0) == 6457827717110365317ULL);
}

// Sample mean and variance of n draws; the tolerances are 4 standard errors.
struct Moments {
  double mean = 0.0, variance = 0.0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.variance += (x - m.mean) * (x - m.mean);
  m.variance /= static_cast<double>(v.size() - 1);
  return m;
}

TEST(SplitMix64, NormalMomentsOver1e5Samples) {
  constexpr int n = 100000;
  SplitMix64 g(1);
  std::vector<double> v(n);
  for (double& x : v) x = g.normal();
  const Moments m = moments(v);
  // Standard errors for N(0, 1): mean 1/sqrt(n) = 0.0032, variance sqrt(2/n) = 0.0045.
  EXPECT_NEAR(m.mean, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(m.variance, 1.0, 4.0 * std::sqrt(2.0 / n));
  // Successive draws are uncorrelated: the lag-1 correlation's standard error is 1/sqrt(n).
  double lag1 = 0.0;
  for (int i = 1; i < n; ++i) lag1 += (v[i] - m.mean) * (v[i - 1] - m.mean);
  lag1 /= (n - 1) * m.variance;
  EXPECT_NEAR(lag1, 0.0, 4.0 / std::sqrt(n));
  // The fraction within one sigma is 0.6827 (standard error sqrt(p (1 - p) / n) = 0.0015).
  int inside = 0;
  for (double x : v) inside += std::fabs(x) < 1.0;
  EXPECT_NEAR(inside / static_cast<double>(n), 0.682689, 4.0 * std::sqrt(0.6827 * 0.3173 / n));
}

TEST(SplitMix64, UniformMomentsOver1e5Samples) {
  constexpr int n = 100000;
  SplitMix64 g(2);
  std::vector<double> v(n);
  for (double& x : v) x = g.uniform();
  const Moments m = moments(v);
  // U(0, 1]: mean 1/2 (standard error sqrt(1/12/n)), variance 1/12 (standard error
  // sqrt((1/80 - 1/144) / n) = sqrt(1/180/n)).
  EXPECT_NEAR(m.mean, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(m.variance, 1.0 / 12.0, 4.0 * std::sqrt(1.0 / 180.0 / n));
}

TEST(BandLimitedWhiteNoise, Structure) {
  blocks::BandLimitedWhiteNoise block(Eigen::Vector3d(1.0, 2.0, 0.5), SampleTime{0.1, 0.0}, 1);
  EXPECT_EQ(block.input_ports().size(), 0u);
  ASSERT_EQ(block.output_ports().size(), 1u);
  EXPECT_EQ(block.output_ports()[0].name, "y");
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  ASSERT_TRUE(block.is_discrete());
  EXPECT_EQ(*block.sample_time(), (SampleTime{0.1, 0.0}));
  EXPECT_EQ(block.discrete_state_size(), 1);  // the sample counter
  EXPECT_EQ(block.continuous_state_size(), 0);
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().second, Eigen::VectorXd::Zero(1));
}

TEST(BandLimitedWhiteNoise, SampleKIsSigmaTimesTheStream) {
  const Eigen::Vector3d sigma(1.0, 2.0, 0.5);
  blocks::BandLimitedWhiteNoise block(sigma, SampleTime{0.1, 0.0}, 1);
  BlockHarness h(block);
  // Run it as the simulator does: outputs at the hit, then update.
  ReferenceGenerator ref{1};
  Eigen::VectorXd xd = h.initial_conditions().second;
  for (int k = 0; k < 200; ++k) {
    h.set_discrete_state(xd);
    h.set_time(0.1 * k);
    const Eigen::VectorXd y = h.output(0);
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(y[c], sigma[c] * ref.normal()) << "sample " << k << ", component " << c;
    xd = h.update();
    ASSERT_EQ(xd[0], k + 1.0);
  }
  // The scenario's first sample: sigma[c] times the first three normals of seed 1.
  h.set_discrete_state(Eigen::VectorXd::Zero(1));
  const Eigen::VectorXd y0 = h.output(0);
  EXPECT_NEAR(y0[0], 1.0 * -0.028249746095854197771, 1e-15);
  EXPECT_NEAR(y0[1], 2.0 * -0.22791952286763477528, 2e-15);
  EXPECT_NEAR(y0[2], 0.5 * 0.10309095168574070512, 1e-15);
}

TEST(BandLimitedWhiteNoise, OutputDependsOnlyOnTheCounter) {
  blocks::BandLimitedWhiteNoise block(Eigen::Vector2d(0.3, 0.7), SampleTime{0.5, 0.25}, 42);
  BlockHarness a(block), b(block);
  // Any order of k, any number of calls, two contexts on one block: same values.
  a.set_discrete_state(Eigen::VectorXd::Constant(1, 1000.0));
  const Eigen::VectorXd y1000 = a.output(0);
  b.set_discrete_state(Eigen::VectorXd::Constant(1, 3.0));
  const Eigen::VectorXd y3 = b.output(0);
  EXPECT_EQ(a.output(0), y1000);
  EXPECT_EQ(y1000, Eigen::Vector2d(0.3 * normal_at(42, 2000), 0.7 * normal_at(42, 2001)));
  EXPECT_EQ(y3, Eigen::Vector2d(0.3 * normal_at(42, 6), 0.7 * normal_at(42, 7)));
  EXPECT_NE(y3, y1000);
  // A different seed gives a different stream.
  blocks::BandLimitedWhiteNoise other(Eigen::Vector2d(0.3, 0.7), SampleTime{0.5, 0.25}, 43);
  BlockHarness c(other);
  c.set_discrete_state(Eigen::VectorXd::Constant(1, 3.0));
  EXPECT_NE(c.output(0), y3);
}

TEST(BandLimitedWhiteNoise, MomentsOfEachComponentOver1e5Samples) {
  const Eigen::Vector3d sigma(1.0, 1.0, 0.5);
  blocks::BandLimitedWhiteNoise block(sigma, SampleTime{0.1, 0.0}, 1);
  BlockHarness h(block);
  constexpr int n = 100000;
  std::vector<std::vector<double>> v(3, std::vector<double>(n));
  for (int k = 0; k < n; ++k) {
    h.set_discrete_state(Eigen::VectorXd::Constant(1, k));
    const Eigen::VectorXd y = h.output(0);
    for (int c = 0; c < 3; ++c) v[c][k] = y[c];
  }
  for (int c = 0; c < 3; ++c) {
    const Moments m = moments(v[c]);
    const double s2 = sigma[c] * sigma[c];
    EXPECT_NEAR(m.mean, 0.0, 4.0 * sigma[c] / std::sqrt(n)) << "component " << c;
    EXPECT_NEAR(m.variance, s2, 4.0 * s2 * std::sqrt(2.0 / n)) << "component " << c;
  }
  // Components of one sample are uncorrelated (standard error 1/sqrt(n) on the correlation).
  double r01 = 0.0;
  for (int k = 0; k < n; ++k) r01 += v[0][k] * v[1][k];
  EXPECT_NEAR(r01 / n, 0.0, 4.0 / std::sqrt(n));
}

TEST(BandLimitedWhiteNoise, RejectsNegativeSigma) {
  EXPECT_DIAGRAM_ERROR(
      blocks::BandLimitedWhiteNoise b(Eigen::Vector2d(1.0, -0.1), SampleTime{0.1, 0.0}, 1),
      "every sigma must be >= 0, got sigma[1] = -0.1");
  EXPECT_DIAGRAM_ERROR(
      blocks::BandLimitedWhiteNoise b(Eigen::Vector2d(1.0, 1.0), SampleTime{0.0, 0.0}, 1),
      "sample period must be positive");
}

TEST(BandLimitedWhiteNoise, Registry) {
  auto block = make_block("BandLimitedWhiteNoise",
                          {{"sigma", {1.0, 1.0, 0.5}}, {"sample_time", 0.1}, {"seed", 3}});
  EXPECT_EQ(block->output_ports()[0].width, 3);
  EXPECT_EQ(block->discrete_state_size(), 1);
  EXPECT_EQ(dynamic_cast<const blocks::BandLimitedWhiteNoise&>(*block).seed(), 3u);
  BlockHarness h(*block);
  h.set_discrete_state(Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(h.output(0)[2], 0.5 * normal_at(3, 8));

  auto defaults = make_block("BandLimitedWhiteNoise", {{"sigma", 2.0}, {"sample_time", 0.01}});
  EXPECT_EQ(defaults->output_ports()[0].width, 1);
  EXPECT_EQ(dynamic_cast<const blocks::BandLimitedWhiteNoise&>(*defaults).seed(), 1u);

  EXPECT_DIAGRAM_ERROR(
      make_block("BandLimitedWhiteNoise", {{"sigma", 1.0}, {"sample_time", 0.1}, {"seed", -1}}),
      "test.json: /blocks/0/params/seed: expected an integer >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(
      make_block("BandLimitedWhiteNoise", {{"sigma", 1.0}, {"sample_time", 0.1}, {"seed", 1.5}}),
      "test.json: /blocks/0/params/seed: expected an integer, got 1.5");
  EXPECT_DIAGRAM_ERROR(
      make_block("BandLimitedWhiteNoise", {{"sigma", {1.0, -2.0}}, {"sample_time", 0.1}}),
      "test.json: /blocks/0/params: BandLimitedWhiteNoise: every sigma must be >= 0");
  EXPECT_DIAGRAM_ERROR(make_block("BandLimitedWhiteNoise", {{"sigma", 1.0}}),
                       "missing parameter 'sample_time'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("BandLimitedWhiteNoise",
                                   Json({{"sigma", 1.0}, {"sample_time", 0.1}}));
}

}  // namespace
}  // namespace flotilla::noise_test

// RandomNumber and UniformRandomNumber: the first samples against the generator's formula
// (SplitMix64, written out here from framework/engine/random.hpp's comment), the sample
// counter, the sample statistics over many samples within 5 standard errors, a run through
// the Simulator (held samples integrated exactly), and the parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/source_diagram_util.hpp"

namespace flotilla::random_number_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

// The documented generator: draw i of SplitMix64(seed) is mix(seed + (i + 1) gamma).
std::uint64_t splitmix(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed + (i + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
double uniform(std::uint64_t seed, std::uint64_t i) {
  return static_cast<double>((splitmix(seed, i) >> 11) + 1) * 0x1.0p-53;
}
double normal(std::uint64_t seed, std::uint64_t i) {
  return std::sqrt(-2.0 * std::log(uniform(seed, 2 * i))) *
         std::cos(2 * std::numbers::pi * uniform(seed, 2 * i + 1));
}

// The output at sample k (the block's counter).
Eigen::VectorXd sample(BlockHarness& h, double k) {
  h.set_discrete_state(vec({k}));
  return h.output(0);
}

TEST(RandomNumber, FirstSamplesAreTheGeneratorsNormals) {
  auto block = make_block("RandomNumber", {{"mean", {1.0, -3.0}}, {"variance", 4.0}, {"seed", 42}});
  ASSERT_EQ(block->output_ports()[0].width, 2);
  ASSERT_TRUE(block->sample_time().has_value());
  EXPECT_EQ(block->sample_time()->period, 0.1);  // Simulink's default
  BlockHarness h(*block);
  h.set_time(0.0);
  const auto [x0, xd0] = h.initial_conditions();
  EXPECT_EQ(xd0, vec({0.0}));
  for (std::uint64_t k = 0; k < 5; ++k) {
    const Eigen::VectorXd y = sample(h, static_cast<double>(k));
    // Element c of sample k is normal number 2 k + c of the stream (width 2).
    EXPECT_EQ(y[0], 1.0 + 2.0 * normal(42, 2 * k)) << k;
    EXPECT_EQ(y[1], -3.0 + 2.0 * normal(42, 2 * k + 1)) << k;
  }
  h.set_discrete_state(vec({3.0}));
  EXPECT_EQ(h.update(), vec({4.0}));
}

TEST(UniformRandomNumber, FirstSamplesAreTheGeneratorsUniforms) {
  auto block = make_block("UniformRandomNumber",
                          {{"minimum", -1.0}, {"maximum", {1.0, 5.0, 2.0}}, {"sample_time", 0.25}});
  ASSERT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  const Eigen::Vector3d lo(-1, -1, -1), range(2, 6, 3);
  for (std::uint64_t k = 0; k < 5; ++k) {
    const Eigen::VectorXd y = sample(h, static_cast<double>(k));
    for (int c = 0; c < 3; ++c)  // seed 0 (Simulink's default); 1 - u in [0, 1)
      EXPECT_EQ(y[c], lo[c] + range[c] * (1.0 - uniform(0, 3 * k + c))) << k << " " << c;
  }
}

TEST(RandomNumber, CounterStartsAtTheHitOfTheStartTime) {
  auto block = make_block("RandomNumber", {{"sample_time", {0.1, 0.05}}});
  BlockHarness h(*block);
  h.set_time(0.35);  // hits at 0.05 + 0.1 k: the first at or after 0.35 is k = 3
  EXPECT_EQ(h.initial_conditions().second, vec({3.0}));
  h.set_time(0.0);
  EXPECT_EQ(h.initial_conditions().second, vec({0.0}));
}

TEST(RandomNumber, SeedsGiveDifferentStreams) {
  auto a = make_block("RandomNumber", {{"seed", 1}});
  auto b = make_block("RandomNumber", {{"seed", 2}});
  BlockHarness ha(*a), hb(*b);
  EXPECT_NE(sample(ha, 0.0), sample(hb, 0.0));
  auto again = make_block("RandomNumber", {{"seed", 1}});
  BlockHarness hc(*again);
  EXPECT_EQ(sample(ha, 7.0), sample(hc, 7.0));
}

struct Moments {
  double mean = 0, variance = 0, min = INFINITY, max = -INFINITY;
};

Moments moments(BlockHarness& h, int n) {
  Moments m;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double y = sample(h, k)[0];
    sum += y;
    sum2 += y * y;
    m.min = std::min(m.min, y);
    m.max = std::max(m.max, y);
  }
  m.mean = sum / n;
  m.variance = (sum2 - n * m.mean * m.mean) / (n - 1);
  return m;
}

// 5 standard errors: the mean's sigma / sqrt(n); the sample variance's
// sqrt((mu4 - sigma^4) / n), mu4 = 3 sigma^4 (normal) or (b - a)^4 / 80 (uniform).
TEST(RandomNumber, SampleMomentsWithinFiveStandardErrors) {
  constexpr int n = 200000;
  auto block = make_block("RandomNumber", {{"mean", 2.5}, {"variance", 9.0}, {"seed", 7}});
  BlockHarness h(*block);
  const Moments m = moments(h, n);
  EXPECT_NEAR(m.mean, 2.5, 5 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(m.variance, 9.0, 5 * std::sqrt(2 * 81.0 / n));
}

TEST(UniformRandomNumber, SampleMomentsWithinFiveStandardErrors) {
  constexpr int n = 200000;
  const double a = -2.0, b = 6.0, range = b - a;
  auto block = make_block("UniformRandomNumber", {{"minimum", a}, {"maximum", b}, {"seed", 11}});
  BlockHarness h(*block);
  const Moments m = moments(h, n);
  const double variance = range * range / 12;
  EXPECT_NEAR(m.mean, (a + b) / 2, 5 * std::sqrt(variance / n));
  const double mu4 = std::pow(range, 4) / 80;
  EXPECT_NEAR(m.variance, variance, 5 * std::sqrt((mu4 - variance * variance) / n));
  EXPECT_GE(m.min, a);
  EXPECT_LT(m.max, b);
  EXPECT_LT(m.min, a + 0.001 * range);  // the whole range is reached
  EXPECT_GT(m.max, b - 0.001 * range);
}

// Held between hits: the integral of the samples is 0.1 * (y_0 + ... + y_9) over [0, 1].
TEST(UniformRandomNumber, HeldSamplesIntegrateExactly) {
  const std::string dir = test::temp_dir("random_number");
  const std::string path = testing::write_text(dir, "held.json", R"({
    "blocks": [
      {"name": "r", "type": "UniformRandomNumber", "params": {"seed": 3, "maximum": 4}},
      {"name": "int", "type": "Integrator"}
    ],
    "connections": [{"from": "r.y", "to": "int.u"}],
    "log": {"x": "int.y", "y": "r.y"},
    "solver": {"t_final": 1.0}
  })");
  const testing::DiagramRun r = testing::run_diagram_file(path);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  double exact = 0;
  for (std::uint64_t k = 0; k < 10; ++k) exact += 0.1 * (-1.0 + 5.0 * (1.0 - uniform(3, k)));
  EXPECT_NEAR(r.last("x"), exact, 1e-12);
}

TEST(RandomNumber, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(make_block("RandomNumber", {{"variance", -1.0}}),
                       "/variance: expected numbers >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(make_block("RandomNumber", {{"seed", -3}}),
                       "/seed: expected an integer >= 0, got -3");
  EXPECT_DIAGRAM_ERROR(make_block("RandomNumber", {{"seed", 1.5}}), "/seed");
  EXPECT_DIAGRAM_ERROR(make_block("RandomNumber", {{"sample_time", 0.0}}), "/sample_time");
  EXPECT_DIAGRAM_ERROR(make_block("RandomNumber", {{"mean", {1.0, 2.0}}, {"variance", {1, 2, 3}}}),
                       "/mean");
  EXPECT_DIAGRAM_ERROR(make_block("RandomNumber", {{"mean", "zero"}}), "/mean");
  EXPECT_DIAGRAM_ERROR(make_block("UniformRandomNumber", {{"minimum", 2.0}, {"maximum", 2.0}}),
                       "/maximum: expected a maximum above the minimum (and a finite range), got "
                       "2 for the minimum 2");
  EXPECT_DIAGRAM_ERROR(make_block("UniformRandomNumber", {{"minimum", -1e308}, {"maximum", 1e308}}),
                       "/maximum: expected a maximum above the minimum (and a finite range)");
  EXPECT_DIAGRAM_ERROR(make_block("UniformRandomNumber", {{"width", 0}}), "/width");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("RandomNumber", Json::object());
  EXPECT_REJECTS_UNKNOWN_PARAMETER("UniformRandomNumber", Json::object());
}

}  // namespace
}  // namespace flotilla::random_number_test

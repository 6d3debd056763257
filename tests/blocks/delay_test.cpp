// Delay: the exact shift by N samples (vector signals, N = 0 and N = 1 against UnitDelay),
// the ring buffer's size, and the parameter errors (negative, fractional and huge N).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocks/generic/delay.hpp"
#include "blocks/generic/unit_delay.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/discrete_run.hpp"

namespace flotilla::delay_test {
namespace {

using testing::make_block;
using testing::run_hits;

std::vector<Eigen::VectorXd> signal(int n) {
  std::vector<Eigen::VectorXd> u;
  for (int k = 0; k < n; ++k) u.push_back(Eigen::Vector2d(std::sin(0.4 * k), 3.0 * k - 1.0));
  return u;
}

TEST(Delay, ShiftsByExactlyNSamples) {
  for (int n : {1, 2, 3, 7}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    auto block = make_block(
        "Delay",
        {{"sample_time", {0.2, 0.05}}, {"delay_length", n}, {"initial_condition", {1.5, -2.5}}});
    EXPECT_EQ(block->discrete_state_size(), 1 + 2 * n);
    EXPECT_FALSE(testing::has_feedthrough(block->output_ports()[0]));
    const std::vector<Eigen::VectorXd> u = signal(40), y = run_hits(*block, u);
    for (int k = 0; k < 40; ++k)
      EXPECT_EQ(y[k], k < n ? Eigen::VectorXd(Eigen::Vector2d(1.5, -2.5)) : u[k - n])
          << "k = " << k;
  }
}

TEST(Delay, LengthZeroIsFeedthroughAndOneIsAUnitDelay) {
  auto zero = make_block("Delay", {{"sample_time", 0.1}, {"delay_length", 0}, {"width", 2}});
  EXPECT_EQ(zero->discrete_state_size(), 0);
  EXPECT_TRUE(testing::has_feedthrough(zero->output_ports()[0]));
  const std::vector<Eigen::VectorXd> u = signal(10);
  EXPECT_EQ(run_hits(*zero, u), u);
  auto one = make_block("Delay", {{"sample_time", 0.1}, {"delay_length", 1}, {"width", 2}});
  const blocks::UnitDelay unit(SampleTime{0.1, 0.0}, Eigen::Vector2d::Zero());
  EXPECT_EQ(run_hits(*one, u), run_hits(unit, u));
}

TEST(Delay, ALongBufferWrapsAround) {
  const int n = 1000;
  const blocks::Delay block(n, SampleTime{0.01, 0.0}, Eigen::VectorXd::Constant(1, 7.0));
  std::vector<Eigen::VectorXd> u;
  for (int k = 0; k < 3 * n + 17; ++k) u.push_back(Eigen::VectorXd::Constant(1, k * 0.5));
  const std::vector<Eigen::VectorXd> y = run_hits(block, u);
  for (int k = 0; k < 3 * n + 17; ++k) ASSERT_EQ(y[k][0], k < n ? 7.0 : (k - n) * 0.5) << k;
}

TEST(Delay, RejectsBadLengths) {
  const auto delay = [](Json n, int width) {
    return make_block("Delay", {{"sample_time", 0.1}, {"delay_length", n}, {"width", width}});
  };
  EXPECT_DIAGRAM_ERROR(
      delay(-1, 1), "test.json: /blocks/0/params/delay_length: expected an integer >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(delay(2.5, 1), "/params/delay_length: expected an integer, got 2.5");
  EXPECT_DIAGRAM_ERROR(delay("3", 1), "/params/delay_length: expected an integer");
  EXPECT_DIAGRAM_ERROR(delay(5'000'001, 2),
                       "/params/delay_length: 5000001 samples of width 2 is too large (the "
                       "buffer holds at most 10000000 samples)");
  EXPECT_DIAGRAM_ERROR(delay(1e15, 1), "is too large");
  EXPECT_DIAGRAM_ERROR(blocks::Delay d(-2, SampleTime{0.1, 0.0}, Eigen::VectorXd::Zero(1)),
                       "delay_length must be an integer >= 0, got -2");
  EXPECT_DIAGRAM_ERROR(blocks::Delay d(20'000'000, SampleTime{0.1, 0.0}, Eigen::VectorXd::Zero(1)),
                       "the delay buffer holds at most 10000000 samples");
  EXPECT_DIAGRAM_ERROR(make_block("Delay", {{"sample_time", 0.1}}),
                       "missing parameter 'delay_length'");
  EXPECT_DIAGRAM_ERROR(make_block("Delay", {{"sample_time", 0.1},
                                            {"delay_length", 2},
                                            {"initial_condition", {1.0, 2.0}},
                                            {"width", 3}}),
                       "/params/initial_condition: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Delay", Json({{"sample_time", 0.1}, {"delay_length", 2}}));
}

}  // namespace
}  // namespace flotilla::delay_test

// RateLimiter (continuous-time): y = y_prev + clamp(u - y_prev, F dt, R dt) between major
// steps, through the harness (major_step() called at chosen times), and a diagram.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/generic/rate_limiter.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/event_test_util.hpp"

namespace flotilla::rate_limiter_test {
namespace {

using testing::BlockHarness;
using testing::make_block;

Eigen::VectorXd v1(double x) {
  return Eigen::VectorXd::Constant(1, x);
}

TEST(RateLimiter, Declarations) {
  blocks::RateLimiter block(Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(-1.0, -3.0));
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 0);
  EXPECT_EQ(block.zero_crossing_count(), 0);
  EXPECT_EQ(block.mode_size(), 3);  // y_prev (2), t_prev
  EXPECT_TRUE(block.has_major_steps());
  EXPECT_FALSE(block.is_discrete());
}

TEST(RateLimiter, StartsAtItsInput) {
  blocks::RateLimiter block(v1(1.0), v1(-1.0));
  BlockHarness h(block);
  h.set_time(0.5);
  h.set_input("u", v1(3.0));
  EXPECT_EQ(h.initial_modes(), Eigen::Vector2d(3.0, 0.5));
  EXPECT_EQ(h.output("y"), v1(3.0));  // y(t0) = u(t0)
  h.set_input("u", v1(-4.0));         // at t_prev no change is allowed
  EXPECT_EQ(h.output("y"), v1(3.0));
}

// A step from 0 to 1 at t = 0+ with R = 2, then down to 0 at t = 1 with F = -0.5: y = 2 t
// until it reaches 1 at t = 0.5; y = 1 - 0.5 (t - 1) from t = 1 until 0 at t = 3. Major
// steps at uneven times; the output between two major steps on the same line.
TEST(RateLimiter, RampLimitedStepResponseMatchesTheClosedForm) {
  blocks::RateLimiter block(v1(2.0), v1(-0.5));
  BlockHarness h(block);
  h.set_time(0.0);
  h.set_input("u", v1(0.0));
  h.initial_modes();
  h.major_step();
  h.set_input("u", v1(1.0));
  const double times[] = {0.1, 0.13, 0.3, 0.45, 0.52, 0.8, 1.0};
  for (double t : times) {
    h.set_time(t);
    EXPECT_NEAR(h.output("y")[0], std::min(2.0 * t, 1.0), 1e-14) << "t = " << t;
    h.major_step();
    EXPECT_NEAR(h.modes()[0], std::min(2.0 * t, 1.0), 1e-14) << "t = " << t;
    EXPECT_EQ(h.modes()[1], t);
    // Between this major step and the next: on the same line.
    h.set_time(t + 0.01);
    EXPECT_NEAR(h.output("y")[0], std::min(2.0 * (t + 0.01), 1.0), 1e-14) << "t = " << t;
  }
  h.set_input("u", v1(0.0));
  const double down[] = {1.2, 1.7, 2.25, 2.9, 3.1, 4.0};
  for (double t : down) {
    h.set_time(t);
    EXPECT_NEAR(h.output("y")[0], std::max(1.0 - 0.5 * (t - 1.0), 0.0), 1e-14) << "t = " << t;
    h.major_step();
  }
  EXPECT_NEAR(h.output("y")[0], 0.0, 1e-15);
}

TEST(RateLimiter, WithinTheRatesTheOutputIsTheInput) {
  blocks::RateLimiter block(Eigen::Vector2d(1.0, std::numeric_limits<double>::infinity()),
                            Eigen::Vector2d(-1.0, -1.0));
  BlockHarness h(block);
  h.set_input("u", Eigen::Vector2d(0.0, 0.0));
  h.initial_modes();
  h.set_time(0.5);
  h.set_input("u", Eigen::Vector2d(0.3, 100.0));  // rate 0.6 <= 1; no rising limit
  EXPECT_EQ(h.output("y"), Eigen::Vector2d(0.3, 100.0));
  h.major_step();
  h.set_time(0.75);
  h.set_input("u", Eigen::Vector2d(-0.7, 99.9));  // falling rate -4 < -1: limited
  testing::expect_near(h.output("y"), Eigen::Vector2d(0.05, 99.9), 1e-13);
}

TEST(RateLimiter, RegistryAndParameterErrors) {
  auto block = make_block("RateLimiter", {{"rising_slew_rate", {1.0, 2.0}}});
  EXPECT_EQ(block->input_ports()[0].width, 2);
  EXPECT_EQ(block->mode_size(), 3);
  auto defaults = make_block("RateLimiter", Json::object());
  BlockHarness h(*defaults);
  h.set_input("u", v1(0.0));
  h.initial_modes();
  h.set_time(0.25);
  h.set_input("u", v1(5.0));
  EXPECT_EQ(h.output("y"), v1(0.25));  // R = 1
  h.set_input("u", v1(-5.0));
  EXPECT_EQ(h.output("y"), v1(-0.25));  // F = -1
  EXPECT_DIAGRAM_ERROR(make_block("RateLimiter", {{"rising_slew_rate", -1.0}}),
                       "rising_slew_rate must be >= 0, got rising_slew_rate[0] = -1");
  EXPECT_DIAGRAM_ERROR(make_block("RateLimiter", {{"falling_slew_rate", 0.5}}),
                       "falling_slew_rate must be <= 0, got falling_slew_rate[0] = 0.5");
  EXPECT_DIAGRAM_ERROR(make_block("RateLimiter", {{"rising_slew_rate", {1.0, 2.0}}, {"width", 3}}),
                       "test.json: /blocks/0/params/rising_slew_rate: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("RateLimiter", Json::object());
}

// Waits for the engine's major steps and Step's time event (issue 13). A step 0 -> 1 at t = 1 into
// a rate limiter (R = 2) whose output is integrated (x = the area, a continuous state): y = 0 to t
// = 1, 2 (t - 1) to t = 1.5, then 1; the area at t = 3 is 0.25 + 1.5 = 1.75.
TEST(RateLimiter, RampInADiagramMatchesTheClosedForm) {
  DiagramBuilder b;
  b.add("u", make_block("Step", {{"step_time", 1.0}}));
  b.add("limit", make_block("RateLimiter", {{"rising_slew_rate", 2.0}}));
  b.add("area", make_block("Integrator", Json::object()));
  b.connect("u.y", "limit.u");
  b.connect("limit.y", "area.u");
  const System system = std::move(b).build();
  const testing::EventRun run =
      testing::run_with_events(system, 3.0, {{"y", "limit.y"}, {"x", "area.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const auto& sink = run.sink;
  const std::vector<double> y = sink.column("y");
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = sink.times()[k];
    ASSERT_NEAR(y[k], std::clamp(2.0 * (t - 1.0), 0.0, 1.0), 1e-9) << "t = " << t;
  }
  EXPECT_NEAR(sink.column("x").back(), 1.75, 1e-8);
}

}  // namespace
}  // namespace flotilla::rate_limiter_test

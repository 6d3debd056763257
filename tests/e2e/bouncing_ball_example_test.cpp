// diagrams/examples/bouncing_ball.json: Integrator reset and lower limit, Switch, Abs.
// Bounce k at t_1 + sum of the flights 2 e^j v_1 / g (j = 1..k-1), rebound speed
// e^k v_1, v_1 = sqrt(2 g h0); the Zeno end (bounces accumulating at
// t_inf = t_1 (1 + 2 e / (1 - e)) = 12.85 s) ends with the ball resting on the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/example_run.hpp"

namespace flotilla::bouncing_ball_example_test {
namespace {

constexpr double kH0 = 10.0, kG = 9.81, kE = 0.8;

using test::ExampleRun;

ExampleRun run_ball(ZeroCrossingControl control) {
  return test::run_example("bouncing_ball", control);
}

std::vector<double> bounce_times(const ExampleRun& r) {
  return r.event_times("v", "falling");
}

TEST(BouncingBallExample, TenBouncesWithin1e9OfTheClosedFormThenRest) {
  const ExampleRun r = run_ball(ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const std::vector<double> bounces = bounce_times(r);
  ASSERT_GE(bounces.size(), 10u);
  const double v1 = std::sqrt(2.0 * kG * kH0);
  double t = std::sqrt(2.0 * kH0 / kG);
  for (int k = 1; k <= 10; ++k) {
    EXPECT_NEAR(bounces[static_cast<std::size_t>(k - 1)], t, 1e-9) << "bounce " << k;
    t += 2.0 * std::pow(kE, k) * v1 / kG;
  }
  // The rebound speed after the first bounce, read one output row later (0.01 s of
  // free flight after 1.4278 s: v = e v1 - g (t_row - t_1)).
  const auto& times = r.sink.times();
  const auto v = r.sink.column("v");
  for (std::size_t i = 0; i < times.size(); ++i)
    if (times[i] > bounces[0] && times[i] < bounces[1]) {
      EXPECT_NEAR(v[i], kE * v1 - kG * (times[i] - bounces[0]), 1e-8 * v1);
      break;
    }
  // The Zeno end: the last bounce before t_inf, then at rest on the floor.
  const double t_inf = std::sqrt(2.0 * kH0 / kG) * (1.0 + 2.0 * kE / (1.0 - kE));
  EXPECT_LT(bounces.back(), t_inf);
  EXPECT_GT(bounces.back(), t_inf - 0.1);
  EXPECT_EQ(r.sink.column("h").back(), 0.0);
  EXPECT_EQ(r.sink.column("v").back(), 0.0);
}

// Detection off: each bounce is taken at the end of the step that crossed the floor; the
// first is already late by orders of magnitude more than 1e-9.
TEST(BouncingBallExample, WithoutDetectionTheBouncesAreLate) {
  const ExampleRun r = run_ball(ZeroCrossingControl::kDisableAll);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const std::vector<double> bounces = bounce_times(r);
  ASSERT_GE(bounces.size(), 1u);
  const double error = bounces[0] - std::sqrt(2.0 * kH0 / kG);
  EXPECT_GT(error, 1e-6);
}

}  // namespace
}  // namespace flotilla::bouncing_ball_example_test

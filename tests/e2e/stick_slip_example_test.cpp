// diagrams/examples/stick_slip.json: a mass with Coulomb friction pushed by
// F = F0 + A sin(w t) (m = 1, Fc = 1, F0 = 0.5, A = 1.2, w = 1), sliding forward only.
// It breaks away where F rises through Fc, sin(t_b) = (Fc - F0) / A, slides with
// v(t) = -(Fc - F0)(t - t_b) - A (cos t - cos t_b), sticks where v returns to 0, and stays
// stuck until t_b + 2 pi.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "tests/support/example_run.hpp"

namespace flotilla::stick_slip_example_test {
namespace {

constexpr double kFc = 1.0, kF0 = 0.5, kA = 1.2;

double breakaway(int k) {
  return std::asin((kFc - kF0) / kA) + 2.0 * std::numbers::pi * k;
}

double velocity(double t, double t_b) {
  return -(kFc - kF0) * (t - t_b) - kA * (std::cos(t) - std::cos(t_b));
}

// Where the slide that began at t_b ends: v's root after its maximum, by bisection.
double stick(double t_b) {
  double a = t_b + 0.5, b = t_b + 2.0 * std::numbers::pi - 0.01;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    ((velocity(a, t_b) > 0.0) == (velocity(m, t_b) > 0.0) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

TEST(StickSlipExample, StickIntervalsMatchTheClosedForm) {
  const test::ExampleRun r =
      test::run_example("stick_slip", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const auto slips = r.event_times("v", "release:rising");
  const auto sticks = r.event_times("v", "lower:falling");
  ASSERT_EQ(slips.size(), 4u);
  ASSERT_EQ(sticks.size(), 3u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(slips[k], breakaway(k), 1e-9) << "breakaway " << k;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sticks[k], stick(breakaway(k)), 1e-9) << "stick " << k;
  // Stuck: v is exactly 0 and x does not move; sliding: v as the closed form.
  const auto& times = r.sink.times();
  const auto v = r.sink.column("v");
  const auto x = r.sink.column("x");
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double t = times[i];
    for (int k = 0; k < 3; ++k) {
      if (t > sticks[k] && t < slips[k + 1]) {
        EXPECT_EQ(v[i], 0.0) << t;
        if (times[i - 1] > sticks[k]) {
          EXPECT_EQ(x[i], x[i - 1]) << t;
        }
      }
      if (t > slips[k] && t < sticks[k]) {
        EXPECT_NEAR(v[i], velocity(t, breakaway(k)), 1e-9) << t;
      }
    }
  }
}

// Detection off: the velocity passes below zero before the step that crossed ends, so the
// stick comes late.
TEST(StickSlipExample, WithoutDetectionTheStickIsLate) {
  const test::ExampleRun r = test::run_example("stick_slip", ZeroCrossingControl::kDisableAll);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const auto sticks = r.event_times("v", "lower:falling");
  ASSERT_GE(sticks.size(), 1u);
  EXPECT_GT(sticks[0] - stick(breakaway(0)), 1e-6);
}

}  // namespace
}  // namespace flotilla::stick_slip_example_test

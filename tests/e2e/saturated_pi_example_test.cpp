// diagrams/examples/saturated_pi.json: a PI loop with a saturating actuator, with and
// without the Integrator's anti-windup limits. While u = 1 the plant follows
// y = 1 - e^(-t) and the error's integral z = 1 - e^(-t) - 0.2 t; without limits the
// actuator leaves saturation where Kp e + Ki z = 1, i.e. 2.6 - 0.8 t - 2 e^(-t) = 0; with
// them z stops at u_max / Ki = 0.25 (1 - e^(-t) - 0.2 t = 0.25) and the actuator leaves
// saturation, z its limit, where e = 0: y = 0.8, t = ln 5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "tests/support/example_run.hpp"

namespace flotilla::saturated_pi_example_test {
namespace {

// The root of f in [a, b] (f(a), f(b) of opposite signs) by bisection, to rounding.
double root(const std::function<double(double)>& f, double a, double b) {
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    ((f(a) > 0.0) == (f(m) > 0.0) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

test::ExampleRun run_pi(const std::string& anti_windup) {
  LoadOptions options;
  options.variants["anti_windup"] = anti_windup;
  return test::run_example("saturated_pi", ZeroCrossingControl::kUseLocalSettings, options);
}

double peak(const test::ExampleRun& r) {
  const auto y = r.sink.column("y");
  return *std::max_element(y.begin(), y.end());
}

TEST(SaturatedPiExample, WindupDelaysTheDesaturation) {
  const test::ExampleRun r = run_pi("off");
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const double t_desat = root([](double t) { return 2.6 - 0.8 * t - 2.0 * std::exp(-t); }, 2, 4);
  const auto leave = r.event_times("actuator", "upper:falling");
  ASSERT_EQ(leave.size(), 1u);
  EXPECT_NEAR(leave[0], t_desat, 1e-9);
  EXPECT_NEAR(peak(r), 0.9581, 1e-4);
}

TEST(SaturatedPiExample, AntiWindupHoldsTheIntegralAndDesaturatesAtLnFive) {
  const test::ExampleRun r = run_pi("on");
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const double t_hold = root([](double t) { return 1.0 - std::exp(-t) - 0.2 * t - 0.25; }, 0.1, 1);
  const auto hold = r.event_times("integral", "upper:rising");
  ASSERT_EQ(hold.size(), 1u);
  EXPECT_NEAR(hold[0], t_hold, 1e-9);
  const auto leave = r.event_times("actuator", "upper:falling");
  const auto release = r.event_times("integral", "release:falling");
  ASSERT_EQ(leave.size(), 1u);
  ASSERT_EQ(release.size(), 1u);
  EXPECT_NEAR(leave[0], std::log(5.0), 1e-9);
  EXPECT_NEAR(release[0], std::log(5.0), 1e-9);
  // z held at 0.25 exactly in between; the overshoot far below the wound-up one.
  const auto& times = r.sink.times();
  const auto z = r.sink.column("z");
  for (std::size_t i = 0; i < times.size(); ++i)
    if (times[i] > hold[0] && times[i] < leave[0]) {
      EXPECT_EQ(z[i], 0.25) << times[i];
    }
  EXPECT_NEAR(peak(r), 0.8441, 1e-4);
  EXPECT_LT(peak(r), peak(run_pi("off")) - 0.1);
}

}  // namespace
}  // namespace flotilla::saturated_pi_example_test

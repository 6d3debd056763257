// diagrams/examples/pendulum_torque.json: the damped pendulum theta'' = tau - m g l sin(theta)
// - b theta' (m = l = 1, g = 9.81, b = 0.5, tau = 4.905 = m g l / 2) from rest at theta = 0.
// It settles at theta* = asin(tau / (m g l)) = pi/6, where `flotilla trim` puts it
// (tests/analysis/trim_test.cpp), oscillating about it at the damped frequency of the
// linearization: omega_d = sqrt(m g l cos(theta*) - (b / 2)^2), the envelope e^(-b t / 2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "framework/studies/trim.hpp"
#include "tests/support/example_run.hpp"

namespace flotilla::pendulum_torque_example_test {
namespace {

constexpr double kPi = std::numbers::pi;

// After 60 s (15 decay times of e^(-t/4)) theta is pi/6 to 1e-6 and omega 0 to 1e-6; the
// zero crossings of omega over [30, 60] (linear interpolation on the 0.05 s log) are half a
// damped period apart, pi / omega_d to 1e-3 of it; the trimmed state is the run's final one
// to 1e-6.
TEST(PendulumTorqueExample, SettlesAtTheTrimmedEquilibrium) {
  const test::ExampleRun r =
      test::run_example("pendulum_torque", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const auto& times = r.sink.times();
  const auto theta = r.sink.column("theta");
  const auto omega = r.sink.column("omega");
  ASSERT_EQ(times.back(), 60.0);
  EXPECT_NEAR(theta.back(), kPi / 6, 1e-6);
  EXPECT_NEAR(omega.back(), 0.0, 1e-6);

  std::vector<double> crossings;
  for (std::size_t i = 1; i < times.size(); ++i)
    if (times[i - 1] >= 30.0 && (omega[i - 1] < 0) != (omega[i] < 0))
      crossings.push_back(times[i - 1] +
                          (times[i] - times[i - 1]) * omega[i - 1] / (omega[i - 1] - omega[i]));
  ASSERT_GE(crossings.size(), 10u);
  const double half_period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double omega_d = std::sqrt(9.81 * std::cos(kPi / 6) - 0.25 * 0.25);
  EXPECT_NEAR(half_period, kPi / omega_d, 1e-3 * kPi / omega_d);

  const LoadedDiagram d =
      load_diagram(test::source_dir() + "/diagrams/examples/pendulum_torque.json");
  const TrimResult trimmed = trim(d, d.solver, {});
  for (const TrimState& s : trimmed.states)
    EXPECT_NEAR(s.value, s.name == "theta[0]" ? theta.back() : omega.back(), 1e-6) << s.name;
}

}  // namespace
}  // namespace flotilla::pendulum_torque_example_test

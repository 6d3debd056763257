// diagrams/examples/discrete_pid_loop.json: a DiscretePID (forward Euler integrator,
// backward Euler filter, output limits with clamping) on a continuous first-order plant.
// Between hits the plant sees the held u_k, so the loop is exactly the recurrence
//   x_{k+1} = phi x_k + (1 - phi) y_k,  phi = e^(-T/tau),
// with the controller written here from its transfer function: i_k = xi_k (integration
// stopped while the output is beyond a limit and I e_k pushes it further), the filter
// (1 + N T) d_k - d_{k-1} = D N (e_k - e_{k-1}), u_k = P e_k + i_k + d_k, y_k = sat(u_k).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/support/example_run.hpp"

namespace flotilla::discrete_pid_loop_example_test {
namespace {

constexpr double kSampleTime = 0.1, kTau = 1.0, kP = 3.0, kI = 10.0, kD = 0.05, kN = 20.0,
                 kMax = 1.5;

TEST(DiscretePidLoopExample, MatchesTheZeroOrderHoldRecurrence) {
  const test::ExampleRun r =
      test::run_example("discrete_pid_loop", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const std::vector<double> x = r.sink.column("x"), u = r.sink.column("u");
  const std::vector<double>& t = r.sink.times();
  ASSERT_EQ(t.size(), 121u);  // every 0.05 s: the hits and the midpoints between them
  const double phi = std::exp(-kSampleTime / kTau), half = std::exp(-kSampleTime / (2.0 * kTau));
  double xk = 0.0, xi = 0.0, d = 0.0, e_prev = 0.0, worst = 0.0, peak = 0.0;
  int limited = 0, settled_at = -1;
  for (int k = 0; k < 60; ++k) {
    const double e = (k * kSampleTime > 0.25 ? 1.0 : 0.0) - xk;
    d = (d + kD * kN * (e - e_prev)) / (1.0 + kN * kSampleTime);
    const double uk = kP * e + xi + d, yk = std::clamp(uk, -kMax, kMax);
    const bool clamp = uk != yk && (uk > yk) == (kI * e > 0.0) && kI * e != 0.0;
    limited += uk != yk;
    worst = std::max(worst, std::fabs(x[2 * k] - xk));
    worst = std::max(worst, std::fabs(x[2 * k + 1] - (half * xk + (1.0 - half) * yk)));
    EXPECT_NEAR(u[2 * k + 1], yk, 1e-9) << "u held after t_" << k;
    if (!clamp) xi += kSampleTime * kI * e;
    e_prev = e;
    xk = phi * xk + (1.0 - phi) * yk;
    peak = std::max(peak, x[2 * k]);  // the simulated plant at the hits
    if (settled_at < 0 && k > 5 && std::fabs(xk - 1.0) < 0.02) settled_at = k + 1;
    if (std::fabs(xk - 1.0) >= 0.02) settled_at = -1;
  }
  EXPECT_GT(limited, 0) << "the limits and the clamping are exercised";
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(x.back(), 1.0, 1e-5);
  EXPECT_NEAR(peak - 1.0, 0.04861, 1e-5);  // the overshoot at the hits (the recurrence: 0.048611)
  std::printf(
      "discrete_pid_loop: %d limited hits, overshoot %.4f, within 2%% from t = %.1f s, "
      "largest |x - recurrence| %.3g\n",
      limited, peak - 1.0, settled_at * kSampleTime, worst);
}

}  // namespace
}  // namespace flotilla::discrete_pid_loop_example_test

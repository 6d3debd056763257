// diagrams/examples/delayed_process_pi.json: a first-order process with dead time,
// T y' = K u(t - theta) - y, under PI control u = Kp (r - y) + Ki z, z' = r - y, r a unit
// step at t = 1, u(t - theta) = 0 for t < theta. The reference is the method of steps,
// computed here independently of the simulator: on the k-th interval [k theta,
// (k + 1) theta] the loop is a linear ODE driven by the (k - 1)-th interval's u, so the
// intervals 0..k are integrated together in the local time s in [0, theta] (interval j's
// states (z_j, y_j), driven by u_{j-1}(s)), each from the end of the one before, with
// classic RK4 at h = 1e-3 (r's step at t = 1 lies on the grid; within a step r is taken
// at its midpoint). RK4's error at this h is below 1e-12 (ReferenceIsConverged).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <vector>

#include "tests/support/example_run.hpp"

namespace flotilla::delayed_process_pi_example_test {
namespace {

constexpr double kK = 2.0, kT = 5.0, kTheta = 2.0, kKp = 0.625, kKi = 0.125;
constexpr double kFinal = 40.0, kStepTime = 1.0, kOutput = 0.01;

using State = std::vector<std::array<double, 2>>;  // (z_j, y_j) for each interval j

double reference_input(double t) {
  return t >= kStepTime ? 1.0 : 0.0;
}

// d/ds of every interval's (z, y) at local time s; r at the global time of each interval
// (evaluated at the RK4 step's midpoint `s_mid`).
State rates(const State& w, double s_mid) {
  State d(w.size());
  for (std::size_t j = 0; j < w.size(); ++j) {
    const double r = reference_input(static_cast<double>(j) * kTheta + s_mid);
    double delayed = 0.0;  // u(t - theta): 0 before theta
    if (j > 0) {
      const double r_before = reference_input(static_cast<double>(j - 1) * kTheta + s_mid);
      delayed = kKp * (r_before - w[j - 1][1]) + kKi * w[j - 1][0];
    }
    d[j] = {r - w[j][1], (kK * delayed - w[j][1]) / kT};
  }
  return d;
}

State axpy(const State& w, double a, const State& d) {
  State out = w;
  for (std::size_t j = 0; j < w.size(); ++j)
    for (int i = 0; i < 2; ++i) out[j][i] += a * d[j][i];
  return out;
}

// y at every output time k * 0.01, k = 0 .. 4000, with RK4 at h = theta / per_interval.
std::vector<double> method_of_steps(int per_interval = 2000) {
  const int intervals = static_cast<int>(std::round(kFinal / kTheta));
  const double h = kTheta / per_interval;
  const int per_output = static_cast<int>(std::round(kOutput / h));
  std::vector<double> y(static_cast<std::size_t>(std::round(kFinal / kOutput)) + 1, 0.0);
  std::vector<std::array<double, 2>> starts = {{0.0, 0.0}};  // interval j's state at s = 0
  for (int k = 0; k < intervals; ++k) {
    State w(starts.begin(), starts.end());
    for (int n = 0; n <= per_interval; ++n) {
      if (n % per_output == 0)
        y[static_cast<std::size_t>(k * (per_interval / per_output) + n / per_output)] = w[k][1];
      if (n == per_interval) break;
      const double s_mid = (n + 0.5) * h;
      const State k1 = rates(w, s_mid);
      const State k2 = rates(axpy(w, h / 2, k1), s_mid);
      const State k3 = rates(axpy(w, h / 2, k2), s_mid);
      const State k4 = rates(axpy(w, h, k3), s_mid);
      for (std::size_t j = 0; j < w.size(); ++j)
        for (int i = 0; i < 2; ++i)
          w[j][i] += h / 6 * (k1[j][i] + 2 * k2[j][i] + 2 * k3[j][i] + k4[j][i]);
    }
    starts.push_back(w[k]);
  }
  return y;
}

// y within 1e-8 of the method of steps (measured 1.4e-9) at every output time over [0, 40]; the
// delayed control is the control theta earlier in the log; the breaking points were time events.
// The reference's own error: halving h changes it by less than 1e-12 (RK4: the error at
// h is about 16/15 of that change).
TEST(DelayedProcessPiExample, ReferenceIsConverged) {
  const std::vector<double> coarse = method_of_steps(2000);
  const std::vector<double> fine = method_of_steps(4000);
  double change = 0.0;
  for (std::size_t i = 0; i < coarse.size(); ++i)
    change = std::max(change, std::fabs(coarse[i] - fine[i]));
  EXPECT_LT(change, 1e-12);
  EXPECT_NEAR(coarse[200], 0.0, 1e-15);  // r steps at 1, the dead time hides it until 3
  EXPECT_GT(coarse[400], 0.05);
}

TEST(DelayedProcessPiExample, MatchesTheMethodOfStepsSolution) {
  const test::ExampleRun r =
      test::run_example("delayed_process_pi", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const std::vector<double> exact = method_of_steps();
  const auto& times = r.sink.times();
  const auto y = r.sink.column("y");
  ASSERT_EQ(times.size(), exact.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    ASSERT_NEAR(times[i], static_cast<double>(i) * kOutput, 1e-12);
    worst = std::max(worst, std::fabs(y[i] - exact[i]));
  }
  std::cout << "max |y - method of steps| = " << worst << " (" << r.result.stats.steps << " steps, "
            << r.result.stats.time_events << " time events)\n";
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(y.back(), 1.0, 1e-3);  // integral action: no offset
  const auto u = r.sink.column("u");
  const auto delayed = r.sink.column("u_delayed");
  const auto lag = static_cast<std::size_t>(std::round(kTheta / kOutput));
  double worst_shift = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double expected = i < lag ? 0.0 : u[i - lag];
    worst_shift = std::max(worst_shift, std::fabs(delayed[i] - expected));
  }
  std::cout << "max |u_delayed(t) - u(t - theta)| = " << worst_shift << "\n";
  EXPECT_LT(worst_shift, 1e-9);  // measured 2.1e-11: the quintic interpolation
  // The breaking points: the delayed start (t = 2, 4, ..., 12: generations 0 to 5), the
  // delayed step of u (3, 5, ..., 13); and the Step itself at t = 1.
  EXPECT_EQ(r.result.stats.time_events, 13);
}

// The delay-free loop (PI on K / (T s + 1)): y_0 at every output time, RK4 at h = 1e-3.
std::vector<double> delay_free_loop() {
  const double h = 1e-3;
  const int per_output = static_cast<int>(std::round(kOutput / h));
  const int steps = static_cast<int>(std::round(kFinal / h));
  std::vector<double> y(static_cast<std::size_t>(steps / per_output) + 1, 0.0);
  double z = 0.0, y0 = 0.0;
  for (int n = 0; n <= steps; ++n) {
    if (n % per_output == 0) y[static_cast<std::size_t>(n / per_output)] = y0;
    const double r = reference_input((n + 0.5) * h);
    const auto f = [&](double zz, double yy) {
      return std::array<double, 2>{r - yy, (kK * (kKp * (r - yy) + kKi * zz) - yy) / kT};
    };
    const auto k1 = f(z, y0);
    const auto k2 = f(z + h / 2 * k1[0], y0 + h / 2 * k1[1]);
    const auto k3 = f(z + h / 2 * k2[0], y0 + h / 2 * k2[1]);
    const auto k4 = f(z + h * k3[0], y0 + h * k3[1]);
    z += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    y0 += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
  }
  return y;
}

// diagrams/examples/delayed_process_smith.json: with its perfect model the Smith predictor
// takes the dead time out of the loop, y(t) = y_0(t - theta), within 1e-8 (measured below).
TEST(DelayedProcessSmithExample, IsTheDelayFreeLoopDelayed) {
  const test::ExampleRun r =
      test::run_example("delayed_process_smith", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const std::vector<double> y0 = delay_free_loop();
  const auto y = r.sink.column("y");
  ASSERT_EQ(y.size(), y0.size());
  const auto lag = static_cast<std::size_t>(std::round(kTheta / kOutput));
  double worst = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i)
    worst = std::max(worst, std::fabs(y[i] - (i < lag ? 0.0 : y0[i - lag])));
  std::cout << "smith: max |y(t) - y_0(t - theta)| = " << worst << "\n";
  EXPECT_LT(worst, 1e-8);
  // Ki / Kp = 1 / T (SIMC) cancels the process pole: the delay-free loop is first order,
  // y_0 = 1 - e^(-(t - 1) K Kp / T), and y = y_0(t - theta) in closed form.
  double worst_closed = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double t = r.sink.times()[i] - kTheta - kStepTime;
    worst_closed = std::max(worst_closed,
                            std::fabs(y[i] - (t < 0.0 ? 0.0 : 1.0 - std::exp(-t * kK * kKp / kT))));
  }
  std::cout << "smith: max |y - (1 - e^(-(t - 3) / 4))| = " << worst_closed << "\n";
  EXPECT_LT(worst_closed, 1e-8);
}

}  // namespace
}  // namespace flotilla::delayed_process_pi_example_test

// diagrams/examples/dc_motor_pid.json: a DC motor speed loop, parallel PID and a
// TransferFunction motor. Unsaturated, the loop is linear: the run against the step response
// of the closed-loop model built here from the physical equations (motor speed w and its
// derivative, the PID's integrator x_i and filter x_f) as a state space x' = A x + B r,
// y = w(t) = C (e^(A t) - I) A^(-1) B (Eigen's matrix exponential), and its overshoot and 2 %
// settling time. Saturated at +-24 V, the overshoot without anti-windup against the
// back-calculation one (the numbers measured, asserted with tolerances); with clamping the
// integrator stays frozen from t = 0 (saturated, e > 0) until one integrator step after the
// voltage leaves saturation, then integrates: a small overshoot, no steady-state error.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "tests/support/example_run.hpp"

namespace flotilla::dc_motor_pid_example_test {
namespace {

constexpr double J = 0.01, b = 0.1, K = 0.01, R = 1.0, L = 0.5;
constexpr double Kp = 100.0, Ki = 200.0, Kd = 10.0, N = 100.0;

// final_time > 0 overrides the example's t_final.
test::ExampleRun run_motor(const std::string& anti_windup, double final_time = 0.0) {
  LoadOptions options;
  options.variants["anti_windup"] = anti_windup;
  return test::run_example("dc_motor_pid", ZeroCrossingControl::kUseLocalSettings, options,
                           final_time);
}

// The closed loop, r = 1 from t = 0: e = r - w, d = N (Kd e - x_f), v = Kp e + x_i + d,
// (J s + b)(L s + R) + K^2 = a2 s^2 + a1 s + a0 driven by K v:
// w'' = (K v - a1 w' - a0 w) / a2, x_i' = Ki e, x_f' = d. States (w, w', x_i, x_f).
struct ClosedLoop {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
  ClosedLoop() {
    const double a2 = J * L, a1 = J * R + b * L, a0 = b * R + K * K;
    // v = -(Kp + N Kd) w + x_i - N x_f + (Kp + N Kd) r.
    const double g = Kp + N * Kd;
    A << 0, 1, 0, 0,                                        //
        (-K * g - a0) / a2, -a1 / a2, K / a2, -K * N / a2,  //
        -Ki, 0, 0, 0,                                       //
        -N * Kd, 0, 0, -N;
    B << 0, K * g / a2, Ki, N * Kd;
  }
  double w(double t) const {
    const Eigen::Matrix4d E = (A * t).exp();
    return ((E - Eigen::Matrix4d::Identity()) * A.partialPivLu().solve(B))[0];
  }
};

struct Response {
  double peak = 0.0;      // the largest logged w
  double settling = 0.0;  // the last time |w - 1| = 0.02, linear between the logged points
};

Response measure(const std::vector<double>& t, const std::vector<double>& w) {
  Response r;
  r.peak = *std::max_element(w.begin(), w.end());
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double a = std::abs(w[k] - 1.0) - 0.02, c = std::abs(w[k + 1] - 1.0) - 0.02;
    if (a > 0.0 && c <= 0.0) r.settling = t[k] + (t[k + 1] - t[k]) * a / (a - c);
  }
  return r;
}

TEST(DcMotorPidExample, UnsaturatedLoopIsTheClosedLoopModel) {
  const test::ExampleRun run = run_motor("unsaturated");
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const ClosedLoop model;
  const auto& t = run.sink.times();
  const auto w = run.sink.column("w");
  std::vector<double> exact(t.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    exact[k] = model.w(t[k]);
    worst = std::max(worst, std::abs(w[k] - exact[k]));
  }
  EXPECT_LT(worst, 1e-8);
  const Response run_response = measure(t, w);
  const Response model_response = measure(t, exact);
  EXPECT_NEAR(run_response.peak, model_response.peak, 1e-8);
  EXPECT_NEAR(run_response.settling, model_response.settling, 1e-8);
  // The model's own numbers (measured): overshoot 0.91 %, settling time 0.266 s.
  EXPECT_NEAR(model_response.peak - 1.0, 0.0091, 5e-4);
  EXPECT_NEAR(model_response.settling, 0.266, 1e-3);
  std::printf(
      "unsaturated: overshoot %.4f %% (model %.4f %%), settling time %.5f s (model %.5f s)\n",
      100.0 * (run_response.peak - 1.0), 100.0 * (model_response.peak - 1.0), run_response.settling,
      model_response.settling);
  // The derivative kick: V(0) = Kp + N Kd.
  EXPECT_NEAR(run.sink.column("V")[0], Kp + N * Kd, 1e-9);
}

TEST(DcMotorPidExample, AntiWindupCutsTheSaturatedOvershoot) {
  Response r[2];
  const char* methods[2] = {"none", "back_calculation"};
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(methods[k]);
    const test::ExampleRun run = run_motor(methods[k]);
    ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
    const auto V = run.sink.column("V");
    EXPECT_EQ(*std::max_element(V.begin(), V.end()), 24.0);  // saturated
    r[k] = measure(run.sink.times(), run.sink.column("w"));
    std::printf("%s: overshoot %.4f %%, settling time %.4f s\n", methods[k],
                100.0 * (r[k].peak - 1.0), r[k].settling);
  }
  // Measured: none 22.543 % and 1.6892 s, back-calculation (Kb = 2) 3.135 % and 1.1367 s.
  EXPECT_NEAR(100.0 * (r[0].peak - 1.0), 22.543, 1e-2);
  EXPECT_NEAR(r[0].settling, 1.6892, 1e-3);
  EXPECT_NEAR(100.0 * (r[1].peak - 1.0), 3.135, 1e-2);
  EXPECT_NEAR(r[1].settling, 1.1367, 1e-3);
  EXPECT_LT(r[1].peak, r[0].peak - 0.1);
}

// Clamping: clamped at t = 0, out of saturation at one located crossing, released one
// integrator step later (no sliding: the P and D paths keep pulling V in); e then turns
// negative once (the overshoot). Run to t = 8 s (the example stops at 3 s, 8e-5 from r) to
// see the steady state: w = r, no steady-state error.
TEST(DcMotorPidExample, ClampingReleasesAfterDesaturationAndSettlesOnTheReference) {
  const test::ExampleRun none = run_motor("none");
  const test::ExampleRun run = run_motor("clamping");
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const auto V = run.sink.column("V"), w = run.sink.column("w");
  EXPECT_EQ(*std::max_element(V.begin(), V.end()), 24.0);  // saturated
  const Response r = measure(run.sink.times(), w),
                 r_none = measure(none.sink.times(), none.sink.column("w"));
  const test::ExampleRun longer = run_motor("clamping", 8.0);
  ASSERT_EQ(longer.result.status, RunResult::Status::kCompleted) << longer.result.message;
  const double w_end = longer.sink.column("w").back();
  std::printf(
      "clamping: overshoot %.4f %%, settling time %.4f s, w(3) %.8f, w(8) %.10f, %zu events\n",
      100.0 * (r.peak - 1.0), r.settling, w.back(), w_end, run.events.events().size());
  EXPECT_LT(r.peak, r_none.peak);
  EXPECT_NEAR(100.0 * (r.peak - 1.0), 2.785, 1e-2);  // measured
  EXPECT_NEAR(r.settling, 1.0964, 1e-3);             // measured
  EXPECT_EQ(run.event_times("controller", "upper:falling").size(), 1u);
  EXPECT_EQ(run.events.events().size(), 2u);  // no chattering
  EXPECT_NEAR(w_end, 1.0, 1e-6);              // no steady-state error
}

}  // namespace
}  // namespace flotilla::dc_motor_pid_example_test

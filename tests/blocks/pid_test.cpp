// PID (Simulink's PID Controller, continuous) on a first-order plant 1 / (s + 1), in runs of
// the Simulator (bdf, rtol 1e-10): unsaturated PI and PID against the closed-loop step
// responses (residues of the closed-loop transfer function), the ideal form against the
// parallel one; saturated PI without anti-windup, with back-calculation and with clamping
// against an independent reference (pid_test_util.hpp: RK4 at h = 1e-4 of the same equations,
// the switches located by bisection), clamping with detection off against detection on; the
// block's modes, feedthrough and parameter errors (clamping's modes: pid_clamping_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "framework/testing/block_harness.hpp"
#include "tests/blocks/linear_test_util.hpp"
#include "tests/blocks/pid_test_util.hpp"

namespace flotilla::pid_test {
namespace {

using testing::make_block;
using testing::PidReference;
using testing::run_pid_loop;
using testing::vec;

constexpr double kNone = std::numeric_limits<double>::lowest();  // no crossing taken yet

double worst_against(const testing::LinearRun& r, const std::string& column,
                     const std::function<double(double)>& exact) {
  const auto y = r.column(column);
  const auto& t = r.sink.times();
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::abs(y[k] - exact(t[k])));
  return worst;
}

// PI: T(s) = (P s + I) / (s^2 + (1 + P) s + I).
TEST(Pid, PiOnAFirstOrderPlantIsTheClosedLoopClosedForm) {
  const auto r = run_pid_loop({{"P", 2.0}, {"I", 5.0}}, 8.0, 1.0);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const Eigen::VectorXd num = vec({2.0, 5.0}), den = vec({1.0, 3.0, 5.0});
  EXPECT_LT(worst_against(r, "y", [&](double t) { return testing::step_response(num, den, t); }),
            1e-8);
}

// PID: C(s) = [P s (s + N) + I (s + N) + D N s^2] / (s (s + N)), T = C G / (1 + C G).
TEST(Pid, PidWithFilterIsTheClosedLoopClosedFormInBothForms) {
  const double P = 2.0, I = 5.0, D = 0.5, N = 20.0;
  const Eigen::VectorXd s_sN = vec({1.0, N, 0.0});
  const Eigen::VectorXd numC = testing::poly_add(testing::poly_add(P * s_sN, I * vec({1.0, N})),
                                                 D * N * vec({1.0, 0.0, 0.0}));
  const Eigen::VectorXd den =
      testing::poly_add(numC, testing::poly_multiply(s_sN, vec({1.0, 1.0})));
  const auto exact = [&](double t) { return testing::step_response(numC, den, t); };
  const auto parallel = run_pid_loop({{"P", P}, {"I", I}, {"D", D}, {"N", N}}, 8.0, 1.0);
  const auto ideal =
      run_pid_loop({{"form", "ideal"}, {"P", P}, {"I", I / P}, {"D", D / P}, {"N", N}}, 8.0, 1.0);
  for (const auto* r : {&parallel, &ideal}) {
    ASSERT_EQ(r->result.status, RunResult::Status::kCompleted) << r->result.message;
    EXPECT_LT(worst_against(*r, "y", exact), 1e-8);
  }
  // u(0) = P + D N: the derivative kick of the step.
  EXPECT_NEAR(parallel.column("u")[0], P + D * N, 1e-12);
}

// r = 0.8 until t = 5, then -0.8: the actuator saturates at +1 from the start and at -1
// after the step. The run against the reference at every logged time, and its saturation
// events against the reference's switches.
// With clamping, x_i(0) = x_i0 too, and the integrand's switches (within integrand_tol: e
// may cross zero at a small slope), run and compared until the time `until`. Returns the run.
testing::LinearRun expect_saturated_run_matches(const std::string& method, double x_i0 = 0.0,
                                                double integrand_tol = 1e-8, double until = 10.0) {
  SCOPED_TRACE(method);
  Json pid = {{"P", 2.0},
              {"I", 4.0},
              {"upper_saturation_limit", 1.0},
              {"lower_saturation_limit", -1.0},
              {"anti_windup_method", method}};
  if (method == "back_calculation") pid["Kb"] = 1.0;
  if (x_i0 != 0.0) pid["initial_condition_integrator"] = x_i0;
  const auto run = run_pid_loop(pid, until, 0.8, -0.8, 5.0);
  EXPECT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  PidReference ref;
  ref.method = method;
  ref.r = 0.8;
  ref.z[1] = x_i0;
  ref.set_mode_from_values();
  const auto& times = run.sink.times();
  const auto y = run.column("y"), u = run.column("u");
  double worst_y = 0.0, worst_u = 0.0;
  for (std::size_t k = 0; k < times.size() && times[k] <= until; ++k) {
    if (times[k] > 5.0 && ref.t <= 5.0) {
      ref.advance_to(5.0);
      ref.r = -0.8;
      ref.set_mode_from_values();
    }
    ref.advance_to(times[k]);
    worst_y = std::max(worst_y, std::abs(y[k] - ref.z[0]));
    if (times[k] == 5.0) continue;  // the row at the step: after the step, before the mode
    worst_u = std::max(worst_u, std::abs(u[k] - ref.u(ref.z)));
  }
  EXPECT_LT(worst_y, 1e-7);
  EXPECT_LT(worst_u, 1e-7);
  std::vector<double> events, tols;
  for (const auto& e : run.events.events())
    if (e.block == "pid" && e.time <= until) {
      events.push_back(e.time);
      tols.push_back(e.what.starts_with("integrand") ? integrand_tol : 1e-8);
    }
  EXPECT_EQ(events.size(), ref.switches.size());
  for (std::size_t k = 0; k < std::min(events.size(), ref.switches.size()); ++k)
    EXPECT_NEAR(events[k], ref.switches[k], tols[k]);
  std::printf("%s: worst y %.2e, u %.2e\n", method.c_str(), worst_y, worst_u);
  for (std::size_t k = 0; k < std::min(events.size(), ref.switches.size()); ++k)
    std::printf("  event at %.10f, reference %.10f\n", events[k], ref.switches[k]);
  return run;
}

TEST(Pid, SaturatedWithoutAntiWindupMatchesTheReference) {
  expect_saturated_run_matches("none");
  // saturated_pi.json's system until the step: the actuator leaves saturation where
  // 2.6 - 0.8 t - 2 e^(-t) = 0 (bisection).
  double a = 2.0, b = 4.0;
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (a + b);
    ((2.6 - 0.8 * m - 2.0 * std::exp(-m)) > 0.0 ? a : b) = m;
  }
  const auto run = run_pid_loop(
      {{"P", 2.0}, {"I", 4.0}, {"upper_saturation_limit", 1.0}, {"lower_saturation_limit", -1.0}},
      4.0, 0.8);
  ASSERT_EQ(run.events.events().size(), 1u);
  EXPECT_EQ(run.events.events()[0].what, "upper:falling");
  EXPECT_NEAR(run.events.events()[0].time, a, 1e-9);
}

TEST(Pid, BackCalculationMatchesTheReference) {
  expect_saturated_run_matches("back_calculation");
}

// The clamping PI of the tests below: P = 2, I = 4, limits +-1, x_i(0) = 1.5.
Json clamping_pi() {
  return {{"P", 2.0},
          {"I", 4.0},
          {"upper_saturation_limit", 1.0},
          {"lower_saturation_limit", -1.0},
          {"anti_windup_method", "clamping"},
          {"initial_condition_integrator", 1.5}};
}

// Clamping from x_i(0) = 1.5, until the step at t = 5 (the reference models the release where
// I e turns inward, not the one an integrator step after an exit): saturated at +1 with I e > 0
// at t = 0 (clamped), y = 1 - e^(-t) until e = e^(-t) - 0.2 turns negative at t = ln 5 with
// v = x_i = 1.5 still saturated: released there (an integrand crossing), x_i falls and v leaves
// saturation (2 e + x_i = 1), integrating already: the PI loop settles on r, e crossing zero
// once more (rising, at a small slope: the tolerance of the integrand events 2e-7 s).
TEST(Pid, ClampingMatchesTheReference) {
  const auto run = expect_saturated_run_matches("clamping", 1.5, 2e-7, 5.0);
  std::vector<std::string> whats;
  for (const auto& e : run.events.events())
    if (e.block == "pid" && e.time <= 5.0) whats.push_back(e.what);
  EXPECT_EQ(whats,
            (std::vector<std::string>{"integrand:falling", "upper:falling", "integrand:rising"}));
  EXPECT_NEAR(run.events.events()[0].time, std::log(5.0), 1e-8);
}

// After the step to -0.8 (from x_i ~ 0.8): saturated at -1 with I e < 0, clamped; v leaves
// the limit at y = 0.1, and one integrator step later the integrator resumes. There v slides
// along the limit (released, 4 e < 0 pushes v = 2 e + x_i out: v_dot = 2 (y + 1) + 4 e < 0
// until y = -0.6; clamped, v_dot = 2 (y + 1) > 0 brings it back): an entry and an exit a step,
// each located, none at the instant of the last, no chattering guard. The steps are tiny:
// measured 166527 lower events between t = 5.4956 and 6.4969, the closest 6.1e-14 s apart (the
// cost of clamping in a sliding mode). Then the PI loop settles on r = -0.8 with no
// steady-state error (a frozen integrator would leave y = (-1.6 + 0.8) / 3).
TEST(Pid, ClampingSlidesAlongTheLimitAndSettles) {
  const Json pid = clamping_pi();
  const auto run = run_pid_loop(pid, 20.0, 0.8, -0.8, 5.0);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  std::vector<double> lower;
  double first = 0.0, last = 0.0, closest = 1.0;
  for (const auto& e : run.events.events()) {
    if (e.block != "pid" || e.time <= 5.0) continue;
    if (!e.what.starts_with("lower")) continue;
    if (!lower.empty()) closest = std::min(closest, e.time - lower.back());
    lower.push_back(e.time);
  }
  ASSERT_FALSE(lower.empty());
  first = lower.front();
  last = lower.back();
  std::printf("sliding: %zu lower events from %.6f to %.6f, closest %.3e s apart, y(20) %.12f\n",
              lower.size(), first, last, closest, run.column("y").back());
  EXPECT_GT(closest, 0.0);  // never two at one instant
  EXPECT_LT(lower.size(), 400000u);
  // The first exit where 2 e + 0.8 ~ -1 (y ~ 0.1), the sliding ends near y = -0.6.
  const auto& t = run.sink.times();
  const auto y = run.column("y");
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] > last) {
      EXPECT_NEAR(y[k], -0.6, 2e-2);
      break;
    }
  EXPECT_NEAR(y.back(), -0.8, 1e-6);
}

// The same loop with zero-crossing detection off, until t = 5 (before the step and its sliding
// mode): the handlers run at the end of the steps that crossed, with the values there. The
// same events in the same order, each late by at most a step, and the same y(5).
TEST(Pid, ClampingWithDetectionOffTakesTheSameSwitches) {
  const Json pid = clamping_pi();
  const auto on = run_pid_loop(pid, 5.0, 0.8);
  const auto off = run_pid_loop(pid, 5.0, 0.8, NAN, 0.0, ZeroCrossingControl::kDisableAll);
  ASSERT_EQ(off.result.status, RunResult::Status::kCompleted) << off.result.message;
  const auto& a = on.events.events();
  const auto& b = off.events.events();
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].what, b[k].what);
    worst = std::max(worst, b[k].time - a[k].time);
    EXPECT_GE(b[k].time, a[k].time - 1e-9);
  }
  std::printf("detection off: events late by at most %.3e s, y(5) %.8f (on %.8f)\n", worst,
              off.column("y").back(), on.column("y").back());
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(off.column("y").back(), on.column("y").back(), 1e-2);
}

TEST(Pid, OutputsDerivativesAndModesByHand) {
  // Parallel P = 2, I = 3, D = 0.5, N = 10, e = 1, x = (0.25, 0.1): d = 10 (0.5 - 0.1) = 4,
  // v = 2 + 0.25 + 4 = 6.25.
  const auto b = make_block("PID", {{"P", 2.0},
                                    {"I", 3.0},
                                    {"D", 0.5},
                                    {"N", 10.0},
                                    {"upper_saturation_limit", 5.0},
                                    {"anti_windup_method", "back_calculation"},
                                    {"Kb", 0.5}});
  EXPECT_TRUE(b->output_ports()[0].direct_feedthrough());
  EXPECT_EQ(b->continuous_state_size(), 2);
  EXPECT_EQ(b->zero_crossing_count(), 2);
  EXPECT_EQ(b->state_coupling(), StateCoupling::kDense);
  testing::BlockHarness h(*b);
  h.set_input(0, vec({1.0}));
  h.set_state(vec({0.25, 0.1}));
  EXPECT_EQ(h.initial_modes()[0], 1.0);  // v >= upper
  EXPECT_EQ(h.output(0)[0], 5.0);
  // x_i_dot = 3 + 0.5 (5 - 6.25); x_f_dot = d.
  testing::expect_near(h.derivatives(), vec({3.0 - 0.625, 4.0}), 1e-15);
  testing::expect_near(h.zero_crossings(), vec({1.25, 1.0}), 1e-15);  // no lower: +1
  h.set_modes(vec({0.0, kNone}));
  EXPECT_EQ(h.output(0)[0], 6.25);  // the modes, not the values, pick the output
  h.fire({{0, CrossingDirection::kRising}});
  EXPECT_EQ(h.modes()[0], 1.0);
  h.fire({{0, CrossingDirection::kFalling}});
  EXPECT_EQ(h.modes()[0], 0.0);
  // Only the integrator without P and D: no feedthrough, one state.
  const auto i_only = make_block("PID", {{"P", 0.0}, {"I", 2.0}});
  EXPECT_FALSE(i_only->output_ports()[0].direct_feedthrough());
  EXPECT_EQ(i_only->continuous_state_size(), 1);
  EXPECT_EQ(i_only->zero_crossing_count(), 0);
  EXPECT_EQ(i_only->state_coupling(), StateCoupling::kNone);
}

TEST(Pid, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"form", "series"}}),
                       "/form: expected \"parallel\" or \"ideal\", got \"series\"");
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"D", 1.0}, {"N", 0.0}}),
                       "N (the derivative filter coefficient) must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"D", 1.0}, {"N", -5.0}}), "must be a positive number");
  EXPECT_DIAGRAM_ERROR(
      make_block("PID", {{"upper_saturation_limit", 1.0}, {"lower_saturation_limit", 1.0}}),
      "expected lower_saturation_limit < upper_saturation_limit, got 1 and 1");
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"anti_windup_method", "back_calculation"}}),
                       "anti_windup_method needs a saturation");
  EXPECT_DIAGRAM_ERROR(
      make_block("PID", {{"anti_windup_method", "back-calculation"}}),
      "/anti_windup_method: expected \"none\", \"back_calculation\" or \"clamping\"");
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"upper_saturation_limit", 1.0}, {"Kb", 2.0}}),
                       "/Kb: only with anti_windup_method \"back_calculation\"");
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"initial_condition_filter", 1.0}}),
                       "/initial_condition_filter: not allowed with D = 0");
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"P", "x"}}), "/P");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("PID", Json::object());
}

TEST(Pid, InitialConditionsAreTheIntegratorAndFilterStates) {
  const auto b = make_block(
      "PID",
      {{"D", 1.0}, {"initial_condition_integrator", 0.5}, {"initial_condition_filter", -2.0}});
  testing::BlockHarness h(*b);
  EXPECT_EQ(h.initial_conditions().first, vec({0.5, -2.0}));
}

}  // namespace
}  // namespace flotilla::pid_test

// The delay-differential equation x'(t) = -x(t - 1), x = 1 for t <= 0, built as
// Integrator -> TransportDelay(1, initial_output 1) -> Gain(-1) -> Integrator, against its
// exact solution by the method of steps: on [k, k + 1], x is the polynomial of degree
// k + 1 p_k(s) = p_k(0) - integral_0^s p_{k-1}, s = t - k, with p_{-1} = 1 and
// p_k(0) = p_{k-1}(1). The breaking points t = 1, 2, ... are the delay's time events; with
// them off the integrator steps over the kinks of x' and x'' and loses accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/event_test_util.hpp"

namespace flotilla::delay_dde_test {
namespace {

using testing::make_block;

// The exact solution's polynomials p_0 ... p_{segments - 1} (coefficients of s^i).
std::vector<std::vector<double>> exact_segments(int segments, double before = 1.0) {
  std::vector<std::vector<double>> p;
  std::vector<double> previous = {before};  // p_{-1}
  double start = 1.0;                       // x(0)
  for (int k = 0; k < segments; ++k) {
    std::vector<double> next(previous.size() + 1, 0.0);
    next[0] = start;
    for (std::size_t i = 0; i < previous.size(); ++i)
      next[i + 1] = -previous[i] / static_cast<double>(i + 1);
    start = 0.0;
    for (double c : next) start += c;  // p_k(1)
    p.push_back(next);
    previous = next;
  }
  return p;
}

double exact(const std::vector<std::vector<double>>& p, double t) {
  const auto k = static_cast<std::size_t>(std::min(std::floor(t), p.size() - 1.0));
  const double s = t - static_cast<double>(k);
  double x = 0.0;
  for (std::size_t i = p[k].size(); i-- > 0;) x = x * s + p[k][i];
  return x;
}

struct DdeRun {
  RunResult result;
  double worst = 0.0;  // max |x - exact| over the log
};

DdeRun run_dde(int breaking_points, const std::string& interpolation, Method method,
               double before = 1.0, double rtol = 1e-10) {
  DiagramBuilder b;
  b.add("x", make_block("Integrator", {{"initial_condition", 1.0}}));
  b.add("delay", make_block("TransportDelay", {{"delay_time", 1.0},
                                               {"initial_output", before},
                                               {"interpolation", interpolation},
                                               {"breaking_points", breaking_points}}));
  b.add("minus", make_block("Gain", {{"gain", -1.0}}));
  b.connect("x.y", "delay.u");
  b.connect("delay.y", "minus.u");
  b.connect("minus.y", "x.u");
  const System system = std::move(b).build();
  SolverSettings s = testing::tight_settings(10.0);  // rtol 1e-10, atol 1e-12
  s.method = method;
  s.relative_tolerance = rtol;
  s.absolute_tolerance = rtol / 100;
  Simulator sim(system, s);
  MemorySink sink;
  DdeRun run;
  run.result = sim.run(resolve_log(system, {{"x", "x.y"}}), sink);
  const auto p = exact_segments(10, before);
  const std::vector<double> x = sink.column("x");
  for (std::size_t i = 0; i < x.size(); ++i)
    run.worst = std::max(run.worst, std::fabs(x[i] - exact(p, sink.times()[i])));
  return run;
}

TEST(TransportDelayDde, ExactSolutionIsThePiecewisePolynomial) {
  const auto p = exact_segments(3);
  EXPECT_NEAR(exact(p, 0.5), 0.5, 1e-15);                          // 1 - t
  EXPECT_NEAR(exact(p, 1.5), 1.0 - 1.5 + 0.5 * 0.5 * 0.5, 1e-15);  // 1 - t + (t-1)^2/2
  EXPECT_NEAR(exact(p, 2.0), -0.5, 1e-15);
}

// Within 1e-8 of the exact solution over [0, 10] at rtol 1e-10 (BDF, the default quintic
// interpolation of the history), with the breaking points 1, 2, ..., 6 as time events.
TEST(TransportDelayDde, MatchesTheMethodOfStepsSolution) {
  const DdeRun run = run_dde(6, "quintic", Method::kBdf);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  EXPECT_EQ(run.result.stats.time_events, 6);
  std::cout << "bdf quintic: max error " << run.worst << ", " << run.result.stats.steps
            << " steps\n";
  EXPECT_LT(run.worst, 1e-8);
}

// The history's interpolation must keep up with the integrator's order: cubic (4 points)
// loses two orders of magnitude under BDF; Adams (orders up to 12) takes longer steps, so
// even quintic interpolation is only good to 1e-7 there.
TEST(TransportDelayDde, InterpolationOrderMatters) {
  const DdeRun quintic = run_dde(6, "quintic", Method::kBdf);
  const DdeRun cubic = run_dde(6, "cubic", Method::kBdf);
  const DdeRun adams = run_dde(6, "quintic", Method::kAdams);
  for (const DdeRun* run : {&cubic, &adams})
    ASSERT_EQ(run->result.status, RunResult::Status::kCompleted) << run->result.message;
  std::cout << "bdf cubic: " << cubic.worst << ", adams quintic: " << adams.worst << "\n";
  EXPECT_GT(cubic.worst, 100.0 * quintic.worst);
  EXPECT_LT(cubic.worst, 1e-6);
  EXPECT_LT(adams.worst, 1e-7);
}

// Without the breaking points the integrator steps over the delayed kinks (x'' jumps at
// t = 1, x''' at 2, ...): CVODE's error control absorbs them here, at some cost in
// accuracy (7.9e-10 against 3.7e-10 at rtol 1e-10, in 448 steps against 553).
TEST(TransportDelayDde, WithoutBreakingPointsTheIntegratorStepsOverTheKinks) {
  const DdeRun on = run_dde(6, "quintic", Method::kBdf);
  const DdeRun off = run_dde(0, "quintic", Method::kBdf);
  ASSERT_EQ(off.result.status, RunResult::Status::kCompleted) << off.result.message;
  EXPECT_EQ(off.result.stats.time_events, 0);
  std::cout << "breaking points on: " << on.worst << " (" << on.result.stats.steps
            << " steps), off: " << off.worst << " (" << off.result.stats.steps << " steps)\n";
  EXPECT_GT(off.worst, on.worst);
  EXPECT_LT(off.worst, 1e-8);
}

// Where the delayed signal jumps (a Step through the delay into an Integrator), the
// integrator steps over the delayed jump without the breaking point: x = max(0, t - 1.5)
// is then off by far more than with it.
TEST(TransportDelayDde, WithoutBreakingPointsADelayedJumpIsSteppedOver) {
  double worst[2] = {0.0, 0.0};
  for (int n : {6, 0}) {
    DiagramBuilder b;
    b.add("step", make_block("Step", {{"step_time", 1.0}}));
    b.add("delay", make_block("TransportDelay", {{"delay_time", 0.5}, {"breaking_points", n}}));
    b.add("x", make_block("Integrator", Json::object()));
    b.connect("step.y", "delay.u");
    b.connect("delay.y", "x.u");
    const System system = std::move(b).build();
    SolverSettings s;  // rtol 1e-6, atol 1e-8
    s.final_time = 4.0;
    Simulator sim(system, s);
    MemorySink sink;
    const RunResult result = sim.run(resolve_log(system, {{"x", "x.y"}}), sink);
    ASSERT_EQ(result.status, RunResult::Status::kCompleted) << result.message;
    const std::vector<double> x = sink.column("x");
    for (std::size_t i = 0; i < x.size(); ++i)
      worst[n == 0] =
          std::max(worst[n == 0], std::fabs(x[i] - std::max(0.0, sink.times()[i] - 1.5)));
  }
  std::cout << "delayed step, rtol 1e-6: breaking points on " << worst[0] << ", off " << worst[1]
            << "\n";
  EXPECT_LT(worst[0], 1e-9);
  EXPECT_GT(worst[1], 100.0 * worst[0]);
}

// An open chain: Step(1) -> TransportDelay(0.5) -> Integrator gives x = max(0, t - 1.5)
// exactly (the delayed step is the breaking point 1.5, a time event); and
// Ramp -> VariableTransportDelay(d = 0.3) gives y = max(0, t - 0.3).
TEST(TransportDelayDiagram, DelayedStepAndRampMatchTheClosedForms) {
  DiagramBuilder b;
  b.add("step", make_block("Step", {{"step_time", 1.0}}));
  b.add("delay", make_block("TransportDelay", {{"delay_time", 0.5}}));
  b.add("x", make_block("Integrator", Json::object()));
  b.add("ramp", make_block("Ramp", Json::object()));
  b.add("d", make_block("Constant", {{"value", 0.3}}));
  b.add("vdelay", make_block("VariableTransportDelay", {{"maximum_delay", 1.0}}));
  b.connect("step.y", "delay.u");
  b.connect("delay.y", "x.u");
  b.connect("ramp.y", "vdelay.u");
  b.connect("d.y", "vdelay.d");
  const System system = std::move(b).build();
  // max_step below the delays: x is linear, and CVODE's steps would otherwise grow past
  // them, reading the histories past their last points (extrapolated).
  SolverSettings s = testing::tight_settings(4.0);
  s.max_step = 0.1;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult result =
      sim.run(resolve_log(system, {{"y", "delay.y"}, {"x", "x.y"}, {"v", "vdelay.y"}}), sink);
  ASSERT_EQ(result.status, RunResult::Status::kCompleted) << result.message;
  for (std::size_t k = 0; k < sink.times().size(); ++k) {
    const double t = sink.times()[k];
    // A constant through the quintic interpolation, to rounding amplified by the uneven
    // points of CVODE's first steps after the Step's event.
    ASSERT_NEAR(sink.column("y")[k], t < 1.5 ? 0.0 : 1.0, 1e-12) << "t = " << t;
    ASSERT_NEAR(sink.column("x")[k], std::max(0.0, t - 1.5), 1e-9) << "t = " << t;
    ASSERT_NEAR(sink.column("v")[k], std::max(0.0, t - 0.3), 1e-9) << "t = " << t;
  }
}

}  // namespace
}  // namespace flotilla::delay_dde_test

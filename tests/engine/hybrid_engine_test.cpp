// The engine's hybrid machinery beyond located zero crossings: time events (the integrator
// stops exactly at a Step's, Pulse's or Ramp's switching time), major steps (blocks that
// see the end of every integrator step), surfaces only watched at step ends (zero-crossing
// detection off), the chattering guard, and a run ended at a major step.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "blocks/generic/integrator.hpp"
#include "blocks/generic/pulse.hpp"
#include "blocks/generic/ramp.hpp"
#include "blocks/generic/step.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "tests/support/test_ball.hpp"

namespace flotilla::hybrid_engine_test {
namespace {

using testing::ball_system;
using testing::Bounce;
using testing::closed_form;
using testing::tight;

// A source's output integrated: x(t) = integral of y.
System integrated(std::unique_ptr<Block> source) {
  DiagramBuilder b;
  b.add("src", std::move(source));
  b.add("x", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(1)));
  b.connect("src.y", "x.u");
  return std::move(b).build();
}

SolverSettings horizon(double final_time, double output_interval) {
  SolverSettings s;
  s.final_time = final_time;
  s.output_interval = output_interval;
  return s;
}

// x = 2 (t - 0.7) after the step: exact to rounding at the default tolerances, because no
// step straddles the jump (BDF integrates a constant exactly).
TEST(TimeEvents, StepIntegratedIsExactAtDefaultTolerances) {
  const System system = integrated(std::make_unique<blocks::Step>(
      0.7, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 2.0)));
  Simulator sim(system, horizon(2.0, 0.1));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "x.y"}, {"s", "src.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  EXPECT_EQ(r.stats.time_events, 1);
  const auto x = sink.column("x");
  const auto s = sink.column("s");
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = sink.times()[i];
    EXPECT_NEAR(x[i], t < 0.7 ? 0.0 : 2.0 * (t - 0.7), 1e-12) << "t = " << t;
  }
  EXPECT_EQ(s[7], 2.0);  // the row at the step time shows the value after the event
  EXPECT_EQ(s[6], 0.0);
}

// Ten pulses of 0.3 s each by t = 10: x(10) = 10 * 0.3 * amplitude, twenty edges.
TEST(TimeEvents, PulseTrainIntegratedCountsItsOnTime) {
  const System system = integrated(
      std::make_unique<blocks::Pulse>(Eigen::VectorXd::Constant(1, 1.5), 1.0, 30.0, 0.25));
  Simulator sim(system, horizon(10.0, 0.5));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "x.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  EXPECT_EQ(r.stats.time_events, 20);
  EXPECT_NEAR(sink.column("x").back(), 10 * 0.3 * 1.5, 1e-10);
}

// x = (t - 1)^2 after a ramp of slope 2 starting at t = 1 (1e-8 at rtol 1e-10).
TEST(TimeEvents, RampIntegratedIsAParabolaFromItsStart) {
  const System system = integrated(std::make_unique<blocks::Ramp>(Eigen::VectorXd::Constant(1, 2.0),
                                                                  1.0, Eigen::VectorXd::Zero(1)));
  Simulator sim(system, tight(3.0));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "x.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  EXPECT_EQ(r.stats.time_events, 1);
  const auto x = sink.column("x");
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = sink.times()[i];
    EXPECT_NEAR(x[i], t < 1.0 ? 0.0 : (t - 1.0) * (t - 1.0), 1e-8) << "t = " << t;
  }
}

// A diagram without continuous state still stops at time events.
TEST(TimeEvents, DiagramWithoutStatesSwitchesAtTheEvent) {
  DiagramBuilder b;
  b.add("src",
        std::make_unique<blocks::Step>(0.705, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)));
  const System system = std::move(b).build();
  Simulator sim(system, horizon(1.0, 0.01));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"s", "src.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  EXPECT_EQ(r.stats.time_events, 1);
  EXPECT_EQ(sink.column("s")[70], 0.0);
  EXPECT_EQ(sink.column("s")[71], 1.0);
}

// Records the time of every major step it sees.
class StepWatcher final : public Block {
 public:
  explicit StepWatcher(std::vector<double>* times) : times_(times) { declare_major_steps(); }
  void outputs(const Context&) const override {}
  void major_step(const Context& ctx, EventContext&) const override {
    times_->push_back(ctx.time());
  }

 private:
  std::vector<double>* times_;  // test instrumentation only
};

// Major steps: the start, then the end of every CVODE step, whatever the output grid.
TEST(MajorSteps, EveryIntegratorStepEndIndependentOfTheOutputGrid) {
  std::vector<std::vector<double>> seen;
  std::vector<long> steps;
  for (double interval : {0.5, 0.013}) {
    std::vector<double> times;
    std::vector<Bounce> bounces;
    DiagramBuilder b;
    b.add("ball", std::make_unique<testing::Ball>(false, &bounces));
    b.add("watch", std::make_unique<StepWatcher>(&times));
    const System system = std::move(b).build();
    Simulator sim(system, horizon(1.0, interval));
    MemorySink sink;
    const RunResult r = sim.run(resolve_log(system, {{"h", "ball.h"}}), sink);
    ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
    EXPECT_EQ(static_cast<long>(times.size()), r.stats.steps + 1);
    EXPECT_EQ(times.front(), 0.0);
    EXPECT_EQ(times.back(), 1.0);
    for (std::size_t i = 1; i < times.size(); ++i) EXPECT_LT(times[i - 1], times[i]);
    seen.push_back(times);
    steps.push_back(r.stats.steps);
  }
  EXPECT_EQ(seen[0], seen[1]);
}

// Detection off: the ball's bounce is found at the end of the step that crossed, late by
// up to a step (0.155 s at rtol 1e-6: BDF takes long steps on a parabola), with the ball
// below the floor and faster there (the rebound gains energy); with detection the bounce
// is located.
TEST(WatchedSurfaces, BallWithoutDetectionBouncesLateAtAStepEnd) {
  const std::vector<Bounce> exact = closed_form(2);
  double late = 0.0;
  for (ZeroCrossingControl control :
       {ZeroCrossingControl::kDisableAll, ZeroCrossingControl::kUseLocalSettings}) {
    std::vector<Bounce> bounces;
    const System system = ball_system(true, &bounces);
    SolverSettings s = tight(exact.back().time + 0.5);
    s.relative_tolerance = 1e-6;
    s.absolute_tolerance = 1e-8;
    s.zero_crossing_control = control;
    Simulator sim(system, s);
    MemorySink sink;
    MemoryEventSink events;
    RunOptions options;
    options.events = &events;
    const RunResult r = sim.run(resolve_log(system, {{"h", "ball.h"}}), sink, options);
    ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
    ASSERT_GE(bounces.size(), 2u);
    ASSERT_EQ(events.events().size(), bounces.size());
    const double error = bounces[0].time - exact[0].time;
    if (control == ZeroCrossingControl::kDisableAll) {
      late = error;
      EXPECT_GT(error, 1e-3);
      EXPECT_LT(error, 0.5);
      EXPECT_GT(bounces[0].rebound, exact[0].rebound * 1.01);
    } else {
      EXPECT_LT(std::fabs(error), 1e-5);
      EXPECT_GT(late, 100.0 * std::fabs(error));
    }
  }
}

// x' = -m, m = +1 above the surface x = 0 and -1 below: at x = 0 every handler sends x
// back across it at once (a relay without hysteresis: sliding, chattering).
class Chatter final : public Block {
 public:
  Chatter() {
    declare_output("x", 1, false);
    declare_continuous_state(1);
    declare_zero_crossings({{"", CrossingDirection::kEither}});
    declare_modes(1);
  }
  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.state(); }
  void derivatives(const Context& ctx, VectorMap xdot) const override { xdot[0] = -ctx.modes()[0]; }
  void initial_conditions(const Context&, VectorMap x0, VectorMap) const override { x0[0] = 1.0; }
  void initial_modes(const Context&, VectorMap modes) const override { modes[0] = 1.0; }
  void zero_crossings(const Context& ctx, std::span<double> g) const override {
    g[0] = ctx.state()[0];
  }
  void on_zero_crossing(const Context&, EventContext& event) const override {
    event.modes()[0] = event.crossings()[0].direction == CrossingDirection::kFalling ? -1.0 : 1.0;
  }
};

TEST(ChatteringGuard, StopsARelayWithoutHysteresisNamingBlockAndTime) {
  DiagramBuilder b;
  b.add("relay", std::make_unique<Chatter>());
  const System system = std::move(b).build();
  for (long limit : {1000L, 5L}) {
    SolverSettings s = horizon(3.0, 0.1);
    s.max_consecutive_zero_crossings = limit;
    Simulator sim(system, s);
    MemorySink sink;
    const RunResult r = sim.run(resolve_log(system, {{"x", "relay.x"}}), sink);
    ASSERT_EQ(r.status, RunResult::Status::kFailed);
    const std::string expected =
        "block 'relay' had " + std::to_string(limit + 1) + " zero crossings in a row";
    EXPECT_NE(r.message.find(expected), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("chattering or Zeno behaviour"), std::string::npos) << r.message;
    EXPECT_NEAR(r.end_time, 1.0, 1e-6);
    EXPECT_GE(sink.times().back(), 0.9 - 1e-12);  // the rows up to the failure are kept
  }
}

// A block that ends the run at the first major step where its input is non-zero.
class StopWhenNonZero final : public Block {
 public:
  StopWhenNonZero() {
    declare_input("u", 1);
    declare_major_steps();
  }
  void outputs(const Context&) const override {}
  void major_step(const Context& ctx, EventContext& event) const override {
    if (ctx.input(0)[0] != 0.0) event.request_stop("the input is non-zero");
  }
};

TEST(MajorSteps, ABlockStopsTheRunAtATimeEvent) {
  DiagramBuilder b;
  b.add("step",
        std::make_unique<blocks::Step>(2.5, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)));
  b.add("x", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(1)));
  b.add("stop", std::make_unique<StopWhenNonZero>());
  b.connect("step.y", "x.u");
  b.connect("step.y", "stop.u");
  const System system = std::move(b).build();
  Simulator sim(system, horizon(10.0, 0.5));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "x.y"}}), sink);
  EXPECT_EQ(r.status, RunResult::Status::kStopped);
  EXPECT_EQ(r.end_time, 2.5);
  EXPECT_EQ(sink.times().back(), 2.5);  // the row at the stop is written
  EXPECT_NE(r.message.find("stopped by block 'stop' at t = 2.5: the input is non-zero"),
            std::string::npos)
      << r.message;
}

}  // namespace
}  // namespace flotilla::hybrid_engine_test

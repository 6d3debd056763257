// Backlash (the play operator): outputs per engagement, surfaces, handlers and major steps
// through the harness, and a diagram through the Simulator with CVODE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "blocks/generic/backlash.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/event_test_util.hpp"

namespace flotilla::backlash_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using Dir = CrossingDirection;

Eigen::VectorXd v1(double x) {
  return Eigen::VectorXd::Constant(1, x);
}

TEST(Backlash, DeclaresTwoSurfacesAModeAndMajorStepsPerElement) {
  blocks::Backlash block(Eigen::Vector2d(1.0, 0.5), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 0);
  EXPECT_EQ(block.mode_size(), 2);
  EXPECT_TRUE(block.has_major_steps());
  ASSERT_EQ(block.zero_crossing_count(), 4);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "up[0]");
  EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, Dir::kRising);
  EXPECT_EQ(block.zero_crossing_surfaces()[3].name, "down[1]");
  EXPECT_EQ(block.zero_crossing_surfaces()[3].direction, Dir::kFalling);
  blocks::Backlash scalar(v1(1.0), v1(0.0));
  EXPECT_EQ(scalar.zero_crossing_surfaces()[0].name, "up");
  EXPECT_EQ(scalar.zero_crossing_surfaces()[1].name, "down");
}

TEST(Backlash, OutputsAndSurfacesInTheDeadBandAndEngaged) {
  blocks::Backlash block(v1(1.0), v1(0.2));
  BlockHarness h(block);
  EXPECT_EQ(h.initial_modes(), v1(0.2));
  // In the dead band: u - 0.5 <= y_held <= u + 0.5, y = y_held.
  h.set_input("u", v1(0.5));
  EXPECT_EQ(h.output("y"), v1(0.2));
  testing::expect_near(h.zero_crossings(), Eigen::Vector2d(-0.2, 0.8), 1e-15);
  // Driven up: y = u - 0.5; driven down: y = u + 0.5.
  h.set_input("u", v1(1.25));
  EXPECT_EQ(h.output("y"), v1(0.75));
  testing::expect_near(h.zero_crossings(), Eigen::Vector2d(0.55, 1.55), 1e-15);
  h.set_input("u", v1(-1.0));
  EXPECT_EQ(h.output("y"), v1(-0.5));
  testing::expect_near(h.zero_crossings(), Eigen::Vector2d(-1.7, -0.7), 1e-15);
}

TEST(Backlash, HandlersAndMajorStepsHoldTheOutput) {
  blocks::Backlash block(v1(1.0), v1(0.2));
  BlockHarness h(block);
  h.initial_modes();
  // Located engagement (u - 0.5 - y_held within a root tolerance of 0, either sign): y is
  // continuous there, y_held keeps it.
  h.set_input("u", v1(0.7 - 1e-13));
  h.fire({{0, Dir::kRising}});
  EXPECT_EQ(h.modes(), v1(0.2));
  h.set_input("u", v1(0.7 + 1e-13));
  h.fire({{0, Dir::kRising}});
  EXPECT_NEAR(h.modes()[0], 0.2 + 1e-13, 1e-15);
  // Detection off: the step ended with u well past the edge; y_held catches up.
  h.set_input("u", v1(1.9));
  h.fire({{0, Dir::kRising}});
  EXPECT_EQ(h.modes(), v1(1.4));
  // Major steps: u back to 1.2 keeps y (in the band), u down to 0.4 drives it to 0.9.
  h.set_input("u", v1(1.2));
  h.major_step();
  EXPECT_EQ(h.modes(), v1(1.4));
  EXPECT_EQ(h.output("y"), v1(1.4));
  h.set_input("u", v1(0.4));
  h.major_step();
  EXPECT_NEAR(h.modes()[0], 0.9, 1e-15);
  // Zero width: y = u, both surfaces cross together at the detection-off end of a step.
  blocks::Backlash none(v1(0.0), v1(0.0));
  BlockHarness hn(none);
  hn.initial_modes();
  hn.set_input("u", v1(-0.3));
  EXPECT_EQ(hn.output("y"), v1(-0.3));
  hn.fire({{1, Dir::kFalling}});
  EXPECT_EQ(hn.modes(), v1(-0.3));
}

// The hysteresis loop through major steps: u = 2 sin(t) sampled at the major steps; y is
// the play of u with y_held at the last step.
TEST(Backlash, PlayOperatorOverASequenceOfMajorSteps) {
  blocks::Backlash block(v1(1.0), v1(0.0));
  BlockHarness h(block);
  h.initial_modes();
  const double us[] = {0.3, 1.0, 2.0, 1.6, 1.2, 0.5, -1.0, -0.4, 0.2};
  const double ys[] = {0.0, 0.5, 1.5, 1.5, 1.5, 1.0, -0.5, -0.5, -0.3};
  for (std::size_t k = 0; k < std::size(us); ++k) {
    h.set_input("u", v1(us[k]));
    EXPECT_NEAR(h.output("y")[0], ys[k], 1e-15) << "u = " << us[k];
    h.major_step();
  }
}

TEST(Backlash, RegistryAndParameterErrors) {
  auto block = make_block("Backlash", {{"deadband_width", {1.0, 2.0}}, {"initial_output", 0.5}});
  EXPECT_EQ(block->input_ports()[0].width, 2);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_modes(), Eigen::Vector2d(0.5, 0.5));
  auto defaults = make_block("Backlash", Json::object());
  BlockHarness hd(*defaults);
  hd.initial_modes();
  hd.set_input("u", v1(0.75));
  EXPECT_EQ(hd.output("y"), v1(0.25));  // w = 1, initial_output = 0
  EXPECT_DIAGRAM_ERROR(make_block("Backlash", {{"deadband_width", -1.0}}),
                       "deadband_width must be a finite number >= 0, got deadband_width[0] = -1");
  EXPECT_DIAGRAM_ERROR(
      make_block("Backlash", {{"deadband_width", {1.0, 2.0}}, {"initial_output", {1.0, 2.0, 3.0}}}),
      "test.json: /blocks/0/params/deadband_width: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Backlash", Json::object());
}

// u = sin t into a backlash of width 1 from y_held = 0, y integrated (the diagram needs a
// continuous state for its zero crossings): y = 0 until u - 1/2 reaches 0 at pi/6 (an
// event "up:rising"), then y = sin t - 1/2 up to the extremum at pi/2.
System sine_backlash() {
  DiagramBuilder b;
  b.add("u", make_block("Sine", Json::object()));
  b.add("play", make_block("Backlash", {{"deadband_width", 1.0}}));
  b.add("area", make_block("Integrator", Json::object()));
  b.connect("u.y", "play.u");
  b.connect("play.y", "area.u");
  return std::move(b).build();
}

TEST(Backlash, EngagementOfASineIsLocated) {
  using std::numbers::pi;
  const System system = sine_backlash();
  const testing::EventRun run = testing::run_with_events(system, 1.5, {{"y", "play.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const auto& events = run.events;
  const auto& sink = run.sink;
  ASSERT_EQ(events.events().size(), 1u);
  EXPECT_NEAR(events.events()[0].time, pi / 6, 1e-9 * pi / 6);
  EXPECT_EQ(events.events()[0].block, "play");
  EXPECT_EQ(events.events()[0].what, "up:rising");
  const std::vector<double> y = sink.column("y");
  for (std::size_t k = 0; k < y.size(); ++k)
    ASSERT_NEAR(y[k], std::max(0.0, std::sin(sink.times()[k]) - 0.5), 1e-9) << sink.times()[k];
}

// Waits for the engine's major steps (issue 13). After the extremum of u at pi/2, y_held
// is y at the first major step past it: 1/2 less the lag of one step (u is flat there: at
// most (step)^2 / 2; here under 1e-3), held until u + 1/2 falls to it just after t = pi
// (the event "down:falling", located to 1e-9: sin t2 + 1/2 = y_held), then y = sin t + 1/2.
TEST(Backlash, DisengagementAtTheExtremumThenTheDownwardEngagement) {
  using std::numbers::pi;
  const System system = sine_backlash();
  const testing::EventRun run = testing::run_with_events(system, 4.0, {{"y", "play.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const auto& events = run.events;
  const auto& sink = run.sink;
  ASSERT_EQ(events.events().size(), 2u);
  EXPECT_EQ(events.events()[1].what, "down:falling");
  const double t2 = events.events()[1].time;
  const std::vector<double> y = sink.column("y");
  const std::vector<double>& times = sink.times();
  const auto after_extremum = static_cast<std::size_t>(
      std::find_if(times.begin(), times.end(), [](double t) { return t > pi / 2 + 0.05; }) -
      times.begin());
  const double held = y[after_extremum];
  EXPECT_GT(held, 0.5 - 1e-3);
  EXPECT_LE(held, 0.5);
  EXPECT_NEAR(std::sin(t2) + 0.5, held, 1e-9);
  EXPECT_NEAR(t2, pi, 2e-3);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = times[k];
    if (t < pi / 2) {
      ASSERT_NEAR(y[k], std::max(0.0, std::sin(t) - 0.5), 1e-9) << "t = " << t;
    }
    if (t > pi / 2 + 0.05 && t <= t2) {
      ASSERT_EQ(y[k], held) << "t = " << t;
    }
    if (t > t2) {
      ASSERT_NEAR(y[k], std::sin(t) + 0.5, 1e-9) << "t = " << t;
    }
  }
}

}  // namespace
}  // namespace flotilla::backlash_test

// Integrator's external reset and output limits (anti-windup): surfaces, modes and
// handlers through the harness, and diagrams through the Simulator with CVODE against the
// closed forms (a bouncing ball from two integrators; a limited integrator of a cosine).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/studies/run_directory.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/event_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::integrator_events_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using Dir = CrossingDirection;

Eigen::VectorXd v(std::initializer_list<double> values) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) out[i++] = x;
  return out;
}

blocks::IntegratorOptions limits(double lower, double upper) {
  blocks::IntegratorOptions o;
  o.lower_limit = v({lower});
  o.upper_limit = v({upper});
  return o;
}

TEST(IntegratorEvents, WithoutTheNewParametersNothingChanges) {
  auto block = make_block("Integrator", {{"initial_condition", {1.0, 2.0}}});
  EXPECT_EQ(block->zero_crossing_count(), 0);
  EXPECT_EQ(block->mode_size(), 0);
  EXPECT_FALSE(block->has_major_steps());
  ASSERT_EQ(block->input_ports().size(), 1u);
  ASSERT_EQ(block->output_ports().size(), 1u);
  EXPECT_EQ(block->input_ports()[0].name, "u");
}

TEST(IntegratorEvents, LimitsDeclareSurfacesAndModes) {
  blocks::IntegratorOptions o;
  o.lower_limit = v({-1.0, -std::numeric_limits<double>::infinity()});
  o.upper_limit = v({1.0, std::numeric_limits<double>::infinity()});
  blocks::Integrator block(v({0.0, 0.0}), o);
  ASSERT_EQ(block.zero_crossing_count(), 3);  // the second element has no limit
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "upper[0]");
  EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, Dir::kRising);
  EXPECT_EQ(block.zero_crossing_surfaces()[1].name, "lower[0]");
  EXPECT_EQ(block.zero_crossing_surfaces()[1].direction, Dir::kFalling);
  EXPECT_EQ(block.zero_crossing_surfaces()[2].name, "release[0]");
  EXPECT_EQ(block.zero_crossing_surfaces()[2].direction, Dir::kEither);
  EXPECT_EQ(block.mode_size(), 2);
  EXPECT_TRUE(block.has_major_steps());
  EXPECT_EQ(block.input_ports().size(), 1u);
}

TEST(IntegratorEvents, OutputsDerivativesAndSurfacesPerMode) {
  blocks::Integrator block(v({0.0}), limits(-1.0, 2.0));
  BlockHarness h(block);
  EXPECT_EQ(h.initial_modes(), v({0.0}));
  h.set_state(v({0.5}));
  h.set_input("u", v({3.0}));
  // Free: y = x, x_dot = u; surfaces x - upper, x - lower, release inactive (1).
  EXPECT_EQ(h.output("y"), v({0.5}));
  EXPECT_EQ(h.derivatives(), v({3.0}));
  EXPECT_EQ(h.zero_crossings(), v({-1.5, 1.5, 1.0}));
  // Held at the upper limit: y = upper, x_dot = 0; the release surface is u.
  h.set_state(v({2.0}));
  h.set_modes(v({1.0}));
  EXPECT_EQ(h.output("y"), v({2.0}));
  EXPECT_EQ(h.derivatives(), v({0.0}));
  EXPECT_EQ(h.zero_crossings(), v({0.0, 3.0, 3.0}));
  // Held at the lower limit.
  h.set_state(v({-1.0}));
  h.set_modes(v({-1.0}));
  h.set_input("u", v({-0.25}));
  EXPECT_EQ(h.output("y"), v({-1.0}));
  EXPECT_EQ(h.derivatives(), v({0.0}));
  EXPECT_EQ(h.zero_crossings(), v({-3.0, 0.0, -0.25}));
}

TEST(IntegratorEvents, ReachingALimitHoldsAndClampsTheState) {
  blocks::Integrator block(v({0.0}), limits(-1.0, 2.0));
  BlockHarness h(block);
  h.initial_modes();
  // Located: x within the root tolerance below the limit, u outward.
  h.set_state(v({2.0 - 1e-12}));
  h.set_input("u", v({3.0}));
  EXPECT_FALSE(h.fire({{0, Dir::kRising}}).stop);
  EXPECT_EQ(h.modes(), v({1.0}));
  EXPECT_EQ(h.state(), v({2.0}));
  // Released when u crosses zero (falling) at the upper limit.
  h.set_input("u", v({-1e-13}));
  h.fire({{2, Dir::kFalling}});
  EXPECT_EQ(h.modes(), v({0.0}));
  EXPECT_EQ(h.state(), v({2.0}));
  // The lower limit, then released by u rising.
  h.set_state(v({-1.0}));
  h.set_input("u", v({-2.0}));
  h.fire({{1, Dir::kFalling}});
  EXPECT_EQ(h.modes(), v({-1.0}));
  h.set_input("u", v({0.5}));
  h.fire({{2, Dir::kRising}});
  EXPECT_EQ(h.modes(), v({0.0}));
  EXPECT_EQ(h.state(), v({-1.0}));
  // At the limit with u already pointing back: clamped, left free.
  h.set_state(v({2.0 + 1e-12}));
  h.set_input("u", v({-0.1}));
  h.fire({{0, Dir::kRising}});
  EXPECT_EQ(h.modes(), v({0.0}));
  EXPECT_EQ(h.state(), v({2.0}));
}

TEST(IntegratorEvents, DetectionOffTheHandlerSettlesFromTheValues) {
  blocks::IntegratorOptions o;
  o.lower_limit = v({-1.0, -1.0});
  o.upper_limit = v({2.0, 2.0});
  blocks::Integrator block(v({0.0, 0.0}), o);
  BlockHarness h(block);
  h.initial_modes();
  h.set_modes(v({0.0, 1.0}));
  // At the end of a step: element 0 went 0.3 past its upper limit, element 1's u (held at
  // upper) went well below zero. Surfaces: 0 upper[0], 1 lower[0], 2 release[0], 3
  // upper[1], 4 lower[1], 5 release[1].
  h.set_state(v({2.3, 2.0}));
  h.set_input("u", v({4.0, -0.7}));
  h.fire({{0, Dir::kRising}, {5, Dir::kFalling}});
  EXPECT_EQ(h.modes(), v({1.0, 0.0}));
  EXPECT_EQ(h.state(), v({2.0, 2.0}));
  // Past the lower limit by 0.5 with u outward.
  h.set_modes(v({0.0, 0.0}));
  h.set_state(v({-1.5, 0.0}));
  h.set_input("u", v({-1.0, 0.0}));
  h.fire({{1, Dir::kFalling}});
  EXPECT_EQ(h.modes(), v({-1.0, 0.0}));
  EXPECT_EQ(h.state(), v({-1.0, 0.0}));
}

TEST(IntegratorEvents, InitialConditionIsClampedAndAMajorStepHoldsAtTheLimit) {
  blocks::Integrator block(v({5.0}), limits(-1.0, 2.0));
  BlockHarness h(block);
  const auto [x0, xd0] = h.initial_conditions();
  EXPECT_EQ(x0, v({2.0}));
  h.set_state(x0);
  EXPECT_EQ(h.initial_modes(), v({0.0}));
  h.set_input("u", v({-1.0}));  // pointing back: stays free
  h.major_step();
  EXPECT_EQ(h.modes(), v({0.0}));
  h.set_input("u", v({1.0}));  // outward: held
  h.major_step();
  EXPECT_EQ(h.modes(), v({1.0}));
  h.set_state(v({0.5}));  // inside, free: a major step leaves it
  h.set_modes(v({0.0}));
  h.major_step();
  EXPECT_EQ(h.modes(), v({0.0}));
}

TEST(IntegratorEvents, ResetSetsTheStateToTheValueInput) {
  blocks::IntegratorOptions o;
  o.reset = Dir::kFalling;
  blocks::Integrator block(v({1.0, 2.0}), o);
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.input_ports()[1].name, "reset");
  EXPECT_EQ(block.input_ports()[1].width, 1);
  EXPECT_EQ(block.input_ports()[2].name, "value");
  EXPECT_EQ(block.input_ports()[2].width, 2);
  ASSERT_EQ(block.zero_crossing_count(), 1);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "");
  EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, Dir::kFalling);
  EXPECT_EQ(block.mode_size(), 0);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_input("reset", v({-0.25}));
  EXPECT_EQ(h.zero_crossings(), v({-0.25}));
  h.set_state(v({3.0, 4.0}));
  h.set_input("value", v({-7.0, 8.0}));
  h.fire({{0, Dir::kFalling}});
  EXPECT_EQ(h.state(), v({-7.0, 8.0}));
}

TEST(IntegratorEvents, AResetValueOutsideTheLimitsIsClamped) {
  blocks::IntegratorOptions o = limits(-1.0, 2.0);
  o.reset = Dir::kEither;
  blocks::Integrator block(v({0.0}), o);
  ASSERT_EQ(block.zero_crossing_count(), 4);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "reset");
  BlockHarness h(block);
  h.initial_modes();
  h.set_modes(v({-1.0}));
  h.set_state(v({-1.0}));
  h.set_input("u", v({0.5}));
  h.set_input("value", v({9.0}));
  // The reset and the release crossed together: the reset decides; u points outward at
  // the clamped value, so the element is held at upper.
  h.fire({{0, Dir::kRising}, {3, Dir::kRising}});
  EXPECT_EQ(h.state(), v({2.0}));
  EXPECT_EQ(h.modes(), v({1.0}));
  h.set_input("u", v({-0.5}));
  h.set_input("value", v({0.25}));
  h.fire({{0, Dir::kFalling}});
  EXPECT_EQ(h.state(), v({0.25}));
  EXPECT_EQ(h.modes(), v({0.0}));
}

TEST(IntegratorEvents, RegistryAndParameterErrors) {
  auto block = make_block("Integrator", {{"initial_condition", 0.5},
                                         {"reset", "rising"},
                                         {"upper_limit", {1.0, 2.0, 3.0}},
                                         {"lower_limit", -1.0}});
  ASSERT_EQ(block->input_ports().size(), 3u);
  EXPECT_EQ(block->input_ports()[2].width, 3);
  EXPECT_EQ(block->mode_size(), 3);
  EXPECT_EQ(block->zero_crossing_count(), 1 + 3 * 3);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().first, v({0.5, 0.5, 0.5}));
  auto clamped =
      make_block("Integrator",
                 {{"initial_condition", {3.0, -3.0}}, {"upper_limit", 1.0}, {"lower_limit", -2.0}});
  BlockHarness hc(*clamped);
  EXPECT_EQ(hc.initial_conditions().first, v({1.0, -2.0}));
  EXPECT_DIAGRAM_ERROR(make_block("Integrator", {{"reset", "up"}}),
                       "test.json: /blocks/0/params/reset: expected \"none\", \"rising\", "
                       "\"falling\" or \"either\", got \"up\"");
  EXPECT_DIAGRAM_ERROR(make_block("Integrator", {{"reset", 1}}),
                       "test.json: /blocks/0/params/reset: expected a string");
  EXPECT_DIAGRAM_ERROR(make_block("Integrator", {{"upper_limit", 1.0}, {"lower_limit", 1.0}}),
                       "expected lower_limit < upper_limit, got lower_limit[0] = 1 and "
                       "upper_limit[0] = 1");
  EXPECT_DIAGRAM_ERROR(make_block("Integrator", {{"initial_condition", {0.0, 0.0}},
                                                 {"upper_limit", {1.0, 2.0, 3.0}}}),
                       "test.json: /blocks/0/params/upper_limit: expected 2 numbers, got 3");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Integrator", Json({{"reset", "falling"}}));
}

// --- Diagrams through the Simulator (CVODE) ----------------------------------------------

// x_dot = cos t, x(0) = 0, limits [-1.2, 0.5]: x = sin t to the upper limit at pi/6, held
// until cos t falls through 0 at pi/2, then x = sin t - 0.5 to the lower limit -1.2 at
// pi + asin(0.7), held until cos t rises through 0 at 3 pi / 2, then x = sin t - 0.2.
TEST(IntegratorEvents, AntiWindupOfACosineMatchesTheClosedForm) {
  using std::numbers::pi;
  DiagramBuilder b;
  b.add("u", make_block("Sine", {{"phase", pi / 2}}));
  b.add("x", make_block("Integrator", {{"upper_limit", 0.5}, {"lower_limit", -1.2}}));
  b.connect("u.y", "x.u");
  const System system = std::move(b).build();
  const testing::EventRun run = testing::run_with_events(system, 6.0, {{"x", "x.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const auto& events = run.events;
  const auto& sink = run.sink;
  const std::vector<std::pair<double, std::string>> exact = {{pi / 6, "upper:rising"},
                                                             {pi / 2, "release:falling"},
                                                             {pi + std::asin(0.7), "lower:falling"},
                                                             {1.5 * pi, "release:rising"}};
  ASSERT_EQ(events.events().size(), exact.size());
  for (std::size_t k = 0; k < exact.size(); ++k) {
    EXPECT_NEAR(events.events()[k].time, exact[k].first, 1e-9 * exact[k].first) << k;
    EXPECT_EQ(events.events()[k].block, "x");
    EXPECT_EQ(events.events()[k].what, exact[k].second);
  }
  const std::vector<double> x = sink.column("x");
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = sink.times()[k];
    double expected = std::sin(t);
    if (t > pi / 6) expected = 0.5;
    if (t > pi / 2) expected = std::sin(t) - 0.5;
    if (t > exact[2].first) expected = -1.2;
    if (t > 1.5 * pi) expected = std::sin(t) - 0.2;
    ASSERT_NEAR(x[k], expected, 1e-8) << "t = " << t;
  }
}

// u = 1 into x with upper limit 2 from x(0) = 0.5: x = min(0.5 + t, 2), held from 1.5.
TEST(IntegratorEvents, ConstantInputStopsAtTheUpperLimit) {
  DiagramBuilder b;
  b.add("u", make_block("Constant", {{"value", 1.0}}));
  b.add("x", make_block("Integrator", {{"initial_condition", 0.5}, {"upper_limit", 2.0}}));
  b.connect("u.y", "x.u");
  const System system = std::move(b).build();
  const testing::EventRun run = testing::run_with_events(system, 3.0, {{"x", "x.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const auto& events = run.events;
  const auto& sink = run.sink;
  ASSERT_EQ(events.events().size(), 1u);
  EXPECT_NEAR(events.events()[0].time, 1.5, 1.5e-9);
  EXPECT_EQ(events.events()[0].what, "upper:rising");
  const std::vector<double> x = sink.column("x");
  for (std::size_t k = 0; k < x.size(); ++k)
    ASSERT_NEAR(x[k], std::min(0.5 + sink.times()[k], 2.0), 1e-9) << sink.times()[k];
  EXPECT_EQ(x.back(), 2.0);
}

constexpr double kH0 = 10.0;
constexpr double kG = 9.81;
constexpr double kE = 0.8;

// A bouncing ball from two integrators: h_dot = v, v_dot = -g, v reset (falling) on h to
// -0.8 v.
LoadedDiagram ball() {
  DiagramBuilder b;
  b.add("g", make_block("Constant", {{"value", -kG}}));
  b.add("v", make_block("Integrator", {{"reset", "falling"}}));
  b.add("h", make_block("Integrator", {{"initial_condition", kH0}}));
  b.add("bounce", make_block("Gain", {{"gain", -kE}}));
  b.connect("g.y", "v.u");
  b.connect("v.y", "h.u");
  b.connect("h.y", "v.reset");
  b.connect("v.y", "bounce.u");
  b.connect("bounce.y", "v.value");
  LoadedDiagram d;
  d.file = "ball (test)";
  d.system = std::move(b).build();
  d.log = {{"h", "h.y"}, {"v", "v.y"}};
  return d;
}

// t1 = sqrt(2 h0 / g), the rebound speed e sqrt(2 g h0), the second bounce 2 e v1 / g later.
TEST(IntegratorEvents, BouncingBallFromTwoIntegratorsMatchesTheClosedForm) {
  const LoadedDiagram d = ball();
  const double t1 = std::sqrt(2.0 * kH0 / kG);
  const double rebound = kE * std::sqrt(2.0 * kG * kH0);
  const double t2 = t1 + 2.0 * rebound / kG;
  const testing::EventRun run = testing::run_with_events(d.system, t2 + 0.1, d.log);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const auto& events = run.events;
  const auto& sink = run.sink;
  ASSERT_EQ(events.events().size(), 2u);
  EXPECT_NEAR(events.events()[0].time, t1, 1e-9 * t1);
  EXPECT_NEAR(events.events()[1].time, t2, 1e-9 * t2);
  EXPECT_EQ(events.events()[0].block, "v");
  EXPECT_EQ(events.events()[0].what, "falling");
  // Between the bounces v = rebound - g (t - t1).
  const std::vector<double> vs = sink.column("v");
  int checked = 0;
  for (std::size_t k = 0; k < vs.size(); ++k) {
    const double t = sink.times()[k];
    if (t <= t1 || t >= t2) continue;
    EXPECT_NEAR(vs[k] + kG * (t - t1), rebound, 1e-9 * rebound) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // events.csv: the first row.
  const auto dir = std::filesystem::temp_directory_path() / "flotilla_integrator_events_test";
  std::filesystem::remove_all(dir);
  const RunResult rd = run_to_directory(d, testing::tight_settings(t1 + 0.5), dir.string());
  ASSERT_EQ(rd.status, RunResult::Status::kCompleted) << rd.message;
  std::istringstream lines(test::read_file((dir / "events.csv").string()));
  std::string header, line;
  std::getline(lines, header);
  std::getline(lines, line);
  EXPECT_EQ(header, "time,block,event");
  EXPECT_EQ(line.substr(line.find(',')), ",v,falling");
  EXPECT_NEAR(std::stod(line.substr(0, line.find(','))), t1, 1e-9 * t1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flotilla::integrator_events_test

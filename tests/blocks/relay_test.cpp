// Relay and HitCrossing: outputs per mode, surfaces, handlers (located crossings and
// crossings seen only at a step's end), major steps, initial modes, parameters, registry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "blocks/generic/hit_crossing.hpp"
#include "blocks/generic/relay.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::relay_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kNoEvent = -std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr CrossingDirection kRising = CrossingDirection::kRising;
constexpr CrossingDirection kFalling = CrossingDirection::kFalling;

// Switch on at 0.5, off at -0.5; output 3 on, -2 off.
blocks::Relay hysteresis() {
  return blocks::Relay(vec({0.5}), vec({-0.5}), vec({3.0}), vec({-2.0}));
}

TEST(Relay, PortsSurfacesAndOutputsPerMode) {
  const blocks::Relay block = hysteresis();
  EXPECT_EQ(block.input_ports()[0].width, 1);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  ASSERT_EQ(block.zero_crossing_count(), 2);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "on");
  EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, kRising);
  EXPECT_EQ(block.zero_crossing_surfaces()[1].name, "off");
  EXPECT_EQ(block.zero_crossing_surfaces()[1].direction, kFalling);
  EXPECT_EQ(block.mode_size(), 2);
  BlockHarness h(block);
  h.set_input("u", vec({0.2}));
  EXPECT_EQ(h.zero_crossings(), vec({0.2 - 0.5, 0.2 + 0.5}));
  h.set_modes(vec({1.0, kNoEvent}));
  EXPECT_EQ(h.output("y")[0], 3.0);
  h.set_input("u", vec({100.0}));  // the output reads the mode, not u
  h.set_modes(vec({0.0, kNoEvent}));
  EXPECT_EQ(h.output("y")[0], -2.0);
}

TEST(Relay, StartsOnOnlyAtOrAboveTheOnPoint) {
  const blocks::Relay block = hysteresis();
  BlockHarness h(block);
  const std::pair<double, double> cases[] = {
      {-1.0, 0.0}, {0.0, 0.0}, {0.4999, 0.0}, {0.5, 1.0}, {2.0, 1.0}};
  for (const auto& [u, mode] : cases) {
    h.set_input("u", vec({u}));
    EXPECT_EQ(h.initial_modes(), vec({mode, kNoEvent})) << "u(t0) = " << u;
  }
}

TEST(Relay, HandlerTurnsOnAndOffAtItsPoints) {
  const blocks::Relay block = hysteresis();
  BlockHarness h(block);
  h.set_modes(vec({0.0, kNoEvent}));
  h.set_time(0.5);
  h.set_input("u", vec({0.5 - 1e-16}));  // located, a rounding error short of the point
  h.fire({{0, kRising}});
  EXPECT_EQ(h.modes(), vec({1.0, 0.5}));
  EXPECT_EQ(h.output("y")[0], 3.0);
  h.major_step();  // at the event: kept
  EXPECT_EQ(h.modes()[0], 1.0);
  h.set_time(3.5);
  h.set_input("u", vec({-0.5 + 1e-16}));
  h.fire({{1, kFalling}});
  EXPECT_EQ(h.modes(), vec({0.0, 3.5}));
}

// With crossing detection off, one step may cross both points: the value decides where it
// lies past one, and between them the relay switched twice.
TEST(Relay, BothPointsCrossedInOneStep) {
  const blocks::Relay block = hysteresis();
  BlockHarness h(block);
  const struct {
    double before;
    double u;
    double after;
  } cases[] = {{0.0, 0.9, 1.0}, {1.0, -0.9, 0.0}, {0.0, 0.1, 0.0}, {1.0, 0.1, 1.0}};
  for (const auto& c : cases) {
    h.set_modes(vec({c.before, kNoEvent}));
    h.set_input("u", vec({c.u}));
    h.set_time(2.0);
    h.fire({{0, kRising}, {1, kFalling}});
    EXPECT_EQ(h.modes(), vec({c.after, 2.0})) << "from " << c.before << " to u = " << c.u;
  }
}

TEST(Relay, MajorStepFollowsAJumpAndHoldsBetweenThePoints) {
  const blocks::Relay block = hysteresis();
  BlockHarness h(block);
  h.set_input("u", vec({0.0}));
  h.initial_modes();
  h.set_time(1.0);
  h.set_input("u", vec({0.3}));
  h.major_step();
  EXPECT_EQ(h.modes()[0], 0.0);  // between: holds off
  h.set_input("u", vec({0.5}));
  h.major_step();
  EXPECT_EQ(h.modes()[0], 1.0);  // at the on point: on
  h.set_input("u", vec({-0.3}));
  h.major_step();
  EXPECT_EQ(h.modes()[0], 1.0);  // between: holds on
  h.set_input("u", vec({-0.5}));
  h.major_step();
  EXPECT_EQ(h.modes()[0], 0.0);  // at the off point: off
}

TEST(Relay, ElementWise) {
  blocks::Relay block(vec({0.0, 1.0}), vec({0.0, -1.0}), vec({1.0, 10.0}), vec({0.0, -10.0}));
  ASSERT_EQ(block.zero_crossing_count(), 4);
  EXPECT_EQ(block.zero_crossing_surfaces()[2].name, "on[1]");
  EXPECT_EQ(block.zero_crossing_surfaces()[3].name, "off[1]");
  BlockHarness h(block);
  h.set_input("u", vec({0.0, 0.0}));
  EXPECT_EQ(h.initial_modes(), vec({1.0, 0.0, kNoEvent}));  // equal points: u = 0 is on
  EXPECT_EQ(h.output("y"), vec({1.0, -10.0}));
  EXPECT_EQ(h.zero_crossings(), vec({0.0, 0.0, -1.0, 1.0}));
  h.set_time(1.0);
  h.fire({{3, kFalling}});  // only element 1's off point
  EXPECT_EQ(h.modes(), vec({1.0, 0.0, 1.0}));
  h.fire({{0, kRising}, {2, kRising}});
  EXPECT_EQ(h.modes(), vec({1.0, 1.0, 1.0}));
}

TEST(Relay, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(blocks::Relay r(vec({0.0}), vec({1.0}), vec({1.0}), vec({0.0})),
                       "expected on_switch_value >= off_switch_value, got on_switch_value[0] = 0 "
                       "and off_switch_value[0] = 1");
  EXPECT_DIAGRAM_ERROR(blocks::Relay r(vec({NAN}), vec({0.0}), vec({1.0}), vec({0.0})),
                       "on_switch_value[0] = nan");
  EXPECT_DIAGRAM_ERROR(blocks::Relay r(vec({1.0}), vec({0.0, 0.0}), vec({1.0}), vec({0.0})),
                       "must have the same length, got 1, 2, 1 and 1");
}

TEST(Relay, Registry) {
  auto defaults = make_block("Relay", Json::object());
  BlockHarness h(*defaults);
  h.set_input("u", vec({kEps}));
  EXPECT_EQ(h.initial_modes()[0], 1.0);  // on at u >= eps
  EXPECT_EQ(h.output("y")[0], 1.0);
  h.set_input("u", vec({0.0}));
  EXPECT_EQ(h.initial_modes()[0], 0.0);
  EXPECT_EQ(h.output("y")[0], 0.0);
  EXPECT_EQ(h.zero_crossings(), vec({-kEps, -kEps}));

  auto block = make_block("Relay", {{"on_switch_value", {1.0, 2.0}},
                                    {"off_switch_value", -1.0},
                                    {"on_output_value", 5.0},
                                    {"off_output_value", -5.0}});
  EXPECT_EQ(block->input_ports()[0].width, 2);
  BlockHarness hv(*block);
  hv.set_input("u", vec({1.5, 1.5}));
  hv.initial_modes();
  EXPECT_EQ(hv.output("y"), vec({5.0, -5.0}));
  EXPECT_DIAGRAM_ERROR(make_block("Relay", {{"on_switch_value", 0.0}, {"off_switch_value", 1.0}}),
                       "test.json: /blocks/0/params: Relay: expected on_switch_value >= "
                       "off_switch_value");
  EXPECT_DIAGRAM_ERROR(
      make_block("Relay", {{"on_switch_value", {1.0, 2.0}}, {"off_switch_value", {0.0, 0.0, 0.0}}}),
      "test.json: /blocks/0/params/on_switch_value: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Relay", Json({{"on_switch_value", 1.0}}));
}

TEST(HitCrossing, SurfacesAndOutputOnlyAtTheHit) {
  blocks::HitCrossing block(vec({0.5, -1.0}), kRising);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  ASSERT_EQ(block.zero_crossing_count(), 2);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "[0]");
  EXPECT_EQ(block.zero_crossing_surfaces()[1].direction, kRising);
  EXPECT_EQ(block.mode_size(), 2);
  BlockHarness h(block);
  h.set_input("u", vec({0.75, 0.75}));
  EXPECT_EQ(h.zero_crossings(), vec({0.25, 1.75}));
  EXPECT_EQ(h.initial_modes(), vec({kNoEvent, kNoEvent}));
  h.set_time(0.0);
  EXPECT_EQ(h.output("y"), vec({0.0, 0.0}));
  h.set_time(1.5);
  h.fire({{1, kRising}});
  EXPECT_EQ(h.modes(), vec({kNoEvent, 1.5}));
  EXPECT_EQ(h.output("y"), vec({0.0, 1.0}));
  h.set_time(std::nextafter(1.5, 2.0));
  EXPECT_EQ(h.output("y"), vec({0.0, 0.0}));
  h.set_time(2.0);
  h.fire({{0, kRising}, {1, kRising}});  // both in one step (detection off)
  EXPECT_EQ(h.output("y"), vec({1.0, 1.0}));
  EXPECT_EQ(h.modes(), vec({2.0, 2.0}));
}

TEST(HitCrossing, Registry) {
  auto block = make_block("HitCrossing", {{"offset", 2.0}, {"direction", "falling"}});
  EXPECT_EQ(block->zero_crossing_surfaces()[0].direction, kFalling);
  EXPECT_EQ(block->zero_crossing_surfaces()[0].name, "");
  BlockHarness h(*block);
  h.set_input("u", vec({1.0}));
  EXPECT_EQ(h.zero_crossings()[0], -1.0);
  auto defaults = make_block("HitCrossing", {{"width", 3}});
  EXPECT_EQ(defaults->input_ports()[0].width, 3);
  EXPECT_EQ(defaults->zero_crossing_surfaces()[0].direction, CrossingDirection::kEither);
  BlockHarness hd(*defaults);
  hd.set_input("u", vec({-1.0, 0.0, 1.0}));
  EXPECT_EQ(hd.zero_crossings(), vec({-1.0, 0.0, 1.0}));
  EXPECT_DIAGRAM_ERROR(make_block("HitCrossing", {{"direction", "up"}}),
                       "test.json: /blocks/0/params/direction: expected \"rising\", \"falling\" "
                       "or \"either\", got \"up\"");
  EXPECT_DIAGRAM_ERROR(blocks::HitCrossing hc(vec({INFINITY}), kRising),
                       "offset must be finite, got inf");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("HitCrossing", Json({{"offset", 1.0}}));
}

}  // namespace
}  // namespace flotilla::relay_test

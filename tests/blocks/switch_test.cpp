// Switch and MultiportSwitch: outputs per mode, surfaces, handlers (located crossings and
// crossings seen only at a step's end), major steps, initial modes, parameters, registry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "blocks/generic/multiport_switch.hpp"
#include "blocks/generic/switch.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::switch_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kNoEvent = -std::numeric_limits<double>::infinity();
constexpr CrossingDirection kRising = CrossingDirection::kRising;
constexpr CrossingDirection kFalling = CrossingDirection::kFalling;

// u1 = [1, 2], u3 = [-1, -2]; u2 as given.
void set_switch_inputs(BlockHarness& h, const Eigen::VectorXd& u2) {
  h.set_input("u1", vec({1.0, 2.0}));
  h.set_input("u2", u2);
  h.set_input("u3", vec({-1.0, -2.0}));
}

TEST(Switch, PortsSurfacesAndModes) {
  blocks::Switch block(blocks::SwitchCriteria::kGreaterOrEqual, vec({0.5}), 2);
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.input_ports()[1].width, 1);
  EXPECT_EQ(block.input_ports()[2].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.zero_crossing_count(), 1);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "");
  EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, CrossingDirection::kEither);
  EXPECT_EQ(block.mode_size(), 2);  // the switch, and the time of the last event
  EXPECT_TRUE(block.has_major_steps());
}

TEST(Switch, OutputsFollowTheModeNotTheControl) {
  blocks::Switch block(blocks::SwitchCriteria::kGreaterOrEqual, vec({0.5}), 2);
  BlockHarness h(block);
  set_switch_inputs(h, vec({-3.0}));  // the criterion fails, but the mode says u1
  h.set_modes(vec({1.0, kNoEvent}));
  EXPECT_EQ(h.output("y"), vec({1.0, 2.0}));
  set_switch_inputs(h, vec({3.0}));
  h.set_modes(vec({0.0, kNoEvent}));
  EXPECT_EQ(h.output("y"), vec({-1.0, -2.0}));
}

TEST(Switch, InitialModesAndSurfaceForEachCriterion) {
  struct Case {
    blocks::SwitchCriteria criteria;
    double threshold;
    double u2;
    double mode;
    double g;
  };
  const Case cases[] = {
      {blocks::SwitchCriteria::kGreaterOrEqual, 0.5, 0.5, 1.0, 0.0},
      {blocks::SwitchCriteria::kGreaterOrEqual, 0.5, 0.25, 0.0, -0.25},
      {blocks::SwitchCriteria::kGreater, 0.5, 0.5, 0.0, 0.0},
      {blocks::SwitchCriteria::kGreater, 0.5, 0.75, 1.0, 0.25},
      {blocks::SwitchCriteria::kNonZero, 0.0, 0.0, 0.0, 0.0},
      {blocks::SwitchCriteria::kNonZero, 0.0, -1e-300, 1.0, -1e-300},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(::testing::Message()
                 << "criteria " << static_cast<int>(c.criteria) << ", u2 = " << c.u2);
    blocks::Switch block(c.criteria, vec({c.threshold}), 2);
    BlockHarness h(block);
    set_switch_inputs(h, vec({c.u2}));
    EXPECT_EQ(h.initial_modes(), vec({c.mode, kNoEvent}));
    EXPECT_EQ(h.zero_crossings()[0], c.g);
    EXPECT_EQ(h.output("y")[0], c.mode == 1.0 ? 1.0 : -1.0);
  }
}

TEST(Switch, HandlerSetsTheModeFromTheDirection) {
  blocks::Switch block(blocks::SwitchCriteria::kGreater, vec({0.5}), 2);
  BlockHarness h(block);
  // Located: u2 a rounding error short of the threshold; rising passes u1 all the same.
  set_switch_inputs(h, vec({0.5 - 1e-16}));
  h.set_time(1.25);
  h.set_modes(vec({0.0, kNoEvent}));
  EXPECT_FALSE(h.fire({{0, kRising}}).stop);
  EXPECT_EQ(h.modes(), vec({1.0, 1.25}));
  EXPECT_EQ(h.output("y"), vec({1.0, 2.0}));
  // The major step at the event keeps it; a later one follows the value.
  h.major_step();
  EXPECT_EQ(h.modes()[0], 1.0);
  h.set_time(1.5);
  h.major_step();
  EXPECT_EQ(h.modes(), vec({0.0, 1.25}));
  // Falling, seen only at the end of a step (detection off): u2 well below.
  set_switch_inputs(h, vec({-4.0}));
  h.set_modes(vec({1.0, 1.25}));
  h.set_time(2.0);
  h.fire({{0, kFalling}});
  EXPECT_EQ(h.modes(), vec({0.0, 2.0}));
}

TEST(Switch, NonZeroPassesTheFirstInputOnBothSidesOfACrossing) {
  blocks::Switch block(blocks::SwitchCriteria::kNonZero, vec({0.0}), 2);
  BlockHarness h(block);
  set_switch_inputs(h, vec({0.0}));
  h.set_modes(vec({0.0, kNoEvent}));
  h.fire({{0, kFalling}});
  EXPECT_EQ(h.modes()[0], 1.0);
  h.set_modes(vec({0.0, kNoEvent}));
  h.fire({{0, kRising}});
  EXPECT_EQ(h.modes()[0], 1.0);
}

TEST(Switch, ElementWiseControlSwitchesEachElement) {
  blocks::Switch block(blocks::SwitchCriteria::kGreaterOrEqual, vec({0.0, 10.0}), 2);
  EXPECT_EQ(block.input_ports()[1].width, 2);
  EXPECT_EQ(block.zero_crossing_count(), 2);
  EXPECT_EQ(block.zero_crossing_surfaces()[1].name, "[1]");
  BlockHarness h(block);
  set_switch_inputs(h, vec({1.0, 1.0}));
  EXPECT_EQ(h.initial_modes(), vec({1.0, 0.0, kNoEvent}));
  EXPECT_EQ(h.output("y"), vec({1.0, -2.0}));
  EXPECT_EQ(h.zero_crossings(), vec({1.0, -9.0}));
  // Both surfaces crossed in one step (detection off): each element from its direction.
  set_switch_inputs(h, vec({-1.0, 11.0}));
  h.set_time(3.0);
  h.fire({{0, kFalling}, {1, kRising}});
  EXPECT_EQ(h.modes(), vec({0.0, 1.0, 3.0}));
  EXPECT_EQ(h.output("y"), vec({-1.0, 2.0}));
}

// A control that jumps (a held signal changing at another block's event, a sample hit)
// crosses no located surface: the next major step switches.
TEST(Switch, MajorStepFollowsAJumpOfTheControl) {
  blocks::Switch block(blocks::SwitchCriteria::kGreaterOrEqual, vec({0.5}), 2);
  BlockHarness h(block);
  set_switch_inputs(h, vec({0.0}));
  h.initial_modes();
  set_switch_inputs(h, vec({1.0}));
  h.set_time(0.7);
  EXPECT_FALSE(h.major_step().stop);
  EXPECT_EQ(h.modes(), vec({1.0, kNoEvent}));
}

TEST(Switch, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(blocks::Switch s(blocks::SwitchCriteria::kGreater, vec({0.0, 0.0}), 3),
                       "u2 must have 1 element or the width 3 of u1 and u3, got 2");
  EXPECT_DIAGRAM_ERROR(blocks::Switch s(blocks::SwitchCriteria::kGreater, vec({NAN}), 1),
                       "threshold must be finite, got nan");
  EXPECT_DIAGRAM_ERROR(blocks::Switch s(blocks::SwitchCriteria::kNonZero, vec({1.0}), 1),
                       "criteria u2 != 0 takes no threshold");
}

TEST(Switch, Registry) {
  auto block = make_block("Switch", {{"criteria", "u2 > threshold"}, {"threshold", 2.0}});
  EXPECT_EQ(block->input_ports()[1].width, 1);
  BlockHarness h(*block);
  h.set_input("u1", vec({5.0}));
  h.set_input("u2", vec({2.0}));
  h.set_input("u3", vec({7.0}));
  EXPECT_EQ(h.initial_modes()[0], 0.0);  // 2 > 2 fails
  EXPECT_EQ(h.output("y")[0], 7.0);
  EXPECT_EQ(h.zero_crossings()[0], 0.0);

  auto defaults = make_block("Switch", Json::object());  // u2 >= 0
  BlockHarness hd(*defaults);
  hd.set_input("u1", vec({5.0}));
  hd.set_input("u2", vec({0.0}));
  hd.set_input("u3", vec({7.0}));
  EXPECT_EQ(hd.initial_modes()[0], 1.0);

  auto element_wise = make_block("Switch", {{"threshold", {0.0, 1.0, 2.0}}, {"width", 3}});
  EXPECT_EQ(element_wise->input_ports()[1].width, 3);
  auto simulink = make_block("Switch", {{"criteria", "u2 ~= 0"}});
  BlockHarness hs(*simulink);
  hs.set_input("u1", vec({5.0}));
  hs.set_input("u2", vec({-0.5}));
  hs.set_input("u3", vec({7.0}));
  EXPECT_EQ(hs.initial_modes()[0], 1.0);

  EXPECT_DIAGRAM_ERROR(make_block("Switch", {{"criteria", "u2 < threshold"}}),
                       "test.json: /blocks/0/params/criteria: expected \"u2 >= threshold\", "
                       "\"u2 > threshold\", \"u2 != 0\" or \"u2 ~= 0\", got \"u2 < threshold\"");
  EXPECT_DIAGRAM_ERROR(make_block("Switch", {{"criteria", "u2 != 0"}, {"threshold", 1.0}}),
                       "test.json: /blocks/0/params/threshold: not used with criteria "
                       "\"u2 != 0\"");
  EXPECT_DIAGRAM_ERROR(make_block("Switch", {{"control_width", 2}, {"width", 3}}),
                       "test.json: /blocks/0/params/control_width: expected 1 or the width 3 of "
                       "u1 and u3, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("Switch", {{"threshold", {1.0, 2.0}}, {"width", 3}}),
                       "/blocks/0/params/control_width: expected 1 or the width 3");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Switch", Json({{"threshold", 0.0}}));
}

TEST(MultiportSwitch, PortsAndSurfacesAtTheIntegers) {
  blocks::MultiportSwitch block(3, 2);
  ASSERT_EQ(block.input_ports().size(), 4u);
  EXPECT_EQ(block.input_ports()[0].name, "control");
  EXPECT_EQ(block.input_ports()[0].width, 1);
  EXPECT_EQ(block.input_ports()[3].name, "u3");
  EXPECT_EQ(block.input_ports()[3].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  ASSERT_EQ(block.zero_crossing_count(), 3);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "control=1");
  EXPECT_EQ(block.zero_crossing_surfaces()[2].name, "control=3");
  BlockHarness h(block);
  h.set_input("control", vec({2.25}));
  EXPECT_EQ(h.zero_crossings(), vec({1.25, 0.25, -0.75}));
}

TEST(MultiportSwitch, RegionsTruncateAndOutOfRangeSelectsTheLastInput) {
  blocks::MultiportSwitch block(3, 1);
  const std::pair<double, double> cases[] = {{-5.0, 0.0},  {-0.5, 0.0}, {0.999, 0.0}, {1.0, 1.0},
                                             {1.999, 1.0}, {2.0, 2.0},  {3.0, 3.0},   {3.5, 3.0},
                                             {1e9, 3.0},   {NAN, 0.0}};
  for (const auto& [control, region] : cases) EXPECT_EQ(block.region(control), region) << control;
  BlockHarness h(block);
  h.set_input("u1", vec({10.0}));
  h.set_input("u2", vec({20.0}));
  h.set_input("u3", vec({30.0}));
  const std::pair<double, double> outputs[] = {{0.0, 30.0}, {1.0, 10.0}, {2.0, 20.0}, {3.0, 30.0}};
  for (const auto& [mode, y] : outputs) {
    h.set_input("control", vec({100.0}));  // read through the mode only
    h.set_modes(vec({mode, kNoEvent}));
    EXPECT_EQ(h.output("y")[0], y) << "mode " << mode;
  }
  h.set_input("control", vec({2.5}));
  EXPECT_EQ(h.initial_modes(), vec({2.0, kNoEvent}));
}

TEST(MultiportSwitch, HandlerFromTheDirectionOrFromTheValue) {
  blocks::MultiportSwitch block(3, 1);
  BlockHarness h(block);
  h.set_time(4.0);
  // Located: the control within rounding of 2, on the wrong side of it.
  h.set_input("control", vec({2.0 - 4e-16}));
  h.set_modes(vec({1.0, kNoEvent}));
  h.fire({{1, kRising}});
  EXPECT_EQ(h.modes(), vec({2.0, 4.0}));
  h.set_input("control", vec({1.0 + 2e-16}));
  h.fire({{0, kFalling}});
  EXPECT_EQ(h.modes(), vec({0.0, 4.0}));  // below 1: out of range
  // Detection off: one step crossed 1, 2 and 3; the control is at 3.75.
  h.set_input("control", vec({3.75}));
  h.set_modes(vec({0.0, kNoEvent}));
  h.set_time(5.0);
  h.fire({{0, kRising}, {1, kRising}, {2, kRising}});
  EXPECT_EQ(h.modes(), vec({3.0, 5.0}));
  // Major steps: kept at the event, then the value's region.
  h.set_input("control", vec({1.5}));
  h.major_step();
  EXPECT_EQ(h.modes()[0], 3.0);
  h.set_time(5.5);
  h.major_step();
  EXPECT_EQ(h.modes()[0], 1.0);
}

TEST(MultiportSwitch, Registry) {
  auto block = make_block("MultiportSwitch", {{"inputs", 2}, {"width", 3}});
  ASSERT_EQ(block->input_ports().size(), 3u);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  h.set_input("control", vec({2.0}));
  h.set_input("u1", Eigen::Vector3d(1.0, 2.0, 3.0));
  h.set_input("u2", Eigen::Vector3d(4.0, 5.0, 6.0));
  h.initial_modes();
  EXPECT_EQ(h.output("y"), Eigen::Vector3d(4.0, 5.0, 6.0));
  EXPECT_EQ(make_block("MultiportSwitch", Json::object())->input_ports().size(), 4u);
  EXPECT_DIAGRAM_ERROR(make_block("MultiportSwitch", {{"inputs", 1}}),
                       "test.json: /blocks/0/params/inputs: expected an integer in [2, 1024], "
                       "got 1");
  EXPECT_DIAGRAM_ERROR(blocks::MultiportSwitch m(1, 1),
                       "the number of data inputs must be >= 2, got 1");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("MultiportSwitch", Json({{"inputs", 2}}));
}

}  // namespace
}  // namespace flotilla::switch_test

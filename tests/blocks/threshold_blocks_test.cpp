// The element-wise switching blocks on ThresholdBlock (Saturation, DeadZone, Sign, Abs,
// CoulombViscousFriction), one at a time through BlockHarness: outputs by mode (held, never
// re-tested against u), the surfaces, the handler's transitions (at a located crossing, and
// with detection off: several surfaces crossed, u past them), initial modes, major steps,
// parameter errors and the registry. Whole diagrams: switching_simulation_test.cpp.
#include <gtest/gtest.h>

#include <limits>

#include "blocks/generic/abs.hpp"
#include "blocks/generic/coulomb_viscous_friction.hpp"
#include "blocks/generic/dead_zone.hpp"
#include "blocks/generic/saturation.hpp"
#include "blocks/generic/sign.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::threshold_blocks_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr CrossingDirection kUp = CrossingDirection::kRising;
constexpr CrossingDirection kDown = CrossingDirection::kFalling;

// Scalar Saturation to [-1, 0.5] at u, modes [mode, no crossing yet].
struct Scalar {
  blocks::Saturation block{vec({-1.0}), vec({0.5})};
  BlockHarness h{block};
  explicit Scalar(double u) {
    h.set_input(0, vec({u}));
    h.initial_modes();
  }
};

TEST(SaturationZeroCrossings, Declarations) {
  blocks::Saturation one(vec({-1.0}), vec({1.0}));
  ASSERT_EQ(one.zero_crossing_count(), 2);
  EXPECT_EQ(one.zero_crossing_surfaces()[0].name, "lower");
  EXPECT_EQ(one.zero_crossing_surfaces()[1].name, "upper");
  EXPECT_EQ(one.zero_crossing_surfaces()[0].direction, CrossingDirection::kEither);
  EXPECT_EQ(one.mode_size(), 2);  // the mode and the last crossing time
  EXPECT_TRUE(one.has_major_steps());
  blocks::Saturation two(vec({-1.0, 0.0}), vec({1.0, 2.0}));
  ASSERT_EQ(two.zero_crossing_count(), 4);
  EXPECT_EQ(two.zero_crossing_surfaces()[2].name, "lower[1]");
  EXPECT_EQ(two.zero_crossing_surfaces()[3].name, "upper[1]");
  EXPECT_EQ(two.mode_size(), 4);
}

TEST(SaturationZeroCrossings, OutputByModeNotByInput) {
  Scalar s(0.7);
  EXPECT_EQ(s.h.modes()[0], 1.0);
  EXPECT_EQ(s.h.output(0)[0], 0.5);
  s.h.set_modes(vec({0.0, 0.0}));  // linear, held: y = u even past the limit
  EXPECT_EQ(s.h.output(0)[0], 0.7);
  s.h.set_modes(vec({-1.0, 0.0}));
  EXPECT_EQ(s.h.output(0)[0], -1.0);
}

TEST(SaturationZeroCrossings, SurfacesAreTheDistancesToTheLimits) {
  Scalar s(0.7);
  testing::expect_near(s.h.zero_crossings(), vec({1.7, 0.2}), 1e-15);
  // An infinite limit's surface is a constant of its sign: it never crosses.
  blocks::Saturation open(vec({-kInf}), vec({kInf}));
  BlockHarness h(open);
  h.set_input(0, vec({1e300}));
  EXPECT_EQ(h.zero_crossings(), vec({1.0, -1.0}));
}

TEST(SaturationZeroCrossings, InitialModesFromTheInput) {
  blocks::Saturation block(vec({-1.0, -1.0, -1.0, 2.0}), vec({1.0, 1.0, 1.0, 2.0}));
  BlockHarness h(block);
  h.set_input(0, vec({-3.0, 0.2, 1.0, 2.0}));
  const Eigen::VectorXd m = h.initial_modes();
  EXPECT_EQ(m.head(4), vec({-1.0, 0.0, 1.0, 1.0}));        // at the limit: saturated
  EXPECT_EQ(m[4], std::numeric_limits<double>::lowest());  // no crossing yet
  EXPECT_EQ(h.output(0), vec({-1.0, 0.2, 1.0, 2.0}));
}

TEST(SaturationZeroCrossings, LocatedCrossingsFollowTheDirection) {
  Scalar s(0.2);
  s.h.set_time(0.5);
  s.h.set_input(0, vec({0.5 - 1e-15}));  // on the surface, on the near side
  s.h.fire({{1, kUp}});
  EXPECT_EQ(s.h.modes(), vec({1.0, 0.5}));  // upper, crossed at t = 0.5
  EXPECT_EQ(s.h.output(0)[0], 0.5);
  s.h.set_time(1.0);
  s.h.set_input(0, vec({0.5 + 1e-15}));
  s.h.fire({{1, kDown}});
  EXPECT_EQ(s.h.modes()[0], 0.0);
  s.h.set_input(0, vec({-1.0}));
  s.h.fire({{0, kDown}});
  EXPECT_EQ(s.h.modes()[0], -1.0);
  s.h.fire({{0, kUp}});
  EXPECT_EQ(s.h.modes()[0], 0.0);
}

TEST(SaturationZeroCrossings, DetectionOffBothLimitsInOneStep) {
  Scalar s(-3.0);
  ASSERT_EQ(s.h.modes()[0], -1.0);
  s.h.set_input(0, vec({2.0}));  // from below the lower limit to above the upper one
  EXPECT_FALSE(s.h.fire({{0, kUp}, {1, kUp}}).stop);
  EXPECT_EQ(s.h.modes()[0], 1.0);
  s.h.set_input(0, vec({-4.0}));
  s.h.fire({{0, kDown}, {1, kDown}});
  EXPECT_EQ(s.h.modes()[0], -1.0);
  // Elements apart: only the element whose surfaces crossed changes.
  blocks::Saturation two(vec({-1.0, -1.0}), vec({1.0, 1.0}));
  BlockHarness h(two);
  h.set_input(0, vec({0.0, 0.0}));
  h.initial_modes();
  h.set_input(0, vec({5.0, 0.0}));
  h.fire({{1, kUp}});
  EXPECT_EQ(h.modes().head(2), vec({1.0, 0.0}));
  h.set_input(0, vec({-5.0, 5.0}));
  h.fire({{0, kDown}, {1, kDown}, {3, kUp}});
  EXPECT_EQ(h.modes().head(2), vec({-1.0, 1.0}));
}

TEST(SaturationZeroCrossings, MajorStepsSetTheModeFromTheInputExceptAtACrossing) {
  Scalar s(0.2);
  s.h.set_time(0.5);
  s.h.set_input(0, vec({0.5 - 1e-15}));
  s.h.fire({{1, kUp}});
  s.h.major_step();  // at the crossing: the direction holds
  EXPECT_EQ(s.h.modes()[0], 1.0);
  s.h.set_time(0.6);  // the input jumped (a sample hit): the values decide
  s.h.set_input(0, vec({-2.0}));
  s.h.major_step();
  EXPECT_EQ(s.h.modes()[0], -1.0);
  EXPECT_EQ(s.h.output(0)[0], -1.0);
}

TEST(SaturationZeroCrossings, Registry) {
  auto block = make_block("Saturation", {{"lower", -0.5}, {"upper", 0.5}, {"width", 3}});
  EXPECT_EQ(block->zero_crossing_count(), 6);
  EXPECT_EQ(block->mode_size(), 6);
}

TEST(DeadZone, OutputsByModeSurfacesAndModes) {
  blocks::DeadZone block(vec({-0.5}), vec({1.0}));
  BlockHarness h(block);
  h.set_input(0, vec({1.5}));
  EXPECT_EQ(h.initial_modes()[0], 1.0);
  EXPECT_EQ(h.output(0)[0], 0.5);
  testing::expect_near(h.zero_crossings(), vec({2.0, 0.5}), 1e-15);
  h.set_modes(vec({0.0, 0.0}));  // inside, held
  EXPECT_EQ(h.output(0)[0], 0.0);
  h.set_modes(vec({-1.0, 0.0}));
  EXPECT_EQ(h.output(0)[0], 2.0);  // u - lower_value
  h.set_input(0, vec({0.3}));
  EXPECT_EQ(h.initial_modes()[0], 0.0);
  h.fire({{0, kDown}});
  EXPECT_EQ(h.modes()[0], -1.0);
  h.set_input(0, vec({3.0}));  // detection off: through both ends
  h.fire({{0, kUp}, {1, kUp}});
  EXPECT_EQ(h.modes()[0], 1.0);
  EXPECT_EQ(h.output(0)[0], 2.0);  // u - upper_value
}

TEST(DeadZone, ParametersAndRegistry) {
  auto block = make_block("DeadZone", Json::object());
  BlockHarness h(*block);
  h.set_input(0, vec({-2.0}));
  h.initial_modes();
  EXPECT_EQ(h.output(0)[0], -1.5);  // defaults -0.5, 0.5
  auto wide = make_block("DeadZone", {{"lower_value", {-1.0, -2.0}}, {"upper_value", 1.0}});
  EXPECT_EQ(wide->input_ports()[0].width, 2);
  EXPECT_EQ(wide->zero_crossing_surfaces()[3].name, "upper[1]");
  EXPECT_DIAGRAM_ERROR(make_block("DeadZone", {{"lower_value", 1.0}, {"upper_value", -1.0}}),
                       "test.json: /blocks/0/params: DeadZone: expected lower_value <= "
                       "upper_value, got lower_value[0] = 1 > upper_value[0] = -1");
  EXPECT_DIAGRAM_ERROR(
      make_block("DeadZone", {{"lower_value", {0.0, 0.0}}, {"upper_value", {1.0, 1.0, 1.0}}}),
      "test.json: /blocks/0/params/lower_value: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("DeadZone", Json::object());
}

TEST(Sign, OutputIsTheMode) {
  blocks::Sign block(3);
  ASSERT_EQ(block.zero_crossing_count(), 3);
  EXPECT_EQ(block.zero_crossing_surfaces()[1].name, "u[1]");
  BlockHarness h(block);
  h.set_input(0, vec({-2.0, 0.0, 0.25}));
  EXPECT_EQ(h.initial_modes().head(3), vec({-1.0, 0.0, 1.0}));
  EXPECT_EQ(h.output(0), vec({-1.0, 0.0, 1.0}));
  EXPECT_EQ(h.zero_crossings(), vec({-2.0, 0.0, 0.25}));
  h.set_input(0, vec({1e-16, 0.0, -1e-16}));  // located crossings, on the near side
  h.fire({{0, kUp}, {2, kDown}});
  EXPECT_EQ(h.output(0), vec({1.0, 0.0, -1.0}));
  // Leaving 0 is no crossing (u started on it): the major step takes the sign.
  h.set_time(0.1);
  h.set_input(0, vec({1.0, -0.5, -1.0}));
  h.major_step();
  EXPECT_EQ(h.output(0), vec({1.0, -1.0, -1.0}));
  EXPECT_EQ(blocks::Sign(1).zero_crossing_surfaces()[0].name, "");  // the only surface
}

TEST(Abs, OutputIsModeTimesInput) {
  auto block = make_block("Abs", {{"width", 2}});
  BlockHarness h(*block);
  h.set_input(0, vec({-3.0, 2.0}));
  EXPECT_EQ(h.initial_modes().head(2), vec({-1.0, 1.0}));
  EXPECT_EQ(h.output(0), vec({3.0, 2.0}));
  h.set_input(0, vec({0.5, 2.0}));  // within a step that crossed: the mode holds, y = -u
  EXPECT_EQ(h.output(0), vec({-0.5, 2.0}));
  h.fire({{0, kUp}});
  EXPECT_EQ(h.output(0), vec({0.5, 2.0}));
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Abs", Json::object());
}

TEST(CoulombViscousFriction, OutputsByMode) {
  blocks::CoulombViscousFriction block(vec({1.0, 3.0}), vec({2.0, 0.5}));
  BlockHarness h(block);
  h.set_input(0, vec({-5.0, 0.0}));
  EXPECT_EQ(h.initial_modes().head(2), vec({-1.0, 0.0}));
  // sign(u) (gain |u| + offset): -(2 * 5 + 1) = -11; at exactly 0: 0.
  EXPECT_EQ(h.output(0), vec({-11.0, 0.0}));
  h.set_input(0, vec({-1e-16, 2.0}));
  h.fire({{0, kDown}, {1, kUp}});
  testing::expect_near(h.output(0), vec({-1.0, 4.0}), 1e-15);
  EXPECT_DIAGRAM_ERROR(blocks::CoulombViscousFriction(vec({1.0}), vec({1.0, 2.0})),
                       "offset and gain must have the same length, got 1 and 2");
}

TEST(CoulombViscousFriction, Registry) {
  auto block =
      make_block("CoulombViscousFriction", {{"offset", {1.0, 3.0, 2.0, 0.0}}, {"gain", 2.0}});
  EXPECT_EQ(block->input_ports()[0].width, 4);
  BlockHarness h(*block);
  h.set_input(0, Eigen::VectorXd::Constant(4, -5.0));
  h.initial_modes();
  EXPECT_EQ(h.output(0), vec({-11.0, -13.0, -12.0, -10.0}));  // Simulink's example
  auto defaults = make_block("CoulombViscousFriction", Json::object());
  BlockHarness d(*defaults);
  d.set_input(0, vec({2.0}));
  d.initial_modes();
  EXPECT_EQ(d.output(0)[0], 3.0);  // offset 1, gain 1
  EXPECT_DIAGRAM_ERROR(
      make_block("CoulombViscousFriction", {{"offset", {1.0, 2.0}}, {"gain", {1.0, 2.0, 3.0}}}),
      "test.json: /blocks/0/params/offset: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("CoulombViscousFriction", Json::object());
}

}  // namespace
}  // namespace flotilla::threshold_blocks_test

// Quantizer, whose surfaces move with the mode (the level), through BlockHarness: outputs by
// mode, surfaces, handler transitions (located and with detection off), initial modes,
// major steps, parameter errors and the registry. Whole diagrams:
// switching_simulation_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/quantizer.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::quantizer_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr CrossingDirection kUp = CrossingDirection::kRising;
constexpr CrossingDirection kDown = CrossingDirection::kFalling;

TEST(Quantizer, RoundsHalfAwayFromZero) {
  blocks::Quantizer block(Eigen::VectorXd::Constant(6, 0.5));
  BlockHarness h(block);
  h.set_input(0, vec({0.25, -0.25, 0.74, -0.76, 1.3, 0.0}));
  EXPECT_EQ(h.initial_modes().head(6), vec({1.0, -1.0, 1.0, -2.0, 3.0, 0.0}));
  EXPECT_EQ(h.output(0), vec({0.5, -0.5, 0.5, -1.0, 1.5, 0.0}));
}

TEST(Quantizer, SurfacesAreTheHalfStepsAroundTheLevel) {
  blocks::Quantizer block(vec({0.5}));
  ASSERT_EQ(block.zero_crossing_count(), 2);
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "up");
  EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, kUp);
  EXPECT_EQ(block.zero_crossing_surfaces()[1].name, "down");
  EXPECT_EQ(block.zero_crossing_surfaces()[1].direction, kDown);
  BlockHarness h(block);
  h.set_input(0, vec({0.6}));
  h.initial_modes();  // level 1
  testing::expect_near(h.zero_crossings(), vec({0.6 - 0.75, 0.6 - 0.25}), 1e-15);
  h.set_input(0, vec({0.9}));  // the level holds until a crossing: y = 0.5, not 1
  EXPECT_EQ(h.output(0)[0], 0.5);
  EXPECT_EQ(blocks::Quantizer(vec({1.0, 2.0})).zero_crossing_surfaces()[3].name, "down[1]");
}

TEST(Quantizer, CrossingsMoveTheLevel) {
  blocks::Quantizer block(vec({1.0}));
  BlockHarness h(block);
  h.set_input(0, vec({0.2}));
  h.initial_modes();
  h.set_time(1.0);
  h.set_input(0, vec({0.5 - 1e-16}));  // located, on the near side: round says 0
  h.fire({{0, kUp}});
  EXPECT_EQ(h.modes(), vec({1.0, 1.0}));
  h.major_step();  // at the crossing the direction holds
  EXPECT_EQ(h.modes()[0], 1.0);
  h.set_input(0, vec({-0.5}));  // a tie: -0.5 rounds to -1, but u rose to it from -1
  h.set_modes(vec({-1.0, 1.0}));
  h.fire({{0, kUp}});
  EXPECT_EQ(h.modes()[0], 0.0);
  h.fire({{1, kDown}});  // and falling to it from 0
  EXPECT_EQ(h.modes()[0], -1.0);
  h.set_input(0, vec({3.7}));  // detection off: from -1 past several half-steps
  h.fire({{0, kUp}});
  EXPECT_EQ(h.modes()[0], 4.0);
  EXPECT_EQ(h.output(0)[0], 4.0);
  h.set_time(2.0);  // an input that jumped: the major step takes the level from it
  h.set_input(0, vec({-0.2}));
  h.major_step();
  EXPECT_EQ(h.modes()[0], 0.0);
}

TEST(Quantizer, ParametersAndRegistry) {
  auto block = make_block("Quantizer", {{"width", 2}});
  BlockHarness h(*block);
  h.set_input(0, vec({0.3, -0.8}));
  h.initial_modes();
  EXPECT_EQ(h.output(0), vec({0.5, -1.0}));  // default interval 0.5
  EXPECT_DIAGRAM_ERROR(make_block("Quantizer", {{"quantization_interval", 0.0}}),
                       "quantization_interval must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("Quantizer", {{"quantization_interval", {1.0, -2.0}}}),
                       "quantization_interval must be a positive number, got [1] = -2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Quantizer", Json::object());
}

}  // namespace
}  // namespace flotilla::quantizer_test

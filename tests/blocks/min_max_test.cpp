// MinMax, whose surfaces move with the mode (the index selected), through BlockHarness:
// outputs by mode, surfaces, handler transitions (located and with detection off), initial
// modes, major steps, parameter errors and the registry. Whole diagrams:
// switching_simulation_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "blocks/generic/min_max.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::min_max_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr CrossingDirection kUp = CrossingDirection::kRising;

TEST(MinMax, ElementWiseOverInputs) {
  blocks::MinMax block(blocks::MinMax::Function::kMax, 3, 2);
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  ASSERT_EQ(block.zero_crossing_count(), 4);  // 2 per element
  EXPECT_EQ(block.zero_crossing_surfaces()[0].name, "other1[0]");
  EXPECT_EQ(block.zero_crossing_surfaces()[3].name, "other2[1]");
  EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, kUp);
  BlockHarness h(block);
  h.set_input(0, vec({1.0, 5.0}));
  h.set_input(1, vec({3.0, 5.0}));
  h.set_input(2, vec({2.0, 4.0}));
  EXPECT_EQ(h.initial_modes().head(2), vec({1.0, 0.0}));  // ties: the first
  EXPECT_EQ(h.output(0), vec({3.0, 5.0}));
  // Element 0 selects u2: slots u1, u3 less u2; element 1 selects u1: u2, u3 less u1.
  EXPECT_EQ(h.zero_crossings(), vec({-2.0, -1.0, 0.0, -1.0}));
  h.set_input(2, vec({3.0 + 1e-15, 4.0}));  // u3 overtakes u2 in element 0
  h.fire({{1, kUp}});
  EXPECT_EQ(h.modes().head(2), vec({2.0, 0.0}));
  EXPECT_EQ(h.output(0)[0], 3.0 + 1e-15);
  // Detection off: in element 1, u2 and u3 both past u1; the larger takes over.
  h.set_input(1, vec({3.0, 6.0}));
  h.set_input(2, vec({3.0, 7.0}));
  h.fire({{2, kUp}, {3, kUp}});
  EXPECT_EQ(h.modes()[1], 2.0);
  EXPECT_EQ(h.output(0)[1], 7.0);
}

TEST(MinMax, OverTheElementsOfOneInput) {
  auto block = make_block("MinMax", {{"width", 3}});  // min by default
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 1);
  ASSERT_EQ(block->zero_crossing_count(), 2);
  EXPECT_EQ(block->zero_crossing_surfaces()[1].name, "other2");
  BlockHarness h(*block);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  h.set_input(0, vec({nan, 2.0, -1.0}));
  EXPECT_EQ(h.initial_modes()[0], 2.0);  // NaN passed over
  EXPECT_EQ(h.output(0)[0], -1.0);
  h.set_input(0, vec({0.0, 2.0, 1.0}));
  EXPECT_EQ(h.zero_crossings(), vec({1.0, -1.0}));  // u3 - u1, u3 - u2 (min)
  h.fire({{0, kUp}});                               // u1 fell below u3
  EXPECT_EQ(h.modes()[0], 0.0);
  h.set_time(1.0);
  h.set_input(0, vec({5.0, 2.0, 1.0}));  // jumped: the major step selects from the values
  h.major_step();
  EXPECT_EQ(h.output(0)[0], 1.0);
  EXPECT_EQ(make_block("MinMax", {{"inputs", 2}})->zero_crossing_surfaces()[0].name, "");
  EXPECT_EQ(make_block("MinMax", Json::object())->zero_crossing_count(), 0);
}

TEST(MinMax, ParameterErrors) {
  EXPECT_DIAGRAM_ERROR(make_block("MinMax", {{"function", "mean"}}),
                       "test.json: /blocks/0/params/function: expected \"min\" or \"max\", got "
                       "\"mean\"");
  EXPECT_DIAGRAM_ERROR(make_block("MinMax", {{"inputs", 0}}),
                       "test.json: /blocks/0/params/inputs: expected an integer in [1, 1024], "
                       "got 0");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("MinMax", Json::object());
}

}  // namespace
}  // namespace flotilla::min_max_test

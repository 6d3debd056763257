// Stop: the major step that ends the run where its input is non-zero, and its registry entry.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/stop.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::stop_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

TEST(Stop, StopsAtAMajorStepWhereAnyElementIsNonZero) {
  blocks::Stop block(3);
  EXPECT_TRUE(block.output_ports().empty());
  EXPECT_TRUE(block.has_major_steps());
  EXPECT_EQ(block.zero_crossing_count(), 0);
  BlockHarness h(block);
  h.set_input("u", vec({0.0, 0.0, 0.0}));
  EXPECT_FALSE(h.major_step().stop);
  h.set_input("u", vec({0.0, -0.5, 1.0}));
  const auto outcome = h.major_step();
  EXPECT_TRUE(outcome.stop);
  EXPECT_EQ(outcome.reason, "its input is non-zero (u[1] = -0.5)");
  h.set_input("u", vec({0.0, 0.0, NAN}));
  EXPECT_EQ(h.major_step().reason, "its input is non-zero (u[2] = nan)");
}

TEST(Stop, Registry) {
  auto block = make_block("Stop", Json::object());
  ASSERT_EQ(block->input_ports().size(), 1u);
  EXPECT_EQ(block->input_ports()[0].width, 1);
  BlockHarness h(*block);
  h.set_input("u", vec({1.0}));
  EXPECT_EQ(h.major_step().reason, "its input is non-zero (u = 1)");
  EXPECT_EQ(make_block("Stop", {{"width", 4}})->input_ports()[0].width, 4);
  EXPECT_DIAGRAM_ERROR(make_block("Stop", {{"width", 0}}),
                       "test.json: /blocks/0/params/width: expected a width >= 1");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Stop", Json({{"width", 1}}));
}

}  // namespace
}  // namespace flotilla::stop_test

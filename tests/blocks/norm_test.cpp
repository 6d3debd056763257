// The Norm block: y = ||u||_2.
#include <gtest/gtest.h>

#include "blocks/generic/norm.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::norm_test {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(Norm, EuclideanNorm) {
  blocks::Norm block(4);
  EXPECT_EQ(block.input_ports()[0].name, "u");
  EXPECT_EQ(block.output_ports()[0].name, "y");
  EXPECT_EQ(block.input_ports()[0].width, 4);
  EXPECT_EQ(block.output_ports()[0].width, 1);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector4d(2.0, -4.0, 4.0, -5.0));  // sqrt(4 + 16 + 16 + 25) = sqrt(61)
  EXPECT_NEAR(h.output(0)[0], std::sqrt(61.0), 1e-15);
  h.set_input(0, Eigen::Vector4d(0.0, 3.0, 0.0, -4.0));
  EXPECT_EQ(h.output(0)[0], 5.0);
  EXPECT_DIAGRAM_ERROR(blocks::Norm n(0), "width must be >= 1, got 0");
}

TEST(Norm, Registry) {
  auto block = make_block("Norm", {{"width", 3}});
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 1);
  BlockHarness h(*block);
  h.set_input(0, Eigen::Vector3d(-1.0, 2.0, -2.0));
  EXPECT_EQ(h.output(0)[0], 3.0);
  auto scalar = make_block("Norm", Json::object());
  EXPECT_EQ(scalar->input_ports()[0].width, 1);
  BlockHarness hs(*scalar);
  hs.set_input(0, Eigen::VectorXd::Constant(1, -2.5));
  EXPECT_EQ(hs.output(0)[0], 2.5);
  EXPECT_DIAGRAM_ERROR(make_block("Norm", {{"width", 0}}),
                       "test.json: /blocks/0/params/width: expected a width >= 1, got 0");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Norm", Json::object());
}

}  // namespace
}  // namespace flotilla::norm_test

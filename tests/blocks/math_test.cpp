// Math blocks: Gain, Sum, Product, Mux, Demux, Selector, Saturation.
#include <gtest/gtest.h>

#include <limits>
#include <utility>

#include "blocks/generic/demux.hpp"
#include "blocks/generic/gain.hpp"
#include "blocks/generic/mux.hpp"
#include "blocks/generic/product.hpp"
#include "blocks/generic/saturation.hpp"
#include "blocks/generic/selector.hpp"
#include "blocks/generic/sum.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::math_test {
namespace {

using testing::BlockHarness;
using testing::make_block;

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Gain, MatrixGain) {
  Eigen::MatrixXd K(2, 3);
  K << 1.0, 2.0, -1.0, 0.5, -3.0, 4.0;
  blocks::Gain block(std::move(K));
  EXPECT_EQ(block.input_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector3d(0.3, -1.2, 2.0));
  const Eigen::VectorXd y = h.output(0);
  // [0.3 - 2.4 - 2.0, 0.15 + 3.6 + 8.0]
  EXPECT_NEAR(y[0], -4.1, 1e-14);
  EXPECT_NEAR(y[1], 11.75, 1e-14);
}

TEST(Gain, ScalarGain) {
  blocks::Gain block(2.5, 3);
  EXPECT_EQ(block.input_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector3d(1.0, -0.4, 8.0));
  EXPECT_EQ(h.output(0), Eigen::Vector3d(2.5, -1.0, 20.0));
}

TEST(Gain, Registry) {
  auto matrix = make_block("Gain", {{"gain", {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}}}});
  EXPECT_EQ(matrix->input_ports()[0].width, 3);
  EXPECT_EQ(matrix->output_ports()[0].width, 2);
  BlockHarness h(*matrix);
  h.set_input(0, Eigen::Vector3d(1.0, -1.0, 2.0));
  EXPECT_EQ(h.output(0), Eigen::Vector2d(5.0, 11.0));

  auto scalar = make_block("Gain", {{"gain", -2.0}, {"width", 4}});
  EXPECT_EQ(scalar->input_ports()[0].width, 4);
  EXPECT_EQ(scalar->output_ports()[0].width, 4);

  EXPECT_DIAGRAM_ERROR(make_block("Gain", {{"gain", {{1.0}}}, {"width", 2}}),
                       "test.json: /blocks/0/params/width: only allowed when the gain is a number");
  EXPECT_DIAGRAM_ERROR(make_block("Gain", {{"gain", {{1.0, 2.0}, {3.0}}}}),
                       "test.json: /blocks/0/params/gain/1: expected a row of 2 numbers");
  EXPECT_DIAGRAM_ERROR(make_block("Gain", Json::object()), "missing parameter 'gain'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Gain", Json({{"gain", 1.0}}));
}

TEST(Sum, SignedSum) {
  blocks::Sum block("+-+", 2);
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.input_ports()[0].name, "u1");
  EXPECT_EQ(block.input_ports()[1].name, "u2");
  EXPECT_EQ(block.input_ports()[2].name, "u3");
  for (const auto& p : block.input_ports()) EXPECT_EQ(p.width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector2d(1.0, 2.0));
  h.set_input(1, Eigen::Vector2d(0.5, -3.0));
  h.set_input(2, Eigen::Vector2d(4.0, 0.25));
  EXPECT_EQ(h.output(0), Eigen::Vector2d(4.5, 5.25));
}

TEST(Sum, LeadingMinus) {
  blocks::Sum block("-", 1);
  BlockHarness h(block);
  h.set_input(0, Eigen::VectorXd::Constant(1, 3.5));
  EXPECT_EQ(h.output(0)[0], -3.5);
}

// Twenty inputs (more signs than the string holds inline): u_i = i, signs alternating from
// '+', so y = 1 - 2 + 3 - ... - 20 = -10.
TEST(Sum, ManyInputs) {
  std::string signs;
  for (int i = 0; i < 20; ++i) signs += i % 2 == 0 ? '+' : '-';
  blocks::Sum block(signs, 1);
  ASSERT_EQ(block.input_ports().size(), 20u);
  BlockHarness h(block);
  for (int i = 0; i < 20; ++i) h.set_input(i, Eigen::VectorXd::Constant(1, i + 1.0));
  EXPECT_EQ(h.output(0)[0], -10.0);
}

TEST(Sum, RejectsBadSigns) {
  EXPECT_DIAGRAM_ERROR(blocks::Sum s("", 1), "signs must have one '+' or '-' per input");
  EXPECT_DIAGRAM_ERROR(blocks::Sum s("+*", 1),
                       "signs must contain only '+' and '-', one per input, got \"+*\"");
  EXPECT_DIAGRAM_ERROR(blocks::Sum s("++", 0), "input port 'u1' must have width >= 1");
}

TEST(Sum, Registry) {
  auto block = make_block("Sum", {{"signs", "+--"}, {"width", 3}});
  ASSERT_EQ(block->input_ports().size(), 3u);
  EXPECT_EQ(block->input_ports()[2].name, "u3");
  EXPECT_EQ(block->input_ports()[2].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  auto defaults = make_block("Sum", Json::object());  // "++", width 1
  EXPECT_EQ(defaults->input_ports().size(), 2u);
  EXPECT_EQ(defaults->input_ports()[0].width, 1);
  EXPECT_DIAGRAM_ERROR(make_block("Sum", {{"signs", "+ -"}}),
                       "test.json: /blocks/0/params: Sum: signs must contain only");
  EXPECT_DIAGRAM_ERROR(make_block("Sum", {{"signs", 2}}),
                       "test.json: /blocks/0/params/signs: expected a string, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("Sum", {{"width", 1.5}}),
                       "test.json: /blocks/0/params/width: expected an integer, got 1.5");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Sum", Json({{"signs", "+-"}}));
}

TEST(Product, ElementWiseProduct) {
  blocks::Product block(3, 2);
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.input_ports()[2].name, "u3");
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector2d(2.0, -1.0));
  h.set_input(1, Eigen::Vector2d(0.5, 3.0));
  h.set_input(2, Eigen::Vector2d(-4.0, 0.25));
  EXPECT_EQ(h.output(0), Eigen::Vector2d(-4.0, -0.75));
}

TEST(Product, RejectsNoInputs) {
  EXPECT_DIAGRAM_ERROR(blocks::Product p(0, 1), "the number of inputs must be >= 1, got 0");
}

TEST(Product, Registry) {
  auto defaults = make_block("Product", Json::object());
  EXPECT_EQ(defaults->input_ports().size(), 2u);
  EXPECT_EQ(defaults->output_ports()[0].width, 1);
  auto block = make_block("Product", {{"inputs", 4}, {"width", 3}});
  EXPECT_EQ(block->input_ports().size(), 4u);
  EXPECT_EQ(block->input_ports()[3].width, 3);
  EXPECT_DIAGRAM_ERROR(
      make_block("Product", {{"inputs", 0}}),
      "test.json: /blocks/0/params/inputs: expected an integer in [1, 1024], got 0");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Product", Json::object());
}

TEST(Mux, Concatenates) {
  blocks::Mux block({2, 1, 3});
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.input_ports()[1].width, 1);
  EXPECT_EQ(block.input_ports()[2].width, 3);
  EXPECT_EQ(block.input_ports()[1].name, "u2");
  EXPECT_EQ(block.output_ports()[0].width, 6);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector2d(1.0, 2.0));
  h.set_input(1, Eigen::VectorXd::Constant(1, -3.0));
  h.set_input(2, Eigen::Vector3d(4.0, 5.0, 6.5));
  Eigen::VectorXd expected(6);
  expected << 1.0, 2.0, -3.0, 4.0, 5.0, 6.5;
  EXPECT_EQ(h.output(0), expected);
}

TEST(Mux, RejectsBadWidths) {
  EXPECT_DIAGRAM_ERROR(blocks::Mux m(std::vector<int>{}), "widths must list at least one");
  EXPECT_DIAGRAM_ERROR(blocks::Mux m({2, 0}), "input port 'u2' must have width >= 1");
}

TEST(Mux, Registry) {
  auto block = make_block("Mux", {{"widths", {3, 1}}});
  ASSERT_EQ(block->input_ports().size(), 2u);
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->input_ports()[1].width, 1);
  EXPECT_EQ(block->output_ports()[0].width, 4);
  EXPECT_DIAGRAM_ERROR(make_block("Mux", {{"widths", {2, 0}}}),
                       "test.json: /blocks/0/params/widths/1: expected an integer >= 1, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("Mux", {{"widths", {2, 1.5}}}),
                       "test.json: /blocks/0/params/widths/1: expected an integer >= 1, got 1.5");
  EXPECT_DIAGRAM_ERROR(make_block("Mux", {{"widths", Json::array()}}),
                       "test.json: /blocks/0/params/widths: expected a non-empty array");
  EXPECT_DIAGRAM_ERROR(make_block("Mux", Json::object()), "missing parameter 'widths'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Mux", Json({{"widths", {1, 1}}}));
}

TEST(Demux, Splits) {
  blocks::Demux block({1, 3});
  EXPECT_EQ(block.input_ports()[0].width, 4);
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_ports()[0].name, "y1");
  EXPECT_EQ(block.output_ports()[1].name, "y2");
  EXPECT_EQ(block.output_ports()[0].width, 1);
  EXPECT_EQ(block.output_ports()[1].width, 3);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[1]));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector4d(9.0, 8.0, -7.0, 6.0));
  EXPECT_EQ(h.output(0), Eigen::VectorXd::Constant(1, 9.0));
  EXPECT_EQ(h.output(1), Eigen::Vector3d(8.0, -7.0, 6.0));
}

TEST(Demux, RejectsBadWidths) {
  EXPECT_DIAGRAM_ERROR(blocks::Demux d(std::vector<int>{}), "widths must list at least one");
  EXPECT_DIAGRAM_ERROR(blocks::Demux d({3, -1}), "every output width must be >= 1, got -1");
}

TEST(Demux, Registry) {
  auto block = make_block("Demux", {{"widths", {2, 2, 1}}});
  EXPECT_EQ(block->input_ports()[0].width, 5);
  ASSERT_EQ(block->output_ports().size(), 3u);
  EXPECT_EQ(block->output_ports()[2].name, "y3");
  EXPECT_EQ(block->output_ports()[2].width, 1);
  EXPECT_DIAGRAM_ERROR(make_block("Demux", {{"widths", {2, "x"}}}),
                       "test.json: /blocks/0/params/widths/1: expected an integer >= 1, got \"x\"");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Demux", Json({{"widths", {1, 1}}}));
}

TEST(Selector, PicksIndices) {
  blocks::Selector block({2, 0, 2}, 3);
  EXPECT_EQ(block.input_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector3d(10.0, 20.0, -30.0));
  EXPECT_EQ(h.output(0), Eigen::Vector3d(-30.0, 10.0, -30.0));
}

TEST(Selector, RejectsOutOfRangeIndices) {
  EXPECT_DIAGRAM_ERROR(blocks::Selector s({0, 3}, 3),
                       "index 3 is out of range for u of width 3 (indices are 0-based, "
                       "in [0, 2])");
  EXPECT_DIAGRAM_ERROR(blocks::Selector s({-1}, 3), "index -1 is out of range");
  EXPECT_DIAGRAM_ERROR(blocks::Selector s({}, 3), "indices must list at least one");
}

TEST(Selector, Registry) {
  auto block = make_block("Selector", {{"indices", {4, 1}}, {"width", 6}});
  EXPECT_EQ(block->input_ports()[0].width, 6);
  EXPECT_EQ(block->output_ports()[0].width, 2);
  BlockHarness h(*block);
  Eigen::VectorXd u(6);
  u << 0.5, 1.5, 2.5, 3.5, 4.5, 5.5;
  h.set_input(0, u);
  EXPECT_EQ(h.output(0), Eigen::Vector2d(4.5, 1.5));
  auto single = make_block("Selector", {{"indices", 2}, {"width", 3}});
  EXPECT_EQ(single->output_ports()[0].width, 1);
  EXPECT_DIAGRAM_ERROR(make_block("Selector", {{"indices", {0}}}), "missing parameter 'width'");
  EXPECT_DIAGRAM_ERROR(make_block("Selector", {{"indices", {0, -1}}, {"width", 2}}),
                       "test.json: /blocks/0/params/indices/1: expected an integer >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(make_block("Selector", {{"indices", {0, 2}}, {"width", 2}}),
                       "test.json: /blocks/0/params: Selector: index 2 is out of range");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Selector", Json({{"indices", {0}}, {"width", 1}}));
}

TEST(Saturation, Clamps) {
  blocks::Saturation block(Eigen::Vector3d(-1.0, 0.0, -kInf), Eigen::Vector3d(1.0, 2.0, 0.5));
  EXPECT_EQ(block.input_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  // The output follows the modes (threshold_blocks_test.cpp): set them from the input.
  h.set_input(0, Eigen::Vector3d(-3.0, 1.5, 0.7));
  h.initial_modes();
  EXPECT_EQ(h.output(0), Eigen::Vector3d(-1.0, 1.5, 0.5));
  h.set_input(0, Eigen::Vector3d(0.25, -0.1, -1e300));
  h.initial_modes();
  EXPECT_EQ(h.output(0), Eigen::Vector3d(0.25, 0.0, -1e300));
}

TEST(Saturation, RejectsBadBounds) {
  EXPECT_DIAGRAM_ERROR(blocks::Saturation s(Eigen::Vector2d(0.0, 3.0), Eigen::Vector2d(1.0, 2.0)),
                       "expected lower <= upper, got lower[1] = 3 > upper[1] = 2");
  EXPECT_DIAGRAM_ERROR(
      blocks::Saturation s(Eigen::Vector2d(0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 1.0)),
      "lower and upper must have the same length, got 2 and 3");
}

TEST(Saturation, Registry) {
  auto block = make_block("Saturation", {{"upper", 2.0}, {"width", 2}});
  EXPECT_EQ(block->input_ports()[0].width, 2);
  BlockHarness h(*block);
  h.set_input(0, Eigen::Vector2d(-100.0, 5.0));
  h.initial_modes();
  EXPECT_EQ(h.output(0), Eigen::Vector2d(-100.0, 2.0));  // no lower bound

  auto vector = make_block("Saturation", {{"lower", {-1.0, -2.0, -3.0}}, {"upper", 1.0}});
  EXPECT_EQ(vector->input_ports()[0].width, 3);
  BlockHarness hv(*vector);
  hv.set_input(0, Eigen::Vector3d(-5.0, -5.0, 5.0));
  hv.initial_modes();
  EXPECT_EQ(hv.output(0), Eigen::Vector3d(-1.0, -2.0, 1.0));

  EXPECT_DIAGRAM_ERROR(make_block("Saturation", {{"lower", 1.0}, {"upper", -1.0}}),
                       "test.json: /blocks/0/params: Saturation: expected lower <= "
                       "upper");
  EXPECT_DIAGRAM_ERROR(
      make_block("Saturation", {{"lower", {0.0, 0.0}}, {"upper", {1.0, 1.0, 1.0}}}),
      "test.json: /blocks/0/params/lower: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Saturation", Json({{"lower", 0.0}}));
}

}  // namespace
}  // namespace flotilla::math_test

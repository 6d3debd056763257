// Continuous blocks: Integrator, StateSpace, FirstOrderFilter, Quadrature.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/first_order_filter.hpp"
#include "blocks/generic/integrator.hpp"
#include "blocks/generic/quadrature.hpp"
#include "blocks/generic/state_space.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::continuous_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::nan_vector;

TEST(Integrator, StateIsOutputInputIsDerivative) {
  blocks::Integrator block(Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 2);
  BlockHarness h(block);
  const auto [x0, xd0] = h.initial_conditions();
  EXPECT_EQ(x0, Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(xd0.size(), 0);
  h.set_state(Eigen::Vector2d(0.3, 0.4));
  h.set_input(0, nan_vector(2));  // no feedthrough: y must not read u
  EXPECT_EQ(h.output(0), Eigen::Vector2d(0.3, 0.4));
  h.set_input(0, Eigen::Vector2d(5.0, -6.0));
  EXPECT_EQ(h.derivatives(), Eigen::Vector2d(5.0, -6.0));
}

TEST(Integrator, Registry) {
  auto block = make_block("Integrator", {{"initial_condition", {1.0, 2.0, 3.0}}});
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->continuous_state_size(), 3);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d(1.0, 2.0, 3.0));

  auto zeros = make_block("Integrator", {{"width", 2}});
  BlockHarness hz(*zeros);
  EXPECT_EQ(hz.initial_conditions().first, Eigen::Vector2d::Zero().eval());

  auto repeated = make_block("Integrator", {{"initial_condition", 0.5}, {"width", 2}});
  BlockHarness hr(*repeated);
  EXPECT_EQ(hr.initial_conditions().first, Eigen::Vector2d(0.5, 0.5));

  EXPECT_DIAGRAM_ERROR(make_block("Integrator", {{"initial_condition", {1.0, 2.0}}, {"width", 3}}),
                       "test.json: /blocks/0/params/initial_condition: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("Integrator", {{"width", 0}}),
                       "test.json: /blocks/0/params/width: expected a width >= 1, got 0");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Integrator", Json::object());
}

// A 2-state, 2-input, 1-output system used below.
struct Plant {
  Eigen::Matrix2d A;
  Eigen::Matrix2d B;
  Eigen::RowVector2d C;
  Plant() {
    A << 0.0, 1.0, -2.0, -0.5;
    B << 1.0, 0.0, 0.5, 2.0;
    C << 1.0, 0.3;
  }
};

TEST(StateSpace, DerivativesAndOutputsWithoutFeedthrough) {
  const Plant p;
  blocks::StateSpace block(p.A, p.B, p.C, Eigen::RowVector2d::Zero(), Eigen::Vector2d(0.5, -1.0));
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 1);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));  // D = 0
  EXPECT_EQ(block.continuous_state_size(), 2);
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector2d(0.5, -1.0));

  h.set_state(Eigen::Vector2d(1.5, -0.25));
  h.set_input(0, nan_vector(2));
  EXPECT_NEAR(h.output(0)[0], 1.5 - 0.075, 1e-15);  // C x; u is not read

  h.set_input(0, Eigen::Vector2d(0.4, -1.0));
  const Eigen::VectorXd xdot = h.derivatives();
  // A x = [-0.25, -3 + 0.125], B u = [0.4, 0.2 - 2]
  EXPECT_NEAR(xdot[0], -0.25 + 0.4, 1e-15);
  EXPECT_NEAR(xdot[1], -2.875 - 1.8, 1e-15);
}

TEST(StateSpace, OutputsWithFeedthrough) {
  const Plant p;
  const Eigen::RowVector2d D(0.0, -1.5);
  blocks::StateSpace block(p.A, p.B, p.C, D);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector2d::Zero().eval());
  h.set_state(Eigen::Vector2d(1.5, -0.25));
  h.set_input(0, Eigen::Vector2d(0.4, -1.0));
  EXPECT_NEAR(h.output(0)[0], 1.425 + 1.5, 1e-15);  // C x + D u
}

TEST(StateSpace, RejectsInconsistentShapes) {
  const Plant p;
  const Eigen::RowVector2d D = Eigen::RowVector2d::Zero();
  EXPECT_DIAGRAM_ERROR(blocks::StateSpace s(Eigen::MatrixXd::Zero(2, 3), p.B, p.C, D),
                       "A must be square (n x n), got 2x3");
  EXPECT_DIAGRAM_ERROR(blocks::StateSpace s(p.A, Eigen::MatrixXd::Zero(3, 2), p.C, D),
                       "B must have as many rows as A (2), got 3x2");
  EXPECT_DIAGRAM_ERROR(blocks::StateSpace s(p.A, p.B, Eigen::MatrixXd::Zero(1, 3), D),
                       "C must have as many columns as A (2), got 1x3");
  EXPECT_DIAGRAM_ERROR(blocks::StateSpace s(p.A, p.B, p.C, Eigen::MatrixXd::Zero(1, 1)),
                       "D must be 1x2 (rows of C x columns of B), got 1x1");
  EXPECT_DIAGRAM_ERROR(blocks::StateSpace s(p.A, p.B, p.C, D, Eigen::Vector3d::Zero()),
                       "initial_condition must have 2 entries (the rows of A), got 3");
}

TEST(StateSpace, Registry) {
  const Json params = {{"A", {{0.0, 1.0}, {-2.0, -0.5}}},
                       {"B", {{0.0}, {1.0}}},
                       {"C", {{1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}}},
                       {"D", {{0.0}, {0.0}, {0.0}}},
                       {"initial_condition", {1.0, 2.0}}};
  auto block = make_block("StateSpace", params);
  EXPECT_EQ(block->input_ports()[0].name, "u");
  EXPECT_EQ(block->input_ports()[0].width, 1);
  EXPECT_EQ(block->output_ports()[0].name, "y");
  EXPECT_EQ(block->output_ports()[0].width, 3);
  EXPECT_FALSE(testing::has_feedthrough(block->output_ports()[0]));
  EXPECT_EQ(block->continuous_state_size(), 2);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector2d(1.0, 2.0));
  h.set_state(Eigen::Vector2d(1.0, 2.0));
  h.set_input(0, Eigen::VectorXd::Constant(1, 3.0));
  EXPECT_EQ(h.derivatives(), Eigen::Vector2d(2.0, -2.0 - 1.0 + 3.0));
  EXPECT_EQ(h.output(0), Eigen::Vector3d(1.0, 2.0, 3.0));

  auto scalar = make_block("StateSpace", {{"A", -1.0}, {"B", 1.0}, {"C", 2.0}, {"D", 0.5}});
  EXPECT_TRUE(testing::has_feedthrough(scalar->output_ports()[0]));

  Json wrong = params;
  wrong["D"] = {{0.0, 0.0}};
  EXPECT_DIAGRAM_ERROR(make_block("StateSpace", wrong),
                       "test.json: /blocks/0/params: StateSpace: D must be 3x1");
  Json short_ic = params;
  short_ic["initial_condition"] = {1.0, 2.0, 3.0};
  EXPECT_DIAGRAM_ERROR(make_block("StateSpace", short_ic),
                       "test.json: /blocks/0/params/initial_condition: expected 2 numbers, got 3");
  Json missing = params;
  missing.erase("D");
  EXPECT_DIAGRAM_ERROR(make_block("StateSpace", missing), "missing parameter 'D'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("StateSpace", params);
}

TEST(FirstOrderFilter, MatchesItsEquation) {
  blocks::FirstOrderFilter block(0.4, Eigen::Vector2d(1.0, -1.0));
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_FALSE(block.initial_state_from_inputs());
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector2d(1.0, -1.0));
  h.set_state(Eigen::Vector2d(2.0, 1.0));
  h.set_input(0, nan_vector(2));
  EXPECT_EQ(h.output(0), Eigen::Vector2d(2.0, 1.0));
  h.set_input(0, Eigen::Vector2d(3.0, 0.5));
  const Eigen::VectorXd xdot = h.derivatives();  // (u - x) / T
  EXPECT_NEAR(xdot[0], 2.5, 1e-14);
  EXPECT_NEAR(xdot[1], -1.25, 1e-14);
}

TEST(FirstOrderFilter, StartsAtItsInput) {
  blocks::FirstOrderFilter block(0.02, 3, true);
  EXPECT_TRUE(block.initial_state_from_inputs());
  EXPECT_EQ(block.continuous_state_size(), 3);
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector3d(0.7, -1.1, 2.3));
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d(0.7, -1.1, 2.3));

  blocks::FirstOrderFilter at_zero(0.02, 3, false);
  EXPECT_FALSE(at_zero.initial_state_from_inputs());
  BlockHarness hz(at_zero);
  hz.set_input(0, Eigen::Vector3d(0.7, -1.1, 2.3));
  EXPECT_EQ(hz.initial_conditions().first, Eigen::Vector3d::Zero().eval());
}

TEST(FirstOrderFilter, RejectsBadTimeConstants) {
  EXPECT_DIAGRAM_ERROR(blocks::FirstOrderFilter f(0.0, Eigen::Vector2d::Zero()),
                       "time_constant must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::FirstOrderFilter f(-1.0, 2, true),
                       "time_constant must be a positive number, got -1");
  EXPECT_DIAGRAM_ERROR(blocks::FirstOrderFilter f(1.0, 0, false), "width must be >= 1, got 0");
}

TEST(FirstOrderFilter, Registry) {
  auto block =
      make_block("FirstOrderFilter", {{"time_constant", 0.5}, {"initial_condition", {1.0, 2.0}}});
  EXPECT_EQ(block->input_ports()[0].width, 2);
  EXPECT_FALSE(block->initial_state_from_inputs());
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector2d(1.0, 2.0));
  h.set_state(Eigen::Vector2d(1.0, 2.0));
  h.set_input(0, Eigen::Vector2d(2.0, 0.0));
  EXPECT_EQ(h.derivatives(), Eigen::Vector2d(2.0, -4.0));

  auto starting = make_block("FirstOrderFilter",
                             {{"time_constant", 0.02}, {"width", 3}, {"start_at_input", true}});
  EXPECT_TRUE(starting->initial_state_from_inputs());
  EXPECT_EQ(starting->input_ports()[0].width, 3);

  auto defaults = make_block("FirstOrderFilter", {{"time_constant", 1.0}});
  EXPECT_EQ(defaults->input_ports()[0].width, 1);
  EXPECT_FALSE(defaults->initial_state_from_inputs());

  EXPECT_DIAGRAM_ERROR(
      make_block("FirstOrderFilter",
                 {{"time_constant", 1.0}, {"initial_condition", 1.0}, {"start_at_input", true}}),
      "test.json: /blocks/0/params/initial_condition: not allowed with "
      "start_at_input: true");
  EXPECT_DIAGRAM_ERROR(make_block("FirstOrderFilter", {{"time_constant", -0.5}}),
                       "test.json: /blocks/0/params: FirstOrderFilter: time_constant must be a "
                       "positive number");
  EXPECT_DIAGRAM_ERROR(
      make_block("FirstOrderFilter", {{"time_constant", 1.0}, {"start_at_input", 1}}),
      "test.json: /blocks/0/params/start_at_input: expected true or false, got 1");
  EXPECT_DIAGRAM_ERROR(make_block("FirstOrderFilter", {{"width", 2}}),
                       "missing parameter 'time_constant'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("FirstOrderFilter", Json({{"time_constant", 1.0}}));
}

TEST(Quadrature, IntegratesTheSquaredNorm) {
  blocks::Quadrature block(3);
  EXPECT_EQ(block.input_ports()[0].width, 3);
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_ports()[0].name, "integral");
  EXPECT_EQ(block.output_ports()[1].name, "norm");
  EXPECT_EQ(block.output_ports()[0].width, 1);
  EXPECT_EQ(block.output_ports()[1].width, 1);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[1]));
  EXPECT_EQ(block.continuous_state_size(), 1);
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::VectorXd::Zero(1));
  h.set_state(Eigen::VectorXd::Constant(1, 2.25));
  h.set_input(0, nan_vector(3));
  EXPECT_EQ(h.output(0)[0], 2.25);
  EXPECT_EQ(h.output(1)[0], 1.5);
  h.set_input(0, Eigen::Vector3d(1.0, -2.0, 0.5));
  EXPECT_EQ(h.derivatives()[0], 5.25);
  // A tiny negative excursion of the integrated state does not make the norm NaN.
  h.set_state(Eigen::VectorXd::Constant(1, -1e-18));
  EXPECT_EQ(h.output(1)[0], 0.0);
}

TEST(Quadrature, Registry) {
  auto block = make_block("Quadrature", {{"width", 6}});
  EXPECT_EQ(block->input_ports()[0].width, 6);
  EXPECT_EQ(block->output_index("integral"), 0);
  EXPECT_EQ(block->output_index("norm"), 1);
  auto defaults = make_block("Quadrature", Json::object());
  EXPECT_EQ(defaults->input_ports()[0].width, 1);
  EXPECT_DIAGRAM_ERROR(make_block("Quadrature", {{"width", -2}}),
                       "test.json: /blocks/0/params/width: expected a width >= 1, got -2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Quadrature", Json::object());
}

}  // namespace
}  // namespace flotilla::continuous_test

// Discrete blocks: ZeroOrderHold, UnitDelay, DiscreteStateSpace.
//
// The tests drive a block as the simulator does: at each sample hit t_k, outputs()
// and then update(), whose result becomes the discrete state at the next hit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocks/generic/discrete_state_space.hpp"
#include "blocks/generic/unit_delay.hpp"
#include "blocks/generic/zero_order_hold.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::discrete_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::nan_vector;

Eigen::VectorXd signal(double t) {
  return Eigen::Vector2d(std::sin(t) + 2.0, 3.0 * t - 1.0);
}

TEST(ZeroOrderHold, OutputsTheInputAtEachHit) {
  const SampleTime st{0.25, 0.1};
  blocks::ZeroOrderHold block(st, 2);
  ASSERT_TRUE(block.is_discrete());
  EXPECT_EQ(*block.sample_time(), st);
  EXPECT_EQ(block.discrete_state_size(), 0);
  EXPECT_EQ(block.continuous_state_size(), 0);
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  for (int k = 0; k < 5; ++k) {
    const double t = st.hit(k);
    h.set_time(t);
    h.set_input(0, signal(t));
    EXPECT_EQ(h.output(0), signal(t)) << "y(t_k) = u(t_k) at hit k = " << k;
    EXPECT_EQ(h.update().size(), 0);
  }
}

TEST(ZeroOrderHold, RejectsBadSampleTimes) {
  EXPECT_DIAGRAM_ERROR(blocks::ZeroOrderHold z(SampleTime{0.0, 0.0}, 1),
                       "sample period must be positive");
  EXPECT_DIAGRAM_ERROR(blocks::ZeroOrderHold z(SampleTime{0.1, 0.2}, 1),
                       "sample offset must be in [0, period)");
  EXPECT_DIAGRAM_ERROR(blocks::ZeroOrderHold z(SampleTime{0.1, 0.0}, 0),
                       "input port 'u' must have width >= 1");
}

TEST(ZeroOrderHold, Registry) {
  auto block = make_block("ZeroOrderHold", {{"sample_time", {0.5, 0.1}}, {"width", 3}});
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  ASSERT_TRUE(block->is_discrete());
  EXPECT_EQ(block->sample_time()->period, 0.5);
  EXPECT_EQ(block->sample_time()->offset, 0.1);
  auto scalar = make_block("ZeroOrderHold", {{"sample_time", 0.01}});
  EXPECT_EQ(scalar->input_ports()[0].width, 1);
  EXPECT_EQ(scalar->sample_time()->offset, 0.0);
  EXPECT_DIAGRAM_ERROR(make_block("ZeroOrderHold", Json::object()),
                       "missing parameter 'sample_time'");
  EXPECT_DIAGRAM_ERROR(
      make_block("ZeroOrderHold", {{"sample_time", -0.1}}),
      "test.json: /blocks/0/params/sample_time: the sample period must be positive");
  EXPECT_DIAGRAM_ERROR(make_block("ZeroOrderHold", {{"sample_time", {0.1, 0.1}}}),
                       "test.json: /blocks/0/params/sample_time: the sample offset must satisfy");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("ZeroOrderHold", Json({{"sample_time", 0.1}}));
}

TEST(UnitDelay, DelaysByOneSample) {
  const SampleTime st{0.2, 0.0};
  blocks::UnitDelay block(st, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(*block.sample_time(), st);
  EXPECT_EQ(block.discrete_state_size(), 2);
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  const auto [x0, xd0] = h.initial_conditions();
  EXPECT_EQ(x0.size(), 0);
  EXPECT_EQ(xd0, Eigen::Vector2d(1.0, 2.0));
  Eigen::VectorXd xd = xd0;
  for (int k = 0; k < 6; ++k) {
    const double t = st.hit(k);
    h.set_time(t);
    h.set_discrete_state(xd);
    h.set_input(0, nan_vector(2));  // no feedthrough: y(t_k) must not read u(t_k)
    const Eigen::VectorXd y = h.output(0);
    if (k == 0)
      EXPECT_EQ(y, Eigen::Vector2d(1.0, 2.0));
    else
      EXPECT_EQ(y, signal(st.hit(k - 1))) << "y(t_k) = u(t_{k-1}) at k = " << k;
    h.set_input(0, signal(t));
    xd = h.update();
    EXPECT_EQ(xd, signal(t));
  }
}

TEST(UnitDelay, Registry) {
  auto block =
      make_block("UnitDelay", {{"sample_time", 0.1}, {"initial_condition", {4.0, 5.0, 6.0}}});
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->discrete_state_size(), 3);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().second, Eigen::Vector3d(4.0, 5.0, 6.0));
  auto zeros = make_block("UnitDelay", {{"sample_time", 0.1}, {"width", 2}});
  BlockHarness hz(*zeros);
  EXPECT_EQ(hz.initial_conditions().second, Eigen::Vector2d::Zero().eval());
  auto repeated =
      make_block("UnitDelay", {{"sample_time", 0.1}, {"initial_condition", -1.0}, {"width", 2}});
  BlockHarness hr(*repeated);
  EXPECT_EQ(hr.initial_conditions().second, Eigen::Vector2d(-1.0, -1.0));
  EXPECT_DIAGRAM_ERROR(make_block("UnitDelay", {{"width", 2}}), "missing parameter 'sample_time'");
  EXPECT_DIAGRAM_ERROR(
      make_block("UnitDelay",
                 {{"sample_time", 0.1}, {"initial_condition", {1.0, 2.0}}, {"width", 3}}),
      "test.json: /blocks/0/params/initial_condition: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("UnitDelay", Json({{"sample_time", 0.1}}));
}

struct DiscretePlant {
  Eigen::Matrix2d A;
  Eigen::Vector2d B;
  Eigen::RowVector2d C;
  DiscretePlant() {
    A << 0.9, 0.1, -0.2, 0.8;
    B << 0.0, 0.5;
    C << 1.0, -1.0;
  }
};

TEST(DiscreteStateSpace, OutputsAndUpdate) {
  const DiscretePlant p;
  const Eigen::MatrixXd D = Eigen::MatrixXd::Constant(1, 1, 0.2);
  const SampleTime st{0.1, 0.0};
  blocks::DiscreteStateSpace block(p.A, p.B, p.C, D, st, Eigen::Vector2d(1.0, -1.0));
  EXPECT_EQ(block.discrete_state_size(), 2);
  EXPECT_EQ(block.continuous_state_size(), 0);
  EXPECT_EQ(*block.sample_time(), st);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  const Eigen::VectorXd xd0 = h.initial_conditions().second;
  EXPECT_EQ(xd0, Eigen::Vector2d(1.0, -1.0));

  h.set_discrete_state(Eigen::Vector2d(2.0, 0.5));
  h.set_input(0, Eigen::VectorXd::Constant(1, -3.0));
  EXPECT_NEAR(h.output(0)[0], 2.0 - 0.5 - 0.6, 1e-15);  // C xd + D u
  const Eigen::VectorXd next = h.update();              // A xd + B u
  EXPECT_NEAR(next[0], 1.8 + 0.05, 1e-15);
  EXPECT_NEAR(next[1], -0.4 + 0.4 - 1.5, 1e-15);

  // Three steps of the recursion against a hand-written loop.
  Eigen::Vector2d x(1.0, -1.0);
  Eigen::VectorXd xd = xd0;
  const double inputs[] = {0.5, -1.25, 2.0};
  for (int k = 0; k < 3; ++k) {
    h.set_discrete_state(xd);
    h.set_input(0, Eigen::VectorXd::Constant(1, inputs[k]));
    const double y_expected = x[0] - x[1] + 0.2 * inputs[k];
    EXPECT_NEAR(h.output(0)[0], y_expected, 1e-14) << "k = " << k;
    xd = h.update();
    x = Eigen::Vector2d(0.9 * x[0] + 0.1 * x[1], -0.2 * x[0] + 0.8 * x[1] + 0.5 * inputs[k]);
    EXPECT_NEAR((xd - x).norm(), 0.0, 1e-14) << "k = " << k;
  }
}

TEST(DiscreteStateSpace, NoFeedthroughWhenDIsZero) {
  const DiscretePlant p;
  blocks::DiscreteStateSpace block(p.A, p.B, p.C, Eigen::MatrixXd::Zero(1, 1),
                                   SampleTime{0.5, 0.0});
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().second, Eigen::Vector2d::Zero().eval());
  h.set_discrete_state(Eigen::Vector2d(0.75, 0.25));
  h.set_input(0, nan_vector(1));
  EXPECT_EQ(h.output(0)[0], 0.5);
}

TEST(DiscreteStateSpace, RejectsInconsistentShapes) {
  const DiscretePlant p;
  const SampleTime st{0.1, 0.0};
  const Eigen::MatrixXd D = Eigen::MatrixXd::Zero(1, 1);
  EXPECT_DIAGRAM_ERROR(blocks::DiscreteStateSpace s(Eigen::MatrixXd::Zero(3, 2), p.B, p.C, D, st),
                       "A must be square (n x n), got 3x2");
  EXPECT_DIAGRAM_ERROR(blocks::DiscreteStateSpace s(p.A, Eigen::Vector3d::Zero(), p.C, D, st),
                       "B must have as many rows as A (2), got 3x1");
  EXPECT_DIAGRAM_ERROR(blocks::DiscreteStateSpace s(p.A, p.B, p.C, Eigen::MatrixXd::Zero(2, 1), st),
                       "D must be 1x1 (rows of C x columns of B), got 2x1");
  EXPECT_DIAGRAM_ERROR(blocks::DiscreteStateSpace s(p.A, p.B, p.C, D, SampleTime{-1.0, 0.0}),
                       "sample period must be positive");
}

TEST(DiscreteStateSpace, Registry) {
  const Json params = {{"A", {{0.5, 0.0}, {0.0, 0.25}}},
                       {"B", {{1.0, 0.0}, {0.0, 1.0}}},
                       {"C", {{1.0, 1.0}}},
                       {"D", {{0.0, 0.0}}},
                       {"sample_time", {0.2, 0.05}},
                       {"initial_condition", 3.0}};
  auto block = make_block("DiscreteStateSpace", params);
  EXPECT_EQ(block->input_ports()[0].width, 2);
  EXPECT_EQ(block->output_ports()[0].width, 1);
  EXPECT_FALSE(testing::has_feedthrough(block->output_ports()[0]));
  EXPECT_EQ(block->discrete_state_size(), 2);
  EXPECT_EQ(*block->sample_time(), (SampleTime{0.2, 0.05}));
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().second, Eigen::Vector2d(3.0, 3.0));
  h.set_discrete_state(Eigen::Vector2d(3.0, 3.0));
  h.set_input(0, Eigen::Vector2d(1.0, -1.0));
  EXPECT_EQ(h.output(0)[0], 6.0);
  EXPECT_EQ(h.update(), Eigen::Vector2d(2.5, -0.25));

  Json wrong = params;
  wrong["C"] = {{1.0, 1.0, 1.0}};
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteStateSpace", wrong),
                       "test.json: /blocks/0/params: DiscreteStateSpace: C must have as many "
                       "columns as A (2), got 1x3");
  Json no_sample = params;
  no_sample.erase("sample_time");
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteStateSpace", no_sample),
                       "missing parameter 'sample_time'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("DiscreteStateSpace", params);
}

}  // namespace
}  // namespace flotilla::discrete_test

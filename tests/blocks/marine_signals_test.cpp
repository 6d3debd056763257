// Marine blocks around the vessel (docs/scenario.md, sections 2, 4 and 8): the GaussMarkov
// disturbance, the LeaderTrajectory and the FormationMetrics (4), (5). Expected values are
// written out from the equations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "blocks/marine/formation_metrics.hpp"
#include "blocks/marine/gauss_markov.hpp"
#include "blocks/marine/leader_trajectory.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::marine_signals_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::nan_vector;

// ---- GaussMarkov ----------------------------------------------------------------------------

TEST(GaussMarkov, DerivativeIsTheFirstOrderProcess) {
  blocks::GaussMarkov block(10.0, Eigen::Vector3d(0.1, -0.2, 0.05));
  EXPECT_EQ(block.input_ports()[0].name, "w");
  EXPECT_EQ(block.output_ports()[0].name, "b");
  EXPECT_EQ(block.input_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 3);
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d(0.1, -0.2, 0.05));
  const Eigen::Vector3d b(0.7, -1.3, 0.25);
  const Eigen::Vector3d w(0.9, 0.4, -0.6);
  h.set_state(b);
  h.set_input(0, nan_vector(3));
  EXPECT_EQ(h.output(0), b);
  h.set_input(0, w);
  const Eigen::VectorXd b_dot = h.derivatives();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(b_dot[c], -b[c] / 10.0 + w[c], 1e-15) << c;
}

TEST(GaussMarkov, ConstantInputSettlesAtTimeConstantTimesInput) {
  const double T = 10.0;
  blocks::GaussMarkov block(T, Eigen::VectorXd::Zero(3));
  BlockHarness h(block);
  const Eigen::Vector3d w(0.9, 0.4, -0.6);
  h.set_input(0, w);
  // b = T w is the equilibrium.
  h.set_state(T * w);
  EXPECT_LE(h.derivatives().cwiseAbs().maxCoeff(), 1e-15);
  // From b(0) = 0 the solution is b(t) = T w (1 - exp(-t / T)), whose derivative is
  // w exp(-t / T): the block's right-hand side agrees along it, and b(t) tends to T w.
  for (double t : {0.0, 1.0, 7.5, 40.0, 200.0}) {
    const double decay = std::exp(-t / T);
    h.set_state(T * w * (1.0 - decay));
    const Eigen::VectorXd b_dot = h.derivatives();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(b_dot[c], w[c] * decay, 1e-15) << t << " " << c;
  }
}

TEST(GaussMarkov, RejectsBadTimeConstants) {
  EXPECT_DIAGRAM_ERROR(blocks::GaussMarkov g(0.0, Eigen::VectorXd::Zero(3)),
                       "time_constant must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::GaussMarkov g(-10.0, Eigen::VectorXd::Zero(3)),
                       "time_constant must be a positive number, got -10");
  EXPECT_DIAGRAM_ERROR(blocks::GaussMarkov g(1.0, Eigen::VectorXd()),
                       "initial_condition must have at least one entry");
}

TEST(GaussMarkov, Registry) {
  auto block = make_block("GaussMarkov", {{"time_constant", 10.0}});
  EXPECT_EQ(block->input_ports()[0].width, 3);  // the default width
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d::Zero().eval());
  h.set_state(Eigen::Vector3d(1.0, 2.0, -3.0));
  h.set_input(0, Eigen::Vector3d(0.5, 0.0, 1.0));
  EXPECT_LE((h.derivatives() - Eigen::Vector3d(0.4, -0.2, 1.3)).norm(), 1e-15);

  auto narrow = make_block("GaussMarkov", {{"time_constant", 2.0}, {"width", 2}});
  EXPECT_EQ(narrow->input_ports()[0].width, 2);
  auto from_ic =
      make_block("GaussMarkov", {{"time_constant", 2.0}, {"initial_condition", {1.0, 2.0}}});
  EXPECT_EQ(from_ic->input_ports()[0].width, 2);
  BlockHarness hi(*from_ic);
  EXPECT_EQ(hi.initial_conditions().first, Eigen::Vector2d(1.0, 2.0));
  auto repeated = make_block("GaussMarkov", {{"time_constant", 2.0}, {"initial_condition", 0.5}});
  BlockHarness hr(*repeated);
  EXPECT_EQ(hr.initial_conditions().first, Eigen::Vector3d(0.5, 0.5, 0.5));

  EXPECT_DIAGRAM_ERROR(make_block("GaussMarkov", {{"time_constant", -1.0}}),
                       "test.json: /blocks/0/params: GaussMarkov: time_constant must be a "
                       "positive number, got -1");
  EXPECT_DIAGRAM_ERROR(
      make_block("GaussMarkov",
                 {{"time_constant", 1.0}, {"width", 3}, {"initial_condition", {1.0, 2.0}}}),
      "test.json: /blocks/0/params/initial_condition: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("GaussMarkov", Json::object()),
                       "missing parameter 'time_constant'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("GaussMarkov", Json({{"time_constant", 10.0}}));
}

// ---- LeaderTrajectory -----------------------------------------------------------------------

TEST(LeaderTrajectory, ScenarioCircle) {
  blocks::LeaderTrajectory block;  // R = 4, w = 0.1
  EXPECT_TRUE(block.input_ports().empty());
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_index("eta0"), blocks::LeaderTrajectory::kEta0);
  EXPECT_EQ(block.output_index("eta0_dot"), blocks::LeaderTrajectory::kEta0Dot);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[1].width, 3);
  EXPECT_EQ(block.continuous_state_size(), 0);
  BlockHarness h(block);
  h.set_time(0.0);
  EXPECT_EQ(h.output("eta0"), Eigen::Vector3d::Zero().eval());
  EXPECT_EQ(h.output("eta0_dot"), Eigen::Vector3d(0.4, 0.0, 0.1));
  const double t = 23.7;
  h.set_time(t);
  const Eigen::Vector3d eta0 = h.output("eta0");
  EXPECT_NEAR(eta0[0], 4.0 * std::sin(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0[1], 4.0 - 4.0 * std::cos(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0[2], 0.1 * t, 1e-15);
  const Eigen::Vector3d eta0_dot = h.output("eta0_dot");
  EXPECT_NEAR(eta0_dot[0], 0.4 * std::cos(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0_dot[1], 0.4 * std::sin(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0_dot[2], 0.1, 1e-15);
  // Half a lap: at the far side of the circle, heading back along -x.
  h.set_time(10.0 * std::numbers::pi);
  EXPECT_LE((h.output("eta0") - Eigen::Vector3d(0.0, 8.0, std::numbers::pi)).norm(), 1e-14);
}

TEST(LeaderTrajectory, VelocityIsTheTimeDerivative) {
  for (const auto& [radius, rate] : {std::pair{4.0, 0.1}, std::pair{2.5, -0.3}}) {
    blocks::LeaderTrajectory block(radius, rate);
    BlockHarness h(block);
    const double step = 1e-5;
    for (double t : {0.0, 3.1, 17.0, 52.5}) {
      h.set_time(t + step);
      const Eigen::Vector3d ahead = h.output("eta0");
      h.set_time(t - step);
      const Eigen::Vector3d behind = h.output("eta0");
      h.set_time(t);
      const Eigen::Vector3d central = (ahead - behind) / (2.0 * step);
      EXPECT_LE((central - h.output("eta0_dot")).cwiseAbs().maxCoeff(), 1e-7) << radius << " " << t;
    }
  }
}

TEST(LeaderTrajectory, Registry) {
  auto block = make_block("LeaderTrajectory", {{"radius", 2.0}, {"rate", 0.5}});
  EXPECT_TRUE(block->input_ports().empty());
  EXPECT_EQ(block->output_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[1].width, 3);
  BlockHarness h(*block);
  h.set_time(1.0);
  EXPECT_NEAR(h.output("eta0")[0], 2.0 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(h.output("eta0_dot")[0], 1.0 * std::cos(0.5), 1e-15);
  auto defaults = make_block("LeaderTrajectory", Json::object());
  BlockHarness hd(*defaults);
  hd.set_time(5.0);
  EXPECT_NEAR(hd.output("eta0")[1], 4.0 - 4.0 * std::cos(0.5), 1e-15);
  EXPECT_DIAGRAM_ERROR(make_block("LeaderTrajectory", {{"radius", -1.0}}),
                       "test.json: /blocks/0/params: LeaderTrajectory: radius must be a finite "
                       "number >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(make_block("LeaderTrajectory", {{"rate", "fast"}}),
                       "test.json: /blocks/0/params/rate: expected a number, got \"fast\"");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("LeaderTrajectory", Json::object());
}

// ---- FormationMetrics -----------------------------------------------------------------------

// The paper's formation P_1 ... P_5 (docs/scenario.md, section 4), one row each.
Eigen::MatrixXd pentagon() {
  const double a = 2.0 * std::numbers::pi / 5.0, b = std::numbers::pi / 5.0;
  Eigen::MatrixXd P(5, 3);
  P << -1.0, 0.0, 0.0,                  //
      -std::cos(a), std::sin(a), 0.0,   //
      -std::cos(a), -std::sin(a), 0.0,  //
      std::cos(b), std::sin(b), 0.0,    //
      std::cos(b), -std::sin(b), 0.0;
  return P;
}

TEST(FormationMetrics, PortsAndFeedthrough) {
  blocks::FormationMetrics block(pentagon());
  EXPECT_EQ(block.vessels(), 5);
  ASSERT_EQ(block.input_ports().size(), 2u);
  EXPECT_EQ(block.input_index("eta"), blocks::FormationMetrics::kEta);
  EXPECT_EQ(block.input_index("eta0"), blocks::FormationMetrics::kEta0);
  EXPECT_EQ(block.input_ports()[0].width, 15);
  EXPECT_EQ(block.input_ports()[1].width, 3);
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_index("formation_error"), blocks::FormationMetrics::kFormationError);
  EXPECT_EQ(block.output_index("centroid_error"), blocks::FormationMetrics::kCentroidError);
  EXPECT_EQ(block.output_ports()[0].width, 1);
  EXPECT_EQ(block.output_ports()[1].width, 1);
  EXPECT_EQ(block.output_ports()[0].feedthrough_inputs, (std::vector<int>{0}));
  EXPECT_EQ(block.output_ports()[1].feedthrough_inputs, (std::vector<int>{0, 1}));
  EXPECT_EQ(block.continuous_state_size(), 0);
}

TEST(FormationMetrics, HandComputedThreeVessels) {
  // q_i = eta_i - P_i = c + {(0, 0, 0), (1, 2, 2), (-1, -2, -2)}: pairwise distances 3, 3, 6,
  // so e_F = 6. The offsets sum to 0, so the centroid is c, and eta0 = c - (0, 3, 4) gives
  // e_C = 5.
  Eigen::MatrixXd P(3, 3);
  P << -1.0, 0.0, 0.0,  //
      0.5, 1.0, 0.0,    //
      0.5, -1.0, 0.0;
  const Eigen::Vector3d c(3.0, -1.5, 0.5);
  Eigen::VectorXd eta(9);
  eta << c + Eigen::Vector3d(-1.0, 0.0, 0.0),  //
      c + Eigen::Vector3d(1.5, 3.0, 2.0),      //
      c + Eigen::Vector3d(-0.5, -3.0, -2.0);
  blocks::FormationMetrics block(P);
  BlockHarness h(block);
  h.set_input("eta", eta);
  h.set_input("eta0", c - Eigen::Vector3d(0.0, 3.0, 4.0));
  EXPECT_NEAR(h.output("formation_error")[0], 6.0, 1e-14);
  EXPECT_NEAR(h.output("centroid_error")[0], 5.0, 1e-14);
  // The order of the vessels does not matter to e_F (swap vessels 1 and 3 with their offsets).
  Eigen::MatrixXd P_swapped = P;
  P_swapped.row(0).swap(P_swapped.row(2));
  Eigen::VectorXd eta_swapped = eta;
  eta_swapped.segment<3>(0).swap(eta_swapped.segment<3>(6));
  blocks::FormationMetrics swapped(P_swapped);
  BlockHarness hs(swapped);
  hs.set_input("eta", eta_swapped);
  hs.set_input("eta0", c - Eigen::Vector3d(0.0, 3.0, 4.0));
  EXPECT_NEAR(hs.output("formation_error")[0], 6.0, 1e-14);
  EXPECT_NEAR(hs.output("centroid_error")[0], 5.0, 1e-14);
}

TEST(FormationMetrics, ZeroInFormationAroundTheLeader) {
  const Eigen::MatrixXd P = pentagon();
  const Eigen::Vector3d eta0(1.7, 3.2, 1.2);
  Eigen::VectorXd eta(15);
  for (int i = 0; i < 5; ++i) eta.segment<3>(3 * i) = eta0 + P.row(i).transpose();
  blocks::FormationMetrics block(P);
  BlockHarness h(block);
  h.set_input("eta", eta);
  h.set_input("eta0", eta0);
  EXPECT_LE(h.output("formation_error")[0], 1e-14);
  EXPECT_LE(h.output("centroid_error")[0], 1e-14);  // the pentagon is centred: sum_i P_i = 0
  // A common shift of every vessel moves the centroid but not the formation.
  for (int i = 0; i < 5; ++i) eta.segment<3>(3 * i) += Eigen::Vector3d(0.0, -1.2, 0.9);
  h.set_input("eta", eta);
  EXPECT_LE(h.output("formation_error")[0], 1e-14);
  EXPECT_NEAR(h.output("centroid_error")[0], 1.5, 1e-14);
}

TEST(FormationMetrics, OneVesselHasNoFormationError) {
  blocks::FormationMetrics block(Eigen::RowVector3d(0.5, 0.0, 0.0));
  BlockHarness h(block);
  h.set_input("eta", Eigen::Vector3d(2.0, 4.0, 4.0));
  h.set_input("eta0", Eigen::Vector3d::Zero());
  EXPECT_EQ(h.output("formation_error")[0], 0.0);
  EXPECT_EQ(h.output("centroid_error")[0], 6.0);
}

TEST(FormationMetrics, RejectsBadOffsets) {
  EXPECT_DIAGRAM_ERROR(blocks::FormationMetrics f(Eigen::MatrixXd::Zero(4, 2)),
                       "offsets must be an N x 3 matrix (row i = P_i, N >= 1), got 4x2");
  EXPECT_DIAGRAM_ERROR(blocks::FormationMetrics f(Eigen::MatrixXd::Zero(0, 3)),
                       "offsets must be an N x 3 matrix");
}

TEST(FormationMetrics, Registry) {
  const Json params = {{"offsets", {{-1.0, 0.0, 0.0}, {0.5, 1.0, 0.0}, {0.5, -1.0, 0.0}}}};
  auto block = make_block("FormationMetrics", params);
  EXPECT_EQ(block->input_ports()[0].width, 9);
  EXPECT_EQ(block->input_ports()[1].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 1);
  EXPECT_EQ(block->output_ports()[1].width, 1);
  EXPECT_DIAGRAM_ERROR(make_block("FormationMetrics", {{"offsets", {{1.0, 0.0}, {0.0, 1.0}}}}),
                       "test.json: /blocks/0/params/offsets: expected an N x 3 matrix (row i = "
                       "P_i), got 2x2");
  EXPECT_DIAGRAM_ERROR(make_block("FormationMetrics", Json::object()),
                       "missing parameter 'offsets'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("FormationMetrics", params);
}

}  // namespace
}  // namespace flotilla::marine_signals_test

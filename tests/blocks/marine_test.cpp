// Marine blocks (SCENARIO.md, sections 1, 2, 4 and 8): Kinematics3Dof (1), Kinetics3Dof (2)
// with its lumped uncertainty (14), GaussMarkov, LeaderTrajectory and FormationMetrics
// (4), (5). Expected values are written out from the equations, not computed by the model.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "blocks/marine/formation_metrics.hpp"
#include "blocks/marine/gauss_markov.hpp"
#include "blocks/marine/kinematics_3dof.hpp"
#include "blocks/marine/kinetics_3dof.hpp"
#include "blocks/marine/leader_trajectory.hpp"
#include "framework/testing/block_harness.hpp"
#include "models/cybership2.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::nan_vector;

// A test point: psi not 0, every velocity component nonzero and of mixed signs.
constexpr double kPsi = 0.7;
const Eigen::Vector3d kNu(0.4, -0.25, 0.3);
const Eigen::Vector3d kEta(1.5, -2.0, kPsi);
const Eigen::Vector3d kTau(2.0, -1.5, 0.35);
const Eigen::Vector3d kTauW(0.8, -0.6, 0.15);

Json paper_model_json() {
  std::ifstream in(test::source_dir() + "/models/cybership2.json");
  return Json::parse(in);
}

models::VesselModel paper_model() {
  return models::load_vessel_model(test::source_dir() + "/models/cybership2.json");
}

Eigen::Matrix3d rotation_by_hand(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

// M, C(nu) and D(nu) as printed in SCENARIO.md, section 1.
Eigen::Matrix3d paper_mass() {
  Eigen::Matrix3d M;
  M << 25.8, 0, 0, 0, 33.8, 1.0948, 0, 1.0948, 2.76;
  return M;
}

Eigen::Matrix3d paper_coriolis(const Eigen::Vector3d& nu) {
  const double c13 = -33.8 * nu[1] - 1.0948 * nu[2];
  const double c23 = 25.8 * nu[0];
  Eigen::Matrix3d C;
  C << 0, 0, c13, 0, 0, c23, -c13, -c23, 0;
  return C;
}

Eigen::Matrix3d paper_damping(const Eigen::Vector3d& nu) {
  const double u = nu[0], v = std::abs(nu[1]), r = std::abs(nu[2]);
  Eigen::Matrix3d D;
  D << 0.72 + 1.33 * std::abs(u) + 5.87 * u * u, 0, 0,                //
      0, 0.8896 + 36.5 * v + 0.805 * r, 7.25 + 0.845 * v + 3.45 * r,  //
      0, 0.0313 + 3.96 * v + 0.130 * r, 1.90 - 0.080 * v + 0.75 * r;
  return D;
}

// ---- Kinematics3Dof -------------------------------------------------------------------------

TEST(Kinematics3Dof, DerivativeIsEquationOne) {
  blocks::Kinematics3Dof block(Eigen::Vector3d(0.1, -0.2, 0.3));
  ASSERT_EQ(block.input_ports().size(), 1u);
  ASSERT_EQ(block.output_ports().size(), 1u);
  EXPECT_EQ(block.input_ports()[0].name, "nu");
  EXPECT_EQ(block.output_ports()[0].name, "eta");
  EXPECT_EQ(block.input_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 3);
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d(0.1, -0.2, 0.3));
  h.set_state(kEta);
  h.set_input(0, nan_vector(3));  // no feedthrough: eta must not read nu
  EXPECT_EQ(h.output(0), kEta);
  h.set_input(0, kNu);
  const Eigen::VectorXd eta_dot = h.derivatives();
  // x_dot = u cos psi - v sin psi, y_dot = u sin psi + v cos psi, psi_dot = r.
  const double u = kNu[0], v = kNu[1], r = kNu[2];
  EXPECT_NEAR(eta_dot[0], u * std::cos(kPsi) - v * std::sin(kPsi), 1e-15);
  EXPECT_NEAR(eta_dot[1], u * std::sin(kPsi) + v * std::cos(kPsi), 1e-15);
  EXPECT_EQ(eta_dot[2], r);
}

TEST(Kinematics3Dof, RejectsNonFiniteInitialCondition) {
  EXPECT_DIAGRAM_ERROR(blocks::Kinematics3Dof k(Eigen::Vector3d(0.0, NAN, 0.0)),
                       "initial_condition must be finite, got initial_condition[1] = nan");
}

TEST(Kinematics3Dof, Registry) {
  auto block = make_block("Kinematics3Dof", {{"initial_condition", {1.0, 2.0, 0.5}}});
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  EXPECT_EQ(block->continuous_state_size(), 3);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d(1.0, 2.0, 0.5));
  auto zero = make_block("Kinematics3Dof", Json::object());
  BlockHarness hz(*zero);
  EXPECT_EQ(hz.initial_conditions().first, Eigen::Vector3d::Zero().eval());
  EXPECT_DIAGRAM_ERROR(make_block("Kinematics3Dof", {{"initial_condition", {1.0, 2.0}}}),
                       "test.json: /blocks/0/params/initial_condition: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Kinematics3Dof", Json::object());
}

// ---- Kinetics3Dof ---------------------------------------------------------------------------

TEST(Kinetics3Dof, PortsAndFeedthrough) {
  blocks::Kinetics3Dof block(paper_model());
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.input_index("tau"), 0);
  EXPECT_EQ(block.input_index("tau_w"), 1);
  EXPECT_EQ(block.input_index("eta"), 2);
  for (const auto& port : block.input_ports()) EXPECT_EQ(port.width, 3) << port.name;
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_index("nu"), 0);
  EXPECT_EQ(block.output_index("f"), 1);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[1].width, 3);
  EXPECT_TRUE(block.outputs_per_port());
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  // f reads tau_w and eta at the same instant, not tau.
  EXPECT_EQ(block.output_ports()[1].feedthrough_inputs, (std::vector<int>{1, 2}));
  EXPECT_EQ(block.continuous_state_size(), 3);
}

TEST(Kinetics3Dof, DerivativeIsEquationTwo) {
  blocks::Kinetics3Dof block(paper_model(), Eigen::Vector3d(0.2, 0.0, -0.1));
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d(0.2, 0.0, -0.1));
  h.set_state(kNu);
  h.set_input(0, kTau);
  h.set_input(1, kTauW);
  h.set_input(2, kEta);
  const Eigen::Vector3d nu_dot = h.derivatives();
  const Eigen::Matrix3d R = rotation_by_hand(kPsi);
  const Eigen::Vector3d rhs =
      -paper_coriolis(kNu) * kNu - paper_damping(kNu) * kNu + kTau + R.transpose() * kTauW;
  const Eigen::Vector3d lhs = paper_mass() * nu_dot;
  EXPECT_LE((lhs - rhs).norm(), 1e-12 * rhs.norm()) << lhs.transpose() << "\n" << rhs.transpose();
  // Only psi of eta matters.
  h.set_input(2, Eigen::Vector3d(-40.0, 7.0, kPsi));
  EXPECT_EQ(h.derivatives(), nu_dot);
}

TEST(Kinetics3Dof, OutputsTheStateAndTheLumpedUncertainty) {
  blocks::Kinetics3Dof block(paper_model());
  BlockHarness h(block);
  h.set_state(kNu);
  h.set_input(0, kTau);
  h.set_input(1, kTauW);
  h.set_input(2, kEta);
  EXPECT_EQ(h.output(0), kNu);
  // (14): f = C(nu) nu + D(nu) nu - R(psi)^T tau_w.
  const Eigen::Vector3d expected = paper_coriolis(kNu) * kNu + paper_damping(kNu) * kNu -
                                   rotation_by_hand(kPsi).transpose() * kTauW;
  const Eigen::Vector3d f = h.output(1);
  EXPECT_LE((f - expected).norm(), 1e-12 * expected.norm()) << f.transpose();

  // f does not depend on tau: not on its value, and not even on reading it.
  h.set_input(0, Eigen::Vector3d(-30.0, 12.0, 4.0));
  EXPECT_EQ(h.output(1), f);
  h.set_input(0, nan_vector(3));
  EXPECT_EQ(h.output(1), f);
  // nu reads no input.
  h.set_input(1, nan_vector(3));
  h.set_input(2, nan_vector(3));
  EXPECT_EQ(h.output(0), kNu);
}

TEST(Kinetics3Dof, TheSkjetneModelChangesOnlyTheYawDamping) {
  blocks::Kinetics3Dof paper(paper_model());
  blocks::Kinetics3Dof skjetne(
      models::load_vessel_model(test::source_dir() + "/models/cybership2_skjetne2004.json"));
  BlockHarness hp(paper), hs(skjetne);
  for (BlockHarness* h : {&hp, &hs}) {
    h->set_state(kNu);
    h->set_input(0, kTau);
    h->set_input(1, kTauW);
    h->set_input(2, kEta);
  }
  const Eigen::Vector3d fp = hp.output(1), fs = hs.output(1);
  EXPECT_EQ(fp[0], fs[0]);
  EXPECT_EQ(fp[1], fs[1]);
  // f[2] differs by (d32_paper - d32_skjetne) v.
  const double v = kNu[1], r = kNu[2];
  const double d32_gap = (0.0313 + 3.96 * std::abs(v) + 0.130 * std::abs(r)) +
                         (0.0313 + 3.956 * std::abs(v) + 0.130 * std::abs(r));
  EXPECT_NEAR(fp[2] - fs[2], d32_gap * v, 1e-14);
}

TEST(Kinetics3Dof, RejectsABadModel) {
  models::VesselModel m = paper_model();
  m.M(0, 0) = -1.0;
  EXPECT_DIAGRAM_ERROR(blocks::Kinetics3Dof k(m),
                       "model/M: the inertia matrix must be positive definite");
}

TEST(Kinetics3Dof, Registry) {
  const Json params = {{"model", paper_model_json()}, {"initial_condition", {0.1, -0.1, 0.05}}};
  auto block = make_block("Kinetics3Dof", params);
  EXPECT_EQ(block->input_ports().size(), 3u);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[1].width, 3);
  EXPECT_EQ(block->continuous_state_size(), 3);
  BlockHarness h(*block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::Vector3d(0.1, -0.1, 0.05));
  // The model is the one of the JSON.
  h.set_state(kNu);
  h.set_input(0, kTau);
  h.set_input(1, kTauW);
  h.set_input(2, kEta);
  const Eigen::Vector3d rhs = -paper_coriolis(kNu) * kNu - paper_damping(kNu) * kNu + kTau +
                              rotation_by_hand(kPsi).transpose() * kTauW;
  EXPECT_LE((paper_mass() * h.derivatives() - rhs).norm(), 1e-12 * rhs.norm());

  Json bad = params;
  bad["model"]["damping"]["d32"][1] = "3.96";
  EXPECT_DIAGRAM_ERROR(make_block("Kinetics3Dof", bad),
                       "test.json: /blocks/0/params/model/damping/d32/1: expected a number, got "
                       "\"3.96\"");
  bad = params;
  bad["model"] = "models/cybership2.json";
  EXPECT_DIAGRAM_ERROR(make_block("Kinetics3Dof", bad),
                       "test.json: /blocks/0/params/model: expected a vessel model object");
  bad = params;
  bad.erase("model");
  EXPECT_DIAGRAM_ERROR(make_block("Kinetics3Dof", bad),
                       "test.json: /blocks/0/params: missing parameter 'model'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Kinetics3Dof", params);
}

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
  EXPECT_EQ(block.output_index("eta0"), 0);
  EXPECT_EQ(block.output_index("eta0_dot"), 1);
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_EQ(block.output_ports()[1].width, 3);
  EXPECT_EQ(block.continuous_state_size(), 0);
  BlockHarness h(block);
  h.set_time(0.0);
  EXPECT_EQ(h.output(0), Eigen::Vector3d::Zero().eval());
  EXPECT_EQ(h.output(1), Eigen::Vector3d(0.4, 0.0, 0.1));
  const double t = 23.7;
  h.set_time(t);
  const Eigen::Vector3d eta0 = h.output(0);
  EXPECT_NEAR(eta0[0], 4.0 * std::sin(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0[1], 4.0 - 4.0 * std::cos(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0[2], 0.1 * t, 1e-15);
  const Eigen::Vector3d eta0_dot = h.output(1);
  EXPECT_NEAR(eta0_dot[0], 0.4 * std::cos(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0_dot[1], 0.4 * std::sin(0.1 * t), 1e-15);
  EXPECT_NEAR(eta0_dot[2], 0.1, 1e-15);
  // Half a lap: at the far side of the circle, heading back along -x.
  h.set_time(10.0 * std::numbers::pi);
  EXPECT_LE((h.output(0) - Eigen::Vector3d(0.0, 8.0, std::numbers::pi)).norm(), 1e-14);
}

TEST(LeaderTrajectory, VelocityIsTheTimeDerivative) {
  for (const auto& [radius, rate] : {std::pair{4.0, 0.1}, std::pair{2.5, -0.3}}) {
    blocks::LeaderTrajectory block(radius, rate);
    BlockHarness h(block);
    const double step = 1e-5;
    for (double t : {0.0, 3.1, 17.0, 52.5}) {
      h.set_time(t + step);
      const Eigen::Vector3d ahead = h.output(0);
      h.set_time(t - step);
      const Eigen::Vector3d behind = h.output(0);
      h.set_time(t);
      const Eigen::Vector3d central = (ahead - behind) / (2.0 * step);
      EXPECT_LE((central - h.output(1)).cwiseAbs().maxCoeff(), 1e-7) << radius << " " << t;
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
  EXPECT_NEAR(h.output(0)[0], 2.0 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(h.output(1)[0], 1.0 * std::cos(0.5), 1e-15);
  auto defaults = make_block("LeaderTrajectory", Json::object());
  BlockHarness hd(*defaults);
  hd.set_time(5.0);
  EXPECT_NEAR(hd.output(0)[1], 4.0 - 4.0 * std::cos(0.5), 1e-15);
  EXPECT_DIAGRAM_ERROR(make_block("LeaderTrajectory", {{"radius", -1.0}}),
                       "test.json: /blocks/0/params: LeaderTrajectory: radius must be a finite "
                       "number >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(make_block("LeaderTrajectory", {{"rate", "fast"}}),
                       "test.json: /blocks/0/params/rate: expected a number, got \"fast\"");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("LeaderTrajectory", Json::object());
}

// ---- FormationMetrics -----------------------------------------------------------------------

// The paper's formation P_1 ... P_5 (SCENARIO.md, section 4), one row each.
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
  EXPECT_EQ(block.input_index("eta"), 0);
  EXPECT_EQ(block.input_index("eta0"), 1);
  EXPECT_EQ(block.input_ports()[0].width, 15);
  EXPECT_EQ(block.input_ports()[1].width, 3);
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_index("formation_error"), 0);
  EXPECT_EQ(block.output_index("centroid_error"), 1);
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
  h.set_input(0, eta);
  h.set_input(1, c - Eigen::Vector3d(0.0, 3.0, 4.0));
  EXPECT_NEAR(h.output(0)[0], 6.0, 1e-14);
  EXPECT_NEAR(h.output(1)[0], 5.0, 1e-14);
  // The order of the vessels does not matter to e_F (swap vessels 1 and 3 with their offsets).
  Eigen::MatrixXd P_swapped = P;
  P_swapped.row(0).swap(P_swapped.row(2));
  Eigen::VectorXd eta_swapped = eta;
  eta_swapped.segment<3>(0).swap(eta_swapped.segment<3>(6));
  blocks::FormationMetrics swapped(P_swapped);
  BlockHarness hs(swapped);
  hs.set_input(0, eta_swapped);
  hs.set_input(1, c - Eigen::Vector3d(0.0, 3.0, 4.0));
  EXPECT_NEAR(hs.output(0)[0], 6.0, 1e-14);
  EXPECT_NEAR(hs.output(1)[0], 5.0, 1e-14);
}

TEST(FormationMetrics, ZeroInFormationAroundTheLeader) {
  const Eigen::MatrixXd P = pentagon();
  const Eigen::Vector3d eta0(1.7, 3.2, 1.2);
  Eigen::VectorXd eta(15);
  for (int i = 0; i < 5; ++i) eta.segment<3>(3 * i) = eta0 + P.row(i).transpose();
  blocks::FormationMetrics block(P);
  BlockHarness h(block);
  h.set_input(0, eta);
  h.set_input(1, eta0);
  EXPECT_LE(h.output(0)[0], 1e-14);
  EXPECT_LE(h.output(1)[0], 1e-14);  // the pentagon is centred: sum_i P_i = 0
  // A common shift of every vessel moves the centroid but not the formation.
  for (int i = 0; i < 5; ++i) eta.segment<3>(3 * i) += Eigen::Vector3d(0.0, -1.2, 0.9);
  h.set_input(0, eta);
  EXPECT_LE(h.output(0)[0], 1e-14);
  EXPECT_NEAR(h.output(1)[0], 1.5, 1e-14);
}

TEST(FormationMetrics, OneVesselHasNoFormationError) {
  blocks::FormationMetrics block(Eigen::RowVector3d(0.5, 0.0, 0.0));
  BlockHarness h(block);
  h.set_input(0, Eigen::Vector3d(2.0, 4.0, 4.0));
  h.set_input(1, Eigen::Vector3d::Zero());
  EXPECT_EQ(h.output(0)[0], 0.0);
  EXPECT_EQ(h.output(1)[0], 6.0);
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
}  // namespace flotilla

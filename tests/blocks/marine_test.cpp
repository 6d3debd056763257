// The vessel's blocks (docs/scenario.md, section 1): Kinematics3Dof (1) and Kinetics3Dof (2) with
// its lumped uncertainty (14) (the other marine blocks: marine_signals_test.cpp). Expected
// values are written out from the equations, not computed by the model.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "blocks/marine/kinematics_3dof.hpp"
#include "blocks/marine/kinetics_3dof.hpp"
#include "framework/testing/block_harness.hpp"
#include "models/cybership2.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/support/cybership2_paper.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::marine_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::nan_vector;

// The paper's test point, R(psi), C(nu) and D(nu) (tests/support/cybership2_paper.hpp).
using test::kNu;
using test::kPsi;
using test::kTauW;
using test::paper_coriolis;
using test::paper_damping;
using test::rotation_by_hand;

const Eigen::Vector3d kEta(1.5, -2.0, kPsi);
const Eigen::Vector3d kTau(2.0, -1.5, 0.35);

Json paper_model_json() {
  std::ifstream in(test::source_dir() + "/models/cybership2.json");
  return Json::parse(in);
}

models::VesselModel paper_model() {
  return models::load_vessel_model(test::source_dir() + "/models/cybership2.json");
}

// M as printed in docs/scenario.md, section 1.
Eigen::Matrix3d paper_mass() {
  Eigen::Matrix3d M;
  M << 25.8, 0, 0, 0, 33.8, 1.0948, 0, 1.0948, 2.76;
  return M;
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
  h.set_input("nu", nan_vector(3));  // no feedthrough: eta must not read nu
  EXPECT_EQ(h.output("eta"), kEta);
  h.set_input("nu", kNu);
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
  EXPECT_EQ(block.input_index("tau"), blocks::Kinetics3Dof::kTau);
  EXPECT_EQ(block.input_index("tau_w"), blocks::Kinetics3Dof::kTauW);
  EXPECT_EQ(block.input_index("eta"), blocks::Kinetics3Dof::kEta);
  for (const auto& port : block.input_ports()) EXPECT_EQ(port.width, 3) << port.name;
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_index("nu"), blocks::Kinetics3Dof::kNu);
  EXPECT_EQ(block.output_index("f"), blocks::Kinetics3Dof::kF);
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
  h.set_input("tau", kTau);
  h.set_input("tau_w", kTauW);
  h.set_input("eta", kEta);
  const Eigen::Vector3d nu_dot = h.derivatives();
  const Eigen::Matrix3d R = rotation_by_hand(kPsi);
  const Eigen::Vector3d rhs =
      -paper_coriolis(kNu) * kNu - paper_damping(kNu) * kNu + kTau + R.transpose() * kTauW;
  const Eigen::Vector3d lhs = paper_mass() * nu_dot;
  EXPECT_LE((lhs - rhs).norm(), 1e-12 * rhs.norm()) << lhs.transpose() << "\n" << rhs.transpose();
  // Only psi of eta matters.
  h.set_input("eta", Eigen::Vector3d(-40.0, 7.0, kPsi));
  EXPECT_EQ(h.derivatives(), nu_dot);
}

TEST(Kinetics3Dof, OutputsTheStateAndTheLumpedUncertainty) {
  blocks::Kinetics3Dof block(paper_model());
  BlockHarness h(block);
  h.set_state(kNu);
  h.set_input("tau", kTau);
  h.set_input("tau_w", kTauW);
  h.set_input("eta", kEta);
  EXPECT_EQ(h.output("nu"), kNu);
  // (14): f = C(nu) nu + D(nu) nu - R(psi)^T tau_w.
  const Eigen::Vector3d expected = paper_coriolis(kNu) * kNu + paper_damping(kNu) * kNu -
                                   rotation_by_hand(kPsi).transpose() * kTauW;
  const Eigen::Vector3d f = h.output("f");
  EXPECT_LE((f - expected).norm(), 1e-12 * expected.norm()) << f.transpose();

  // f does not depend on tau: not on its value, and not even on reading it.
  h.set_input("tau", Eigen::Vector3d(-30.0, 12.0, 4.0));
  EXPECT_EQ(h.output("f"), f);
  h.set_input("tau", nan_vector(3));
  EXPECT_EQ(h.output("f"), f);
  // nu reads no input.
  h.set_input("tau_w", nan_vector(3));
  h.set_input("eta", nan_vector(3));
  EXPECT_EQ(h.output("nu"), kNu);
}

TEST(Kinetics3Dof, TheSkjetneModelChangesOnlyTheYawDamping) {
  blocks::Kinetics3Dof paper(paper_model());
  blocks::Kinetics3Dof skjetne(
      models::load_vessel_model(test::source_dir() + "/models/cybership2_skjetne2004.json"));
  BlockHarness hp(paper), hs(skjetne);
  for (BlockHarness* h : {&hp, &hs}) {
    h->set_state(kNu);
    h->set_input("tau", kTau);
    h->set_input("tau_w", kTauW);
    h->set_input("eta", kEta);
  }
  const Eigen::Vector3d fp = hp.output("f"), fs = hs.output("f");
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
  h.set_input("tau", kTau);
  h.set_input("tau_w", kTauW);
  h.set_input("eta", kEta);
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

}  // namespace
}  // namespace flotilla::marine_test

// The control blocks of the paper's Section 3 (docs/scenario.md, section 5) after the virtual
// law: DscFilter (12), KineticLaw (13), (17) and StatePredictor (19). Expected values are
// computed here from the equations.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "blocks/control/dsc_filter.hpp"
#include "blocks/control/kinetic_law.hpp"
#include "blocks/control/state_predictor.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::kinetic_law_test {
namespace {

using Eigen::Vector3d;
using testing::BlockHarness;
using testing::expect_near;
using testing::feedthrough;
using testing::make_block;
using testing::nan_vector;

// CyberShip II's inertia matrix (docs/scenario.md, section 1).
Eigen::Matrix3d inertia() {
  Eigen::Matrix3d M;
  M << 25.8, 0.0, 0.0, 0.0, 33.8, 1.0948, 0.0, 1.0948, 2.76;
  return M;
}

// ---------------------------------------------------------------------------------------
// DscFilter (12)

TEST(DscFilter, StartsAtItsInputAndMatchesEquation12) {
  blocks::DscFilter block(0.02);
  EXPECT_TRUE(block.outputs_per_port());
  EXPECT_TRUE(block.initial_state_from_inputs());
  EXPECT_EQ(block.continuous_state_size(), 3);
  ASSERT_EQ(block.input_ports().size(), 1u);
  EXPECT_EQ(block.input_ports()[0].name, "alpha");
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_ports()[0].name, "nu_r");
  EXPECT_EQ(block.output_ports()[1].name, "nu_r_dot");
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(feedthrough(block, 1), std::vector<int>{0});

  BlockHarness h(block);
  const Vector3d alpha0(0.45, -0.3, 0.12);
  h.set_input("alpha", alpha0);
  EXPECT_EQ(h.initial_conditions().first, alpha0);  // nu_r(0) = alpha(0)

  const Vector3d nu_r(0.2, 0.1, -0.05);
  h.set_state(nu_r);
  h.set_input("alpha", nan_vector(3));
  EXPECT_EQ(h.output("nu_r"), nu_r);  // the state, without reading alpha

  const Vector3d alpha(0.5, -0.25, 0.07);
  h.set_input("alpha", alpha);
  const Vector3d expected = (alpha - nu_r) / 0.02;
  expect_near(h.output("nu_r_dot"), expected, 1e-12);
  expect_near(h.derivatives(), expected, 1e-12);
}

TEST(DscFilter, Registry) {
  auto block = make_block("DscFilter", {{"gamma", 0.02}});
  EXPECT_EQ(block->input_index("alpha"), blocks::DscFilter::kAlpha);
  EXPECT_EQ(block->output_index("nu_r"), blocks::DscFilter::kNuR);
  EXPECT_EQ(block->output_index("nu_r_dot"), blocks::DscFilter::kNuRDot);
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[1].width, 3);
  EXPECT_TRUE(block->initial_state_from_inputs());
  auto wide = make_block("DscFilter", {{"gamma", 0.5}, {"width", 2}});
  EXPECT_EQ(wide->input_ports()[0].width, 2);
  EXPECT_EQ(wide->continuous_state_size(), 2);
  BlockHarness h(*wide);
  h.set_state(Eigen::Vector2d(1.0, -1.0));
  h.set_input("alpha", Eigen::Vector2d(2.0, 0.0));
  EXPECT_EQ(h.derivatives(), Eigen::Vector2d(2.0, 2.0));
  EXPECT_DIAGRAM_ERROR(make_block("DscFilter", {{"gamma", -0.1}}),
                       "test.json: /blocks/0/params: DscFilter: gamma must be a positive number, "
                       "got -0.1");
  EXPECT_DIAGRAM_ERROR(make_block("DscFilter", {{"gamma", 0.1}, {"width", 0}}),
                       "test.json: /blocks/0/params/width: expected a width >= 1, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("DscFilter", Json::object()), "missing parameter 'gamma'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("DscFilter", Json({{"gamma", 0.02}}));
}

// ---------------------------------------------------------------------------------------
// KineticLaw (13), (17)

TEST(KineticLaw, MatchesEquations13And17) {
  const Eigen::Matrix3d M = inertia();
  const Vector3d k2(119.0, 169.0, 13.8);
  blocks::KineticLaw block(k2, M);
  EXPECT_TRUE(block.outputs_per_port());
  const std::vector<std::string> names = {"nu", "nu_r", "nu_r_dot", "estimate"};
  ASSERT_EQ(block.input_ports().size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(block.input_ports()[k].name, names[k]);
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_ports()[0].name, "tau");
  EXPECT_EQ(block.output_ports()[1].name, "z2");
  EXPECT_EQ(feedthrough(block, 0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(feedthrough(block, 1), (std::vector<int>{0, 1}));
  EXPECT_EQ(block.continuous_state_size(), 0);

  const Vector3d nu(0.32, -0.07, 0.11), nu_r(0.28, 0.04, -0.02), nu_r_dot(0.5, -1.2, 0.9),
      estimate(3.1, -2.4, 0.6);
  BlockHarness h(block);
  h.set_input("nu", nu);
  h.set_input("nu_r", nu_r);
  h.set_input("nu_r_dot", nu_r_dot);
  h.set_input("estimate", estimate);
  const Vector3d z2(0.32 - 0.28, -0.07 - 0.04, 0.11 + 0.02);
  const Vector3d M_nu_r_dot(25.8 * 0.5, 33.8 * -1.2 + 1.0948 * 0.9, 1.0948 * -1.2 + 2.76 * 0.9);
  const Vector3d expected(-119.0 * z2[0] + M_nu_r_dot[0] + 3.1,
                          -169.0 * z2[1] + M_nu_r_dot[1] - 2.4,
                          -13.8 * z2[2] + M_nu_r_dot[2] + 0.6);
  expect_near(h.output("tau"), expected, 1e-12);
  expect_near(h.output("z2"), z2, 1e-15);

  // z2 reads nu and nu_r only.
  h.set_input("nu_r_dot", nan_vector(3));
  h.set_input("estimate", nan_vector(3));
  expect_near(h.output("z2"), z2, 1e-15);
}

TEST(KineticLaw, Registry) {
  const Json params = {{"k2", {119.0, 169.0, 13.8}},
                       {"M", {{25.8, 0.0, 0.0}, {0.0, 33.8, 1.0948}, {0.0, 1.0948, 2.76}}}};
  auto block = make_block("KineticLaw", params);
  EXPECT_EQ(block->input_index("nu"), blocks::KineticLaw::kNu);
  EXPECT_EQ(block->input_index("nu_r"), blocks::KineticLaw::kNuR);
  EXPECT_EQ(block->input_index("nu_r_dot"), blocks::KineticLaw::kNuRDot);
  EXPECT_EQ(block->input_index("estimate"), blocks::KineticLaw::kEstimate);
  EXPECT_EQ(block->output_index("tau"), blocks::KineticLaw::kTau);
  EXPECT_EQ(block->output_index("z2"), blocks::KineticLaw::kZ2);
  for (const auto& port : block->output_ports()) EXPECT_EQ(port.width, 3);
  Json short_k2 = params;
  short_k2["k2"] = {1.0, 2.0, 3.0, 4.0};
  EXPECT_DIAGRAM_ERROR(make_block("KineticLaw", short_k2),
                       "test.json: /blocks/0/params/k2: expected 3 numbers, got 4");
  Json small_M = params;
  small_M["M"] = {{1.0, 0.0}, {0.0, 1.0}};
  EXPECT_DIAGRAM_ERROR(make_block("KineticLaw", small_M),
                       "test.json: /blocks/0/params/M: expected a 3x3 matrix, got 2x2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("KineticLaw", params);
}

// ---------------------------------------------------------------------------------------
// StatePredictor (19)

TEST(StatePredictor, MatchesEquation19) {
  const Eigen::Matrix3d M = inertia();
  const Vector3d h1(516.0, 676.0, 55.2), k2(119.0, 169.0, 13.8);
  blocks::StatePredictor block(M, h1, k2);
  EXPECT_TRUE(block.outputs_per_port());
  EXPECT_TRUE(block.initial_state_from_inputs());
  EXPECT_EQ(block.continuous_state_size(), 3);
  const std::vector<std::string> names = {"estimate", "tau", "nu"};
  ASSERT_EQ(block.input_ports().size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(block.input_ports()[k].name, names[k]);
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_ports()[0].name, "nu_hat");
  EXPECT_EQ(block.output_ports()[1].name, "nu_tilde");
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(feedthrough(block, 1), std::vector<int>{2});

  BlockHarness h(block);
  const Vector3d nu0(0.12, -0.05, 0.03);
  h.set_input("estimate", Vector3d(1.0, 2.0, 3.0));
  h.set_input("tau", Vector3d(-1.0, 0.5, 0.25));
  h.set_input("nu", nu0);
  EXPECT_EQ(h.initial_conditions().first, nu0);  // nu_hat(0) = nu(0), Remark 8

  const Vector3d nu_hat(0.31, -0.06, 0.09), nu(0.29, -0.1, 0.12), estimate(4.2, -3.3, 0.8),
      tau(12.5, -7.1, 2.2);
  h.set_state(nu_hat);
  h.set_input("estimate", nan_vector(3));
  h.set_input("tau", nan_vector(3));
  h.set_input("nu", nan_vector(3));
  EXPECT_EQ(h.output("nu_hat"), nu_hat);  // the state, without reading the inputs

  h.set_input("nu", nu);
  const Vector3d nu_tilde = nu_hat - nu;
  expect_near(h.output("nu_tilde"), nu_tilde, 1e-15);  // with estimate and tau NaN: reads nu only
  h.set_input("estimate", estimate);
  h.set_input("tau", tau);
  expect_near(h.output("nu_tilde"), nu_tilde, 1e-15);
  h.set_input("tau", 2.0 * tau);
  expect_near(h.output("nu_tilde"), nu_tilde, 1e-15);  // independent of tau
  h.set_input("tau", tau);

  const Vector3d nu_hat_dot = h.derivatives();
  const Vector3d rhs(-4.2 + 12.5 - (516.0 + 119.0) * nu_tilde[0],
                     3.3 - 7.1 - (676.0 + 169.0) * nu_tilde[1],
                     -0.8 + 2.2 - (55.2 + 13.8) * nu_tilde[2]);
  EXPECT_GT(rhs.cwiseAbs().minCoeff(), 1.0);
  const Vector3d M_nu_hat_dot(25.8 * nu_hat_dot[0], 33.8 * nu_hat_dot[1] + 1.0948 * nu_hat_dot[2],
                              1.0948 * nu_hat_dot[1] + 2.76 * nu_hat_dot[2]);
  expect_near(M_nu_hat_dot, rhs, 1e-12);
}

TEST(StatePredictor, RejectsASingularInertia) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 2) = 0.0;
  EXPECT_DIAGRAM_ERROR(blocks::StatePredictor p(M, Vector3d::Ones(), Vector3d::Ones()),
                       "M must be invertible");
  // h_i1 may be 0 (the predictor is then damped by k_i2 alone), not negative.
  EXPECT_DIAGRAM_ERROR(
      blocks::StatePredictor p(inertia(), Vector3d(1.0, -1.0, 1.0), Vector3d::Ones()),
      "h[1] must be a number >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(
      blocks::StatePredictor p(inertia(), Vector3d::Ones(), Vector3d(1.0, 0.0, 1.0)),
      "k2[1] must be a positive number, got 0");
  EXPECT_NO_THROW(blocks::StatePredictor p(inertia(), Vector3d::Zero(), Vector3d::Ones()));
}

TEST(StatePredictor, Registry) {
  const Json params = {{"M", {{25.8, 0.0, 0.0}, {0.0, 33.8, 1.0948}, {0.0, 1.0948, 2.76}}},
                       {"h", {516.0, 676.0, 55.2}},
                       {"k2", {119.0, 169.0, 13.8}}};
  auto block = make_block("StatePredictor", params);
  EXPECT_EQ(block->input_index("estimate"), blocks::StatePredictor::kEstimate);
  EXPECT_EQ(block->input_index("tau"), blocks::StatePredictor::kTau);
  EXPECT_EQ(block->input_index("nu"), blocks::StatePredictor::kNu);
  EXPECT_EQ(block->output_index("nu_hat"), blocks::StatePredictor::kNuHat);
  EXPECT_EQ(block->output_index("nu_tilde"), blocks::StatePredictor::kNuTilde);
  for (const auto& port : block->input_ports()) EXPECT_EQ(port.width, 3);
  for (const auto& port : block->output_ports()) EXPECT_EQ(port.width, 3);
  Json short_h = params;
  short_h["h"] = {516.0, 676.0};
  EXPECT_DIAGRAM_ERROR(make_block("StatePredictor", short_h),
                       "test.json: /blocks/0/params/h: expected 3 numbers, got 2");
  Json singular = params;
  singular["M"] = {{1.0, 2.0, 3.0}, {2.0, 4.0, 6.0}, {0.0, 0.0, 1.0}};
  EXPECT_DIAGRAM_ERROR(make_block("StatePredictor", singular),
                       "test.json: /blocks/0/params: StatePredictor: M must be invertible");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("StatePredictor", params);
}

}  // namespace
}  // namespace flotilla::kinetic_law_test

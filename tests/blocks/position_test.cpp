// The control blocks of the paper's Section 4, which uses relative positions only
// (docs/scenario.md, section 7): ZPredictor (52), (53) and PositionVirtualLaw (54). Expected
// values are computed here from the equations, with S and the products written out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "blocks/control/virtual_law.hpp"
#include "blocks/control/z_predictor.hpp"
#include "blocks/generic/constant.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::position_test {
namespace {

using Eigen::Vector3d;
using testing::BlockHarness;
using testing::expect_near;
using testing::feedthrough;
using testing::make_block;
using testing::nan_vector;

Eigen::VectorXd stack(const Vector3d& a, const Vector3d& b) {
  Eigen::VectorXd out(6);
  out << a, b;
  return out;
}

Json z_predictor_params() {
  return {{"a_d", 1.0}, {"h2", 140.0}, {"k1", 2.0}, {"gamma_omega", 10000.0}, {"leakage", 0.0002}};
}

// ---------------------------------------------------------------------------------------
// ZPredictor (52), (53)

TEST(ZPredictor, Structure) {
  blocks::ZPredictor block(1.0, Vector3d::Constant(140.0), Vector3d::Constant(2.0), 1e4, 2e-4);
  EXPECT_TRUE(block.outputs_per_port());
  EXPECT_TRUE(block.initial_state_from_inputs());
  EXPECT_EQ(block.continuous_state_size(), 6);
  EXPECT_EQ(block.discrete_state_size(), 0);
  EXPECT_FALSE(block.is_discrete());
  ASSERT_EQ(block.input_ports().size(), 2u);
  EXPECT_EQ(block.input_ports()[0].name, "z1");
  EXPECT_EQ(block.input_ports()[1].name, "nu");
  ASSERT_EQ(block.output_ports().size(), 3u);
  EXPECT_EQ(block.output_ports()[0].name, "omega_hat");
  EXPECT_EQ(block.output_ports()[1].name, "z_hat");
  EXPECT_EQ(block.output_ports()[2].name, "z_tilde");
  for (const auto& port : block.input_ports()) EXPECT_EQ(port.width, 3) << port.name;
  for (const auto& port : block.output_ports()) EXPECT_EQ(port.width, 3) << port.name;
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[1]));
  EXPECT_EQ(feedthrough(block, 2), std::vector<int>{0});  // z1 only, not nu
}

TEST(ZPredictor, StartsAtZ1AndZeroOmega) {
  blocks::ZPredictor block(2.0, Vector3d(140.0, 120.0, 90.0), Vector3d(2.0, 3.0, 1.5), 500.0, 0.01);
  BlockHarness h(block);
  const Vector3d z1_0(0.45, -0.3, 0.12);
  h.set_input("z1", z1_0);
  h.set_input("nu", nan_vector(3));  // the initial state does not depend on nu
  const Eigen::VectorXd x0 = h.initial_conditions().first;
  ASSERT_EQ(x0.size(), 6);
  EXPECT_EQ(Eigen::VectorXd(x0.head(3)), Eigen::VectorXd(z1_0));     // z_hat(0) = z1(0)
  EXPECT_EQ(Eigen::VectorXd(x0.tail(3)), Eigen::VectorXd::Zero(3));  // omega_hat(0) = 0
}

TEST(ZPredictor, MatchesEquations52And53) {
  const double a_d = 2.0, gamma_omega = 500.0, k_omega = 0.01;
  const Vector3d h2(140.0, 120.0, 90.0), k1(2.0, 3.0, 1.5);
  blocks::ZPredictor block(a_d, h2, k1, gamma_omega, k_omega);
  BlockHarness h(block);

  const Vector3d z_hat(0.31, -0.42, 0.17), omega_hat(-0.05, 0.08, -0.03);
  const Vector3d z1(0.27, -0.35, 0.21), nu(0.4, -0.12, 0.3);  // r = 0.3
  h.set_state(stack(z_hat, omega_hat));

  // The states, without reading the inputs.
  h.set_input("z1", nan_vector(3));
  h.set_input("nu", nan_vector(3));
  EXPECT_EQ(h.output("omega_hat"), Eigen::VectorXd(omega_hat));
  EXPECT_EQ(h.output("z_hat"), Eigen::VectorXd(z_hat));

  h.set_input("z1", z1);
  const Vector3d z_tilde(0.31 - 0.27, -0.42 + 0.35, 0.17 - 0.21);
  expect_near(h.output("z_tilde"), z_tilde, 1e-15);  // with nu NaN: reads z1 only
  h.set_input("nu", nu);
  expect_near(h.output("z_tilde"), z_tilde, 1e-15);
  h.set_input("nu", Vector3d(-1.3, 2.2, -0.9));
  expect_near(h.output("z_tilde"), z_tilde, 1e-15);  // independent of nu
  h.set_input("nu", nu);

  // S z_hat = [-z_hat_2, z_hat_1, 0], so -r S z_hat = [r z_hat_2, -r z_hat_1, 0].
  const double r = 0.3;
  const Vector3d expected_z_hat_dot(r * -0.42 + 2.0 * (0.4 + 0.05) - (140.0 + 2.0) * 0.04,
                                    -r * 0.31 + 2.0 * (-0.12 - 0.08) - (120.0 + 3.0) * -0.07,
                                    0.0 + 2.0 * (0.3 + 0.03) - (90.0 + 1.5) * -0.04);
  const Vector3d expected_omega_hat_dot(500.0 * (2.0 * 0.04 - 0.01 * -0.05),
                                        500.0 * (2.0 * -0.07 - 0.01 * 0.08),
                                        500.0 * (2.0 * -0.04 - 0.01 * -0.03));
  EXPECT_GT(expected_z_hat_dot.cwiseAbs().minCoeff(), 0.5);  // a non-trivial case
  EXPECT_GT(expected_omega_hat_dot.cwiseAbs().minCoeff(), 10.0);
  const Eigen::VectorXd xdot = h.derivatives();
  ASSERT_EQ(xdot.size(), 6);
  expect_near(xdot.head(3), expected_z_hat_dot, 1e-12);
  expect_near(xdot.tail(3), expected_omega_hat_dot, 1e-12);

  // The rotation term alone: with r -> -r only -r S z_hat changes sign.
  h.set_input("nu", Vector3d(0.4, -0.12, -0.3));
  const Eigen::VectorXd flipped = h.derivatives();
  EXPECT_NEAR(flipped[0], expected_z_hat_dot[0] - 2.0 * r * -0.42, 1e-12);
  EXPECT_NEAR(flipped[1], expected_z_hat_dot[1] + 2.0 * r * 0.31, 1e-12);
  EXPECT_NEAR(flipped[2], 0.0 + 2.0 * (-0.3 + 0.03) - (90.0 + 1.5) * -0.04, 1e-12);
  expect_near(flipped.tail(3), expected_omega_hat_dot, 1e-12);  // (53) does not read nu
}

TEST(ZPredictor, RejectsBadGains) {
  const Vector3d h2 = Vector3d::Constant(140.0), k1 = Vector3d::Constant(2.0);
  EXPECT_DIAGRAM_ERROR(blocks::ZPredictor p(0.0, h2, k1, 1e4, 2e-4),
                       "a_d must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::ZPredictor p(1.0, Vector3d(140.0, -1.0, 140.0), k1, 1e4, 2e-4),
                       "h2[1] must be a positive number, got -1");
  EXPECT_DIAGRAM_ERROR(blocks::ZPredictor p(1.0, h2, Vector3d(2.0, 2.0, 0.0), 1e4, 2e-4),
                       "k1[2] must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::ZPredictor p(1.0, h2, k1, -5.0, 2e-4),
                       "gamma_omega must be a positive number, got -5");
  EXPECT_DIAGRAM_ERROR(blocks::ZPredictor p(1.0, h2, k1, 1e4, -1e-3),
                       "leakage must be a number >= 0, got -0.001");
  blocks::ZPredictor no_leakage(1.0, h2, k1, 1e4, 0.0);  // k_omega = 0 is allowed
  EXPECT_EQ(no_leakage.continuous_state_size(), 6);
}

TEST(ZPredictor, Registry) {
  const Json params = z_predictor_params();
  auto block = make_block("ZPredictor", params);
  ASSERT_EQ(block->input_ports().size(), 2u);
  ASSERT_EQ(block->output_ports().size(), 3u);
  EXPECT_EQ(block->input_index("z1"), blocks::ZPredictor::kZ1);
  EXPECT_EQ(block->input_index("nu"), blocks::ZPredictor::kNu);
  EXPECT_EQ(block->output_index("omega_hat"), blocks::ZPredictor::kOmegaHat);
  EXPECT_EQ(block->output_index("z_hat"), blocks::ZPredictor::kZHat);
  EXPECT_EQ(block->output_index("z_tilde"), blocks::ZPredictor::kZTilde);
  for (const auto& port : block->input_ports()) EXPECT_EQ(port.width, 3) << port.name;
  for (const auto& port : block->output_ports()) EXPECT_EQ(port.width, 3) << port.name;
  EXPECT_EQ(block->continuous_state_size(), 6);
  EXPECT_TRUE(block->initial_state_from_inputs());
  EXPECT_TRUE(block->outputs_per_port());

  // The scalar gains stand for three equal entries: check one derivative.
  BlockHarness h(*block);
  h.set_state(stack(Vector3d(0.1, 0.2, -0.3), Vector3d(0.01, -0.02, 0.03)));
  h.set_input("z1", Vector3d(0.1, 0.25, -0.3));
  h.set_input("nu", Vector3d(0.0, 0.0, 0.5));
  const Eigen::VectorXd xdot = h.derivatives();
  // z_tilde = (0, -0.05, 0); -r S z_hat = (0.5 * 0.2, -0.5 * 0.1, 0)
  EXPECT_NEAR(xdot[0], 0.5 * 0.2 + (0.0 - 0.01) - 142.0 * 0.0, 1e-12);
  EXPECT_NEAR(xdot[1], -0.5 * 0.1 + (0.0 + 0.02) - 142.0 * -0.05, 1e-12);
  EXPECT_NEAR(xdot[2], 0.0 + (0.5 - 0.03) - 142.0 * 0.0, 1e-12);
  EXPECT_NEAR(xdot[4], 10000.0 * (1.0 * -0.05 - 0.0002 * -0.02), 1e-9);

  Json short_h2 = params;
  short_h2["h2"] = {140.0, 140.0};
  EXPECT_DIAGRAM_ERROR(make_block("ZPredictor", short_h2),
                       "test.json: /blocks/0/params/h2: expected 3 numbers, got 2");
  Json zero_gamma = params;
  zero_gamma["gamma_omega"] = 0.0;
  EXPECT_DIAGRAM_ERROR(make_block("ZPredictor", zero_gamma),
                       "test.json: /blocks/0/params: ZPredictor: gamma_omega must be a positive "
                       "number, got 0");
  Json negative_k1 = params;
  negative_k1["k1"] = {2.0, -2.0, 2.0};
  EXPECT_DIAGRAM_ERROR(make_block("ZPredictor", negative_k1),
                       "ZPredictor: k1[1] must be a positive number, got -2");
  Json negative_a_d = params;
  negative_a_d["a_d"] = -1.0;
  EXPECT_DIAGRAM_ERROR(make_block("ZPredictor", negative_a_d),
                       "ZPredictor: a_d must be a positive number, got -1");
  Json missing = params;
  missing.erase("leakage");
  EXPECT_DIAGRAM_ERROR(make_block("ZPredictor", missing), "missing parameter 'leakage'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("ZPredictor", params);
}

// The leakage bias (docs/scenario.md, section 7). Let the true surface error obey
// z_dot = a_d (nu - omega) with r = 0, nu = 0 and a constant omega, so z(t) = -a_d omega t,
// and drive the predictor with z1 = z. Write K = h2 + k1 and e = z_tilde = z_hat - z. Then
//
//   e_dot         = z_hat_dot - z_dot = -a_d omega_hat - K e + a_d omega,
//   omega_hat_dot = Gamma_omega (a_d e - k_omega omega_hat).
//
// The linear pair has characteristic polynomial s^2 + (K + Gamma_omega k_omega) s +
// Gamma_omega (a_d^2 + k_omega K): stable, so it settles where both derivatives vanish:
//
//   a_d e = k_omega omega_hat                  (from (53)),
//   K e   = a_d (omega - omega_hat)            (from e_dot = 0),
//
// so k_omega K omega_hat / a_d = a_d (omega - omega_hat), that is
//
//   omega_hat = omega / (1 + K k_omega / a_d^2),   e = k_omega omega_hat / a_d.
//
// For a_d = 1 this is docs/scenario.md's factor 1 / (1 + K k_omega / a_d); for a_d != 1 the
// denominator has a_d^2, which the a_d = 2 case checks (the two differ there by 0.7 %,
// more than the tolerance). With the scenario's gains the transient decays as
// exp(-(K + Gamma_omega k_omega) t / 2) = exp(-72 t), so it is gone at t = 1.
void check_leakage_bias(double a_d) {
  SCOPED_TRACE("a_d = " + std::to_string(a_d));
  const double h2 = 140.0, k1 = 2.0, gamma_omega = 10000.0, k_omega = 0.0002;
  const Vector3d omega(0.3, -0.2, 0.1);
  DiagramBuilder b;
  b.add("z_rate", std::make_unique<blocks::Constant>(Eigen::VectorXd(-a_d * omega)));
  b.add("z", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(3)));
  b.add("nu", std::make_unique<blocks::Constant>(Eigen::VectorXd::Zero(3)));
  b.add("zp", std::make_unique<blocks::ZPredictor>(a_d, Vector3d::Constant(h2),
                                                   Vector3d::Constant(k1), gamma_omega, k_omega));
  b.connect("z_rate.y", "z.u");
  b.connect("z.y", "zp.z1");
  b.connect("nu.y", "zp.nu");
  System system = std::move(b).build();
  SolverSettings s;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-12;
  s.final_time = 1.0;
  s.output_interval = 0.1;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult result = sim.run(
      resolve_log(system, {{"omega_hat", "zp.omega_hat"}, {"z_tilde", "zp.z_tilde"}}), sink);
  ASSERT_EQ(result.status, RunResult::Status::kCompleted) << result.message;
  ASSERT_FALSE(sink.times().empty());
  EXPECT_NEAR(sink.times().back(), 1.0, 1e-12);

  const double K = h2 + k1;
  const double factor = 1.0 / (1.0 + K * k_omega / (a_d * a_d));
  EXPECT_LT(factor, 0.999);  // the bias is larger than the tolerance
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    const std::string index = "[" + std::to_string(k) + "]";
    EXPECT_EQ(sink.column("omega_hat" + index).front(), 0.0);  // omega_hat(0) = 0
    EXPECT_EQ(sink.column("z_tilde" + index).front(), 0.0);    // z_hat(0) = z1(0)
    const double omega_hat = sink.column("omega_hat" + index).back();
    const double expected = factor * omega[k];
    EXPECT_NEAR(omega_hat, expected, 1e-3 * std::abs(expected));
    const double e = sink.column("z_tilde" + index).back();
    const double expected_e = k_omega * expected / a_d;
    EXPECT_NEAR(e, expected_e, 1e-3 * std::abs(expected_e));
  }
}

TEST(ZPredictor, OmegaHatConvergesToTheLeakageBiasedValue) {
  check_leakage_bias(1.0);  // the scenario's gains
  check_leakage_bias(2.0);  // a_d != 1: the bias has a_d^2
}

// ---------------------------------------------------------------------------------------
// PositionVirtualLaw (54)

TEST(PositionVirtualLaw, MatchesEquation54) {
  const Vector3d k1(2.0, 3.5, 0.75);
  blocks::PositionVirtualLaw block(k1, 2.0);
  ASSERT_EQ(block.input_ports().size(), 2u);
  EXPECT_EQ(block.input_ports()[0].name, "z1");
  EXPECT_EQ(block.input_ports()[1].name, "omega_hat");
  ASSERT_EQ(block.output_ports().size(), 1u);
  EXPECT_EQ(block.output_ports()[0].name, "alpha");
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(feedthrough(block, 0), (std::vector<int>{0, 1}));
  EXPECT_EQ(block.continuous_state_size(), 0);
  const Vector3d z1(0.3, -0.45, 0.12), omega_hat(0.25, 0.08, -0.1);
  BlockHarness h(block);
  h.set_input("z1", z1);
  h.set_input("omega_hat", omega_hat);
  const Vector3d expected(-2.0 * 0.3 / 2.0 + 0.25, 3.5 * 0.45 / 2.0 + 0.08,
                          -0.75 * 0.12 / 2.0 - 0.1);
  expect_near(h.output("alpha"), expected, 1e-15);
}

TEST(PositionVirtualLaw, Registry) {
  const Json params = {{"k1", 2.0}, {"a_d", 1.0}};
  auto block = make_block("PositionVirtualLaw", params);
  EXPECT_EQ(block->input_index("z1"), blocks::PositionVirtualLaw::kZ1);
  EXPECT_EQ(block->input_index("omega_hat"), blocks::PositionVirtualLaw::kOmegaHat);
  EXPECT_EQ(block->output_index("alpha"), blocks::PositionVirtualLaw::kAlpha);
  for (const auto& port : block->input_ports()) EXPECT_EQ(port.width, 3) << port.name;
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  h.set_input("z1", Vector3d(0.1, -0.2, 0.3));
  h.set_input("omega_hat", Vector3d(1.0, 2.0, -3.0));
  expect_near(h.output("alpha"), Vector3d(0.8, 2.4, -3.6), 1e-15);
  EXPECT_DIAGRAM_ERROR(make_block("PositionVirtualLaw", {{"k1", {2.0, 2.0}}, {"a_d", 1.0}}),
                       "test.json: /blocks/0/params/k1: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("PositionVirtualLaw", {{"k1", 2.0}, {"a_d", 0.0}}),
                       "test.json: /blocks/0/params: PositionVirtualLaw: a_d must be a positive "
                       "number, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("PositionVirtualLaw", {{"k1", {2.0, -1.0, 2.0}}, {"a_d", 1.0}}),
                       "PositionVirtualLaw: k1[1] must be a positive number, got -1");
  EXPECT_DIAGRAM_ERROR(make_block("PositionVirtualLaw", {{"k1", 2.0}}), "missing parameter 'a_d'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("PositionVirtualLaw", params);
}

}  // namespace
}  // namespace flotilla::position_test

// The neural blocks (docs/scenario.md, section 5): RadialBasis, the basis phi, and
// AdaptiveWeights, the adaptive law (20) (and the NDSC law with e = -z2).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocks/neural/adaptive_weights.hpp"
#include "blocks/neural/radial_basis.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::neural_test {
namespace {

using Eigen::Vector3d;
using testing::BlockHarness;
using testing::make_block;
using testing::nan_vector;

// ---------------------------------------------------------------------------------------
// RadialBasis

TEST(RadialBasis, ThePapersBasisHas28Functions) {
  blocks::RadialBasis block(3, Vector3d(-1.0, 0.0, 1.0), 1.0, true);
  ASSERT_EQ(block.input_ports().size(), 1u);
  EXPECT_EQ(block.input_ports()[0].name, "x");
  EXPECT_EQ(block.input_ports()[0].width, 3);
  ASSERT_EQ(block.output_ports().size(), 1u);
  EXPECT_EQ(block.output_ports()[0].name, "phi");
  EXPECT_EQ(block.output_ports()[0].width, 28);
  EXPECT_EQ(block.basis_size(), 28);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 0);
}

TEST(RadialBasis, EachCentreIsWhereItsIndexSays) {
  const double grid[3] = {-1.0, 0.0, 1.0};
  blocks::RadialBasis block(3, Vector3d(-1.0, 0.0, 1.0), 1.0, true);
  BlockHarness h(block);
  for (int iu = 0; iu < 3; ++iu)
    for (int iv = 0; iv < 3; ++iv)
      for (int ir = 0; ir < 3; ++ir) {
        SCOPED_TRACE(::testing::Message() << "iu " << iu << " iv " << iv << " ir " << ir);
        h.set_input("x", Vector3d(grid[iu], grid[iv], grid[ir]));
        const Eigen::VectorXd phi = h.output("phi");
        const int k = 1 + 9 * iu + 3 * iv + ir;  // u slowest, r fastest, after the bias
        EXPECT_EQ(phi[0], 1.0);
        EXPECT_EQ(phi[k], 1.0);
        for (int other = 1; other < 28; ++other) {
          if (other == k) continue;
          EXPECT_LE(phi[other], std::exp(-1.0) + 1e-15) << "index " << other;
        }
      }
}

TEST(RadialBasis, AGenericPoint) {
  blocks::RadialBasis block(3, Vector3d(-1.0, 0.0, 1.0), 1.0, true);
  BlockHarness h(block);
  h.set_input("x", Vector3d(0.3, -0.7, 1.2));
  const Eigen::VectorXd phi = h.output("phi");
  // Centre (u, v, r) = (1, -1, 0): index 1 + 9*2 + 3*0 + 1 = 20.
  // ||x - c||^2 = 0.7^2 + 0.3^2 + 1.2^2 = 0.49 + 0.09 + 1.44 = 2.02.
  EXPECT_NEAR(phi[20], std::exp(-2.02), 1e-15);
  // Centre (-1, 0, 1): index 1 + 0 + 3 + 2 = 6; 1.3^2 + 0.7^2 + 0.2^2 = 2.22.
  EXPECT_NEAR(phi[6], std::exp(-2.22), 1e-15);
  // Every entry, from the definition.
  const double grid[3] = {-1.0, 0.0, 1.0};
  for (int iu = 0; iu < 3; ++iu)
    for (int iv = 0; iv < 3; ++iv)
      for (int ir = 0; ir < 3; ++ir) {
        const double du = 0.3 - grid[iu], dv = -0.7 - grid[iv], dr = 1.2 - grid[ir];
        EXPECT_NEAR(phi[1 + 9 * iu + 3 * iv + ir], std::exp(-(du * du + dv * dv + dr * dr)), 1e-15);
      }
}

TEST(RadialBasis, OtherGridWidthAndNoBias) {
  blocks::RadialBasis block(2, Eigen::Vector2d(-2.0, 0.5), 0.8, false);
  EXPECT_EQ(block.input_ports()[0].width, 2);
  EXPECT_EQ(block.output_ports()[0].width, 4);
  BlockHarness h(block);
  h.set_input("x", Eigen::Vector2d(0.1, -1.3));
  const Eigen::VectorXd phi = h.output("phi");
  // Centres in order: (-2, -2), (-2, 0.5), (0.5, -2), (0.5, 0.5).
  const double w2 = 0.64;
  EXPECT_NEAR(phi[0], std::exp(-(2.1 * 2.1 + 0.7 * 0.7) / w2), 1e-15);
  EXPECT_NEAR(phi[1], std::exp(-(2.1 * 2.1 + 1.8 * 1.8) / w2), 1e-15);
  EXPECT_NEAR(phi[2], std::exp(-(0.4 * 0.4 + 0.7 * 0.7) / w2), 1e-15);
  EXPECT_NEAR(phi[3], std::exp(-(0.4 * 0.4 + 1.8 * 1.8) / w2), 1e-15);
}

TEST(RadialBasis, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(blocks::RadialBasis b(3, Vector3d(-1.0, 0.0, 1.0), 0.0, true),
                       "width must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::RadialBasis b(0, Vector3d(-1.0, 0.0, 1.0), 1.0, true),
                       "dimension must be >= 1, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::RadialBasis b(2, Eigen::VectorXd(0), 1.0, true),
                       "grid must have at least one value");
  EXPECT_DIAGRAM_ERROR(blocks::RadialBasis b(30, Vector3d(-1.0, 0.0, 1.0), 1.0, true),
                       "too many centres: 3^30");
}

TEST(RadialBasis, Registry) {
  auto block = make_block("RadialBasis", Json::object());
  EXPECT_EQ(block->input_index("x"), blocks::RadialBasis::kX);
  EXPECT_EQ(block->output_index("phi"), blocks::RadialBasis::kPhi);
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 28);
  BlockHarness h(*block);
  h.set_input("x", Vector3d(1.0, -1.0, 0.0));
  const Eigen::VectorXd phi = h.output("phi");
  EXPECT_EQ(phi[0], 1.0);
  EXPECT_EQ(phi[20], 1.0);

  auto custom = make_block(
      "RadialBasis",
      {{"dimension", 2}, {"grid", {-2.0, 0.0, 1.0, 3.0}}, {"width", 0.5}, {"bias", false}});
  EXPECT_EQ(custom->input_ports()[0].width, 2);
  EXPECT_EQ(custom->output_ports()[0].width, 16);

  EXPECT_DIAGRAM_ERROR(make_block("RadialBasis", {{"width", -1.0}}),
                       "test.json: /blocks/0/params: RadialBasis: width must be a positive number");
  EXPECT_DIAGRAM_ERROR(make_block("RadialBasis", {{"grid", Json::array()}}),
                       "test.json: /blocks/0/params/grid: expected a non-empty array of numbers");
  EXPECT_DIAGRAM_ERROR(make_block("RadialBasis", {{"bias", "yes"}}),
                       "test.json: /blocks/0/params/bias: expected true or false");
  EXPECT_DIAGRAM_ERROR(make_block("RadialBasis", {{"dimension", 0}}),
                       "test.json: /blocks/0/params/dimension: expected a width >= 1, got 0");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("RadialBasis", Json::object());
}

// ---------------------------------------------------------------------------------------
// AdaptiveWeights (20)

constexpr int kS = 5;
constexpr int kN = 3;

// A fixed, random-looking W (s x n).
Eigen::MatrixXd weights() {
  Eigen::MatrixXd W(kS, kN);
  W << 0.31, -1.27, 0.58,  //
      -0.84, 0.45, 2.13,   //
      1.92, -0.06, -0.71,  //
      -0.23, 1.66, 0.94,   //
      0.77, -2.05, -1.38;
  return W;
}

Eigen::VectorXd basis() {
  Eigen::VectorXd phi(kS);
  phi << 1.0, 0.62, 0.14, 0.87, 0.33;
  return phi;
}

// W stored column-major: state index i + s j holds W(i, j).
Eigen::VectorXd column_major(const Eigen::MatrixXd& W) {
  Eigen::VectorXd x(W.size());
  for (int j = 0; j < W.cols(); ++j)
    for (int i = 0; i < W.rows(); ++i) x[i + W.rows() * j] = W(i, j);
  return x;
}

TEST(AdaptiveWeights, PortsAndState) {
  blocks::AdaptiveWeights block(10000.0, 0.001, kS, kN);
  EXPECT_TRUE(block.outputs_per_port());
  EXPECT_FALSE(block.initial_state_from_inputs());
  EXPECT_EQ(block.continuous_state_size(), kS * kN);
  ASSERT_EQ(block.input_ports().size(), 2u);
  EXPECT_EQ(block.input_ports()[0].name, "phi");
  EXPECT_EQ(block.input_ports()[0].width, kS);
  EXPECT_EQ(block.input_ports()[1].name, "e");
  EXPECT_EQ(block.input_ports()[1].width, kN);
  ASSERT_EQ(block.output_ports().size(), 2u);
  EXPECT_EQ(block.output_ports()[0].name, "estimate");
  EXPECT_EQ(block.output_ports()[0].width, kN);
  EXPECT_EQ(block.output_ports()[0].feedthrough_inputs, std::vector<int>{0});
  EXPECT_EQ(block.output_ports()[1].name, "rate_norm");
  EXPECT_EQ(block.output_ports()[1].width, 1);
  EXPECT_EQ(block.output_ports()[1].feedthrough_inputs, (std::vector<int>{0, 1}));
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, Eigen::VectorXd::Zero(kS * kN));
}

TEST(AdaptiveWeights, MatchesEquation20) {
  const double gamma = 250.0, kW = 0.04;
  blocks::AdaptiveWeights block(gamma, kW, kS, kN);
  const Eigen::MatrixXd W = weights();
  const Eigen::VectorXd phi = basis();
  const Vector3d e(0.021, -0.013, 0.008);
  BlockHarness h(block);
  h.set_state(column_major(W));
  h.set_input("phi", phi);
  h.set_input("e", e);

  const Eigen::VectorXd xdot = h.derivatives();
  double squares = 0.0;
  for (int i = 0; i < kS; ++i)
    for (int j = 0; j < kN; ++j) {
      const double expected = gamma * (phi[i] * e[j] - kW * W(i, j));
      EXPECT_NEAR(xdot[i + kS * j], expected, 1e-12) << "W_dot(" << i << ", " << j << ")";
      squares += expected * expected;
    }

  const Eigen::VectorXd estimate = h.output("estimate");
  for (int j = 0; j < kN; ++j) {
    double sum = 0.0;
    for (int i = 0; i < kS; ++i) sum += W(i, j) * phi[i];
    EXPECT_NEAR(estimate[j], sum, 1e-14) << "estimate " << j;
  }
  EXPECT_NEAR(h.output("rate_norm")[0], std::sqrt(squares), 1e-12);

  // The estimate does not read e.
  h.set_input("e", Vector3d(-5.0, 7.0, 0.3));
  EXPECT_EQ(h.output("estimate"), estimate);
  h.set_input("e", nan_vector(kN));
  EXPECT_EQ(h.output("estimate"), estimate);
}

TEST(AdaptiveWeights, WithMinusZ2ItIsTheNdscLaw) {
  // e = -z2: W_dot = -Gamma (phi z2^T + k_W W).
  const double gamma = 10000.0, kW = 0.001;
  blocks::AdaptiveWeights block(gamma, kW, kS, kN);
  const Eigen::MatrixXd W = weights();
  const Eigen::VectorXd phi = basis();
  const Vector3d z2(0.04, -0.11, 0.02);
  BlockHarness h(block);
  h.set_state(column_major(W));
  h.set_input("phi", phi);
  h.set_input("e", -z2);
  const Eigen::VectorXd xdot = h.derivatives();
  for (int i = 0; i < kS; ++i)
    for (int j = 0; j < kN; ++j)
      EXPECT_NEAR(xdot[i + kS * j], -gamma * (phi[i] * z2[j] + kW * W(i, j)), 1e-10);
}

TEST(AdaptiveWeights, InitialCondition) {
  const Eigen::MatrixXd W0 = weights();
  blocks::AdaptiveWeights block(1.0, 0.0, W0);
  EXPECT_EQ(block.continuous_state_size(), kS * kN);
  BlockHarness h(block);
  EXPECT_EQ(h.initial_conditions().first, column_major(W0));
}

TEST(AdaptiveWeights, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(blocks::AdaptiveWeights w(0.0, 0.001, 28, 3),
                       "gamma must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::AdaptiveWeights w(1.0, -0.001, 28, 3),
                       "leakage must be a number >= 0, got -0.001");
  EXPECT_DIAGRAM_ERROR(blocks::AdaptiveWeights w(1.0, 0.001, 0, 3),
                       "W_hat must be s x n with s, n >= 1 (basis_size, width), got 0x3");
}

TEST(AdaptiveWeights, Registry) {
  const Json params = {{"gamma", 10000.0}, {"leakage", 0.001}, {"basis_size", 28}};
  auto block = make_block("AdaptiveWeights", params);
  EXPECT_EQ(block->input_index("phi"), blocks::AdaptiveWeights::kPhi);
  EXPECT_EQ(block->input_index("e"), blocks::AdaptiveWeights::kE);
  EXPECT_EQ(block->output_index("estimate"), blocks::AdaptiveWeights::kEstimate);
  EXPECT_EQ(block->output_index("rate_norm"), blocks::AdaptiveWeights::kRateNorm);
  EXPECT_EQ(block->input_ports()[0].width, 28);
  EXPECT_EQ(block->input_ports()[1].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[1].width, 1);
  EXPECT_EQ(block->continuous_state_size(), 84);

  Json with_w0 = {{"gamma", 2.0}, {"leakage", 0.0}, {"basis_size", 2}, {"width", 3}};
  with_w0["initial_condition"] = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}};
  auto initialised = make_block("AdaptiveWeights", with_w0);
  BlockHarness h(*initialised);
  Eigen::VectorXd expected(6);
  expected << 1.0, 4.0, 2.0, 5.0, 3.0, 6.0;  // column-major
  EXPECT_EQ(h.initial_conditions().first, expected);

  Json wrong_shape = with_w0;
  wrong_shape["initial_condition"] = {{1.0, 2.0}, {3.0, 4.0}, {5.0, 6.0}};
  EXPECT_DIAGRAM_ERROR(make_block("AdaptiveWeights", wrong_shape),
                       "test.json: /blocks/0/params/initial_condition: expected a 2x3 matrix, "
                       "got 3x2");
  Json bad_gamma = params;
  bad_gamma["gamma"] = -1.0;
  EXPECT_DIAGRAM_ERROR(make_block("AdaptiveWeights", bad_gamma),
                       "test.json: /blocks/0/params: AdaptiveWeights: gamma must be a positive "
                       "number, got -1");
  Json missing = params;
  missing.erase("basis_size");
  EXPECT_DIAGRAM_ERROR(make_block("AdaptiveWeights", missing), "missing parameter 'basis_size'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("AdaptiveWeights", params);
}

}  // namespace
}  // namespace flotilla::neural_test

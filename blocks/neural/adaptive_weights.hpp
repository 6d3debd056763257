#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The neural weights' adaptive law (20) (docs/scenario.md, section 5):
//
//   W_hat_dot = Gamma (phi e^T - k_W W_hat),
//
// W_hat an s x n matrix, phi (s) the basis, e (n) the learning signal. With e = nu_tilde
// (StatePredictor) this is PNDSC's law (20); with e = -z_i2 it is the NDSC law
// -Gamma (phi z_i2^T + k_W W_hat) of docs/scenario.md.
//
// State: W_hat, column-major: state index i + s j holds W_hat(i, j) (column j: the
// weights of output j). Inputs "phi" (s) and "e" (n). Outputs, per port: "estimate"
// (n; W_hat^T phi, direct feedthrough on phi only) and "rate_norm" (1; ||W_hat_dot||_F,
// the Frobenius norm of the derivative, direct feedthrough on phi and e).
class AdaptiveWeights final : public Block {
 public:
  static constexpr int kPhi = 0, kE = 1;              // inputs
  static constexpr int kEstimate = 0, kRateNorm = 1;  // outputs

  // gamma: Gamma > 0; leakage: k_W >= 0; initial_condition: W_hat(0), s x n, whose shape
  // sets s (basis size) and n (width).
  AdaptiveWeights(double gamma, double leakage, Eigen::MatrixXd initial_condition);
  // W_hat(0) = 0, basis_size x width.
  AdaptiveWeights(double gamma, double leakage, int basis_size, int width);
  void output(const Context& ctx, int port) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  double gamma_;
  double leakage_;
  Eigen::MatrixXd initial_condition_;
  Eigen::Index s_;
  Eigen::Index n_;
};

}  // namespace flotilla::blocks

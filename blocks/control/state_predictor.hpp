#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The state predictor (19) of PNDSC (docs/scenario.md, section 5):
//
//   M nu_hat_dot = -W_hat^T phi + tau - (h_i1 + k_i2) nu_tilde,   nu_tilde = nu_hat - nu,
//
// with h_i1 = diag(h), k_i2 = diag(k2) and nu_hat(0) = nu(0) (Remark 8: the predictor
// starts at its input nu, which it reads in initial_conditions()).
// Inputs (all 3): "estimate" (W_hat^T phi), "tau", "nu". Outputs, per port: "nu_hat" (3;
// the state, no feedthrough) and "nu_tilde" (3; nu_hat - nu, direct feedthrough on nu only).
class StatePredictor final : public Block {
 public:
  static constexpr int kEstimate = 0, kTau = 1, kNu = 2;  // inputs
  static constexpr int kNuHat = 0, kNuTilde = 1;          // outputs

  // M: the inertia matrix (invertible); h, k2: the diagonals of h_i1 and k_i2 (> 0).
  StatePredictor(const Eigen::Matrix3d& M, const Eigen::Vector3d& h, const Eigen::Vector3d& k2);
  void output(const Context& ctx, int port) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  Eigen::Matrix3d inverse_M_;
  Eigen::Vector3d injection_;  // h + k2, the diagonal of h_i1 + k_i2
};

}  // namespace flotilla::blocks

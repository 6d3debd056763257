#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The kinetic law (17) of vessel i with the second surface (13) (docs/scenario.md, section 5):
//
//   z_i2 = nu_i - nu_ir,                                            (13)
//   tau_i = -k_i2 z_i2 + M nu_ir_dot + W_hat_i^T phi,               (17)
//
// with k_i2 = diag(k2) and nu_ir_dot from the filter (12) (DscFilter's "nu_r_dot").
// Inputs (all 3): "nu", "nu_r", "nu_r_dot", "estimate" (W_hat^T phi, AdaptiveWeights).
// Outputs, per port: "tau" (3, direct feedthrough on every input) and "z2" (3, direct
// feedthrough on nu and nu_r only).
class KineticLaw final : public Block {
 public:
  static constexpr int kNu = 0, kNuR = 1, kNuRDot = 2, kEstimate = 3;  // inputs
  static constexpr int kTau = 0, kZ2 = 1;                              // outputs

  // k2: the diagonal of k_i2 (> 0); M: the vessel's inertia matrix (known to the controller).
  KineticLaw(const Eigen::Vector3d& k2, const Eigen::Matrix3d& M);
  void output(const Context& ctx, int port) const override;

 private:
  Eigen::Vector3d k2_;
  Eigen::Matrix3d M_;
};

}  // namespace flotilla::blocks

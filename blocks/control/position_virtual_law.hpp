#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The virtual law (54) of the Section 4 controller, which uses relative positions only
// (SCENARIO.md, section 6):
//
//   alpha_i2 = -k_i1 z_i1 / a_id + omega_hat,
//
// with k_i1 = diag(k1) and omega_hat the estimate of ZPredictor (53), in place of the
// neighbours' velocities of (11). Inputs "z1" (3) and "omega_hat" (3); output "alpha" (3,
// direct feedthrough).
class PositionVirtualLaw final : public Block {
 public:
  // k1: the diagonal of k_i1 (> 0); a_d: a_id = d_i + a_i0 (> 0).
  PositionVirtualLaw(const Eigen::Vector3d& k1, double a_d);
  void outputs(const Context& ctx) const override;

 private:
  Eigen::Vector3d k1_over_a_d_;
};

}  // namespace flotilla::blocks

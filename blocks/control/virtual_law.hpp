#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The virtual law (11) of vessel i (SCENARIO.md, section 5):
//
//   alpha_i1 = (-k_i1 z_i1 + feedforward) / a_id,
//
// with k_i1 = diag(k1) and the feed-forward sum_j a_ij R_i^T R_j nu_j + a_i0 R_i^T eta0_dot
// of NeighborFeedforward. Inputs "z1" (3) and "feedforward" (3); output "alpha" (3, direct
// feedthrough).
class VirtualLaw final : public Block {
 public:
  // k1: the diagonal of k_i1 (> 0); a_d: a_id = d_i + a_i0 (> 0).
  VirtualLaw(const Eigen::Vector3d& k1, double a_d);
  void outputs(const Context& ctx) const override;

 private:
  Eigen::Vector3d k1_over_a_d_;
  double inverse_a_d_;
};

}  // namespace flotilla::blocks

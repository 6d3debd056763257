#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The virtual laws of vessel i, one law with a scaled feed-forward:
//
//   alpha = s feedforward - (k_i1 / a_id) z_i1,
//
// with k_i1 = diag(k1), a_id = d_i + a_i0. Two registered types:
//
//   VirtualLaw (11) (docs/scenario.md, section 5): alpha_i1 = (-k_i1 z_i1 + feedforward) / a_id,
//     s = 1 / a_id, the feed-forward sum_j a_ij R_i^T R_j nu_j + a_i0 R_i^T eta0_dot of
//     NeighborFeedforward (input "feedforward");
//   PositionVirtualLaw (54) (docs/scenario.md, section 7), of the Section 4 controller, which
//     uses relative positions only: alpha_i2 = -k_i1 z_i1 / a_id + omega_hat, s = 1, the
//     estimate omega_hat of ZPredictor (53) (input "omega_hat") in place of the
//     neighbours' velocities of (11).
//
// Inputs "z1" (3) and the feed-forward (3); output "alpha" (3, direct feedthrough).
class VirtualLaw : public Block {
 public:
  static constexpr int kZ1 = 0, kFeedforward = 1;  // inputs
  static constexpr int kAlpha = 0;                 // output

  // (11). k1: the diagonal of k_i1 (> 0); a_d: a_id (> 0).
  VirtualLaw(const Eigen::Vector3d& k1, double a_d);
  void outputs(const Context& ctx) const final;

 protected:
  // The gains as each law computes them: k_i1 / a_id and s.
  struct Gains {
    Eigen::Vector3d k1_over_a_d;
    double feedforward_scale;
  };
  VirtualLaw(const Gains& gains, const char* feedforward_input);

 private:
  Eigen::Vector3d k1_over_a_d_;
  double feedforward_scale_;
};

// (54): VirtualLaw with s = 1 and the feed-forward input "omega_hat".
class PositionVirtualLaw final : public VirtualLaw {
 public:
  static constexpr int kOmegaHat = kFeedforward;  // input

  // k1: the diagonal of k_i1 (> 0); a_d: a_id = d_i + a_i0 (> 0).
  PositionVirtualLaw(const Eigen::Vector3d& k1, double a_d);
};

}  // namespace flotilla::blocks

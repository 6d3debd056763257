#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The feed-forward of the virtual law (11) of vessel i (docs/scenario.md, section 5):
//
//   v = sum_j a_ij R_i^T R_j nu_j + a_i0 R_i^T eta0_dot,
//
// over the m neighbours j with a_ij != 0, R_i = R(psi_i), R_j = R(psi_j).
// Inputs: "eta" (3, eta_i; only psi_i is read), "neighbor_etas" (3m, eta_j stacked; only
// the psi_j are read), "neighbor_nus" (3m, nu_j stacked, same order), "eta0_dot" (3, the
// leader's velocity); the two neighbour inputs are absent when m = 0.
// Output "v" (3, direct feedthrough).
class NeighborFeedforward final : public Block {
 public:
  // Inputs (eta0_dot follows the neighbour inputs, which are absent when m = 0: its index
  // is eta0_dot_input()); output "v".
  static constexpr int kEta = 0, kNeighborEtas = 1, kNeighborNus = 2;
  static constexpr int kV = 0;

  // a: the m neighbour weights a_ij (may be empty); a0: a_i0.
  // Needs a_ij >= 0, a_i0 >= 0 and sum(a) + a0 > 0.
  NeighborFeedforward(Eigen::VectorXd a, double a0);
  void outputs(const Context& ctx) const override;

  int eta0_dot_input() const { return eta0_dot_input_; }

 private:
  Eigen::VectorXd a_;
  double a0_;
  int eta0_dot_input_;
};

}  // namespace flotilla::blocks

#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The distributed surface error of vessel i, eq. (6) of the paper (docs/scenario.md, section 5):
//
//   z_i1 = R_i^T { sum_j a_ij (eta_i - P_i - eta_j + P_j) + a_i0 (eta_i - P_i - eta_0) },
//
// over the m neighbours j with a_ij != 0, R_i = R(psi_i) (models/rotation.hpp).
// Inputs: "eta" (3, eta_i), "neighbors" (3m, eta_j stacked in the order of the weights;
// absent when m = 0) and "eta0" (3, the leader's pose). Output "z1" (3, direct feedthrough).
class SurfaceError final : public Block {
 public:
  // Inputs (eta0 follows neighbors, which is absent when m = 0: its index is
  // eta0_input()); output "z1".
  static constexpr int kEta = 0, kNeighbors = 1;
  static constexpr int kZ1 = 0;

  // a: the m neighbour weights a_ij (may be empty); a0: a_i0; offset: P_i;
  // neighbor_offsets: m x 3, row j = P_j. Needs a_ij >= 0, a_i0 >= 0 and sum(a) + a0 > 0.
  SurfaceError(Eigen::VectorXd a, double a0, const Eigen::Vector3d& offset,
               const Eigen::MatrixXd& neighbor_offsets);
  void outputs(const Context& ctx) const override;

  int neighbor_count() const { return static_cast<int>(a_.size()); }
  int eta0_input() const { return eta0_input_; }

 private:
  Eigen::VectorXd a_;
  double a0_;
  Eigen::Vector3d offset_;
  Eigen::Matrix3Xd neighbor_offsets_;  // column j = P_j
  int eta0_input_;
};

}  // namespace flotilla::blocks

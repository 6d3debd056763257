#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The formation and centroid errors of N vessels (docs/scenario.md, section 9):
//   (4)  e_F = max_{i,j} || eta_i - eta_j - (P_i - P_j) ||
//   (5)  e_C = || (1/N) sum_i eta_i - eta_0 ||
// over the full poses eta_i = [x_i, y_i, psi_i] (Euclidean norms of 3-vectors).
//
// Inputs: "eta" (3N, every vessel's pose stacked, vessel 1 first) and "eta0" (3, the
// leader's pose). Outputs: "formation_error" (1, reads eta) and "centroid_error" (1, reads
// eta and eta0). e_F costs O(N^2) (every pair), without allocating; it is meant for logging.
class FormationMetrics final : public Block {
 public:
  static constexpr int kEta = 0, kEta0 = 1;                      // inputs
  static constexpr int kFormationError = 0, kCentroidError = 1;  // outputs

  // offsets: N x 3, row i the formation offset P_i of vessel i (N >= 1).
  explicit FormationMetrics(const Eigen::MatrixXd& offsets);
  void output(const Context& ctx, int port) const override;

  int vessels() const { return static_cast<int>(offsets_.cols()); }

 private:
  Eigen::Matrix3Xd offsets_;  // column i = P_i
};

}  // namespace flotilla::blocks

#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// A Gaussian radial basis on a regular grid (docs/scenario.md, section 5):
//
//   phi(x) = [1, g_1(x), ..., g_G(x)] (bias first; without it [g_1, ..., g_G]),
//   g_k(x) = exp(-||x - c_k||^2 / w^2),
//
// with the G = g^d centres c_k on grid^d (g grid values per axis, d the dimension of x),
// the first coordinate varying slowest and the last fastest: for d = 3 and the grid
// {-1, 0, 1}, c_k = (grid[iu], grid[iv], grid[ir]) with k = 9 iu + 3 iv + ir (phi index
// 1 + k with the bias). The paper's basis: d = 3 (x = nu), grid {-1, 0, 1}, w = 1, bias,
// s = 28. Input "x" (d); output "phi" (s = G + 1 with the bias, G without; direct
// feedthrough).
class RadialBasis final : public Block {
 public:
  static constexpr int kX = 0;    // input
  static constexpr int kPhi = 0;  // output

  // grid: the centre coordinates on each axis (non-empty); width: w > 0.
  RadialBasis(int dimension, const Eigen::VectorXd& grid, double width, bool bias);
  void outputs(const Context& ctx) const override;

  int basis_size() const { return output_ports()[kPhi].width; }

 private:
  Eigen::MatrixXd centres_by_axis_;  // G x d, row k = c_k: each axis' coordinates contiguous
  double inverse_width_squared_;
  int first_;  // the index in phi of g_1: 1 with the bias, else 0
};

}  // namespace flotilla::blocks

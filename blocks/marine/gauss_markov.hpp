#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// A first-order Gauss-Markov process (docs/scenario.md, section 2), element-wise:
//   b_dot = -b / T + w,   b(0) = initial_condition,
// driven by white noise w (a BandLimitedWhiteNoise block with sigma = sigma_w, see
// models/gauss_markov.hpp). For a constant w the stationary b is T w.
// Input "w" (n); output "b" (n, the state, no feedthrough).
class GaussMarkov final : public Block {
 public:
  // T > 0; the length of initial_condition sets the width n.
  GaussMarkov(double time_constant, Eigen::VectorXd initial_condition);
  void outputs(const Context& ctx) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  double inverse_time_constant_;
  Eigen::VectorXd initial_condition_;
};

}  // namespace flotilla::blocks

#pragma once
#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The dynamic-surface-control filter (12) (docs/scenario.md, section 5), element-wise:
//
//   gamma nu_r_dot = alpha - nu_r,   nu_r(0) = alpha(0),
//
// so the filter starts at its input (it reads it in initial_conditions()).
// Input "alpha" (width). Outputs, per port: "nu_r" (width; the state, no feedthrough) and
// "nu_r_dot" (width; (alpha - nu_r) / gamma, direct feedthrough on alpha), the derivative
// that the kinetic law (17) uses.
class DscFilter final : public Block {
 public:
  static constexpr int kAlpha = 0;             // input
  static constexpr int kNuR = 0, kNuRDot = 1;  // outputs

  // gamma: the filter time constant gamma_i1 > 0.
  explicit DscFilter(double gamma, int width = 3);
  void output(const Context& ctx, int port) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  double inverse_gamma_;
};

}  // namespace flotilla::blocks

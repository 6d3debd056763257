#pragma once
#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// x_dot = ||u||^2 (the squared Euclidean norm), x(0) = 0, so that x(t) = integral_0^t ||u||^2
// and sqrt(x(t)) is the truncated L2 norm of u over [0, t].
// Outputs: "integral" = x and "norm" = sqrt(x), both without feedthrough.
class Quadrature final : public Block {
 public:
  static constexpr int kIntegral = 0, kNorm = 1;  // outputs

  explicit Quadrature(int width);
  void outputs(const Context& ctx) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
};

}  // namespace flotilla::blocks

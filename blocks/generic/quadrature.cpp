#include "blocks/generic/quadrature.hpp"

#include <algorithm>
#include <cmath>

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Quadrature::Quadrature(int width) {
  declare_input("u", width);
  declare_output("integral", 1, false);
  declare_output("norm", 1, false);
  declare_continuous_state(1);
  declare_state_coupling(StateCoupling::kNone);
}

void Quadrature::outputs(const Context& ctx) const {
  const double x = ctx.state()[0];
  ctx.output(kIntegral)[0] = x;
  // x never decreases from 0; clamp an integration error's tiny negative excursion.
  ctx.output(kNorm)[0] = std::sqrt(std::max(x, 0.0));
}

void Quadrature::derivatives(const Context& ctx, VectorMap xdot) const {
  xdot[0] = ctx.input(0).squaredNorm();
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(quadrature, {
  .name = "Quadrature",
  .category = "continuous",
  .summary = "x_dot = ||u||^2; outputs the integral x and the L2 norm sqrt(x)",
  .params = {{"width", "integer", "1", "the width of u"}},
  .inputs = {{"u", "width", "the signal whose squared norm is integrated"}},
  .outputs = {{"integral", "1", "x = integral of ||u||^2 from 0 (no feedthrough)"},
              {"norm", "1", "sqrt(x), the truncated L2 norm of u (no feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<Quadrature>(p.width("width", 1));
  },
})
// clang-format on

}  // namespace flotilla::blocks

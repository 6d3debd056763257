#include "blocks/control/dsc_filter.hpp"

#include <string>
#include <vector>

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
double checked_inverse(double gamma) {
  control::detail::require_positive("gamma", gamma);
  return 1.0 / gamma;
}
}  // namespace

DscFilter::DscFilter(double gamma, int width) : inverse_gamma_(checked_inverse(gamma)) {
  if (width < 1) throw DiagramError("width must be >= 1, got " + std::to_string(width));
  declare_input("alpha", width);
  declare_output("nu_r", width, false);
  declare_output("nu_r_dot", width, std::vector<int>{kAlpha});
  declare_outputs_per_port();
  declare_continuous_state(width);
  declare_state_coupling(StateCoupling::kDiagonal);
  declare_initial_state_from_inputs();
}

void DscFilter::output(const Context& ctx, int port) const {
  if (port == kNuR)
    ctx.output(kNuR) = ctx.state();
  else  // (12): nu_r_dot = (alpha - nu_r) / gamma
    ctx.output(kNuRDot) = inverse_gamma_ * (ctx.input(kAlpha) - ctx.state());
}

void DscFilter::derivatives(const Context& ctx, VectorMap xdot) const {
  xdot = inverse_gamma_ * (ctx.input(kAlpha) - ctx.state());  // (12)
}

void DscFilter::initial_conditions(const Context& ctx, VectorMap x0, VectorMap) const {
  x0 = ctx.input(kAlpha);  // nu_r(0) = alpha(0), (12)
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(dsc_filter, {
  .name = "DscFilter",
  .category = "control",
  .summary = "DSC filter (12): gamma nu_r_dot = alpha - nu_r, nu_r(0) = alpha(0)",
  .params = {{"gamma", "number", "", "the time constant gamma_i1 > 0"},
             {"width", "integer", "3", "the width of alpha"}},
  .inputs = {{"alpha", "width", "the virtual law alpha_i1 (11)"}},
  .outputs = {{"nu_r", "width", "the filtered virtual velocity nu_ir (the state; no "
                                "feedthrough)"},
              {"nu_r_dot", "width", "(alpha - nu_r) / gamma (direct feedthrough on alpha)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<DscFilter>(p.scalar("gamma"), p.width("width", 3));
  },
})
// clang-format on

}  // namespace flotilla::blocks

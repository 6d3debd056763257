#include "blocks/generic/integrator.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Integrator::Integrator(Eigen::VectorXd initial_condition)
    : initial_condition_(std::move(initial_condition)) {
  const int n = static_cast<int>(initial_condition_.size());
  declare_input("u", n);
  declare_output("y", n, false);
  declare_continuous_state(n);
  declare_state_coupling(StateCoupling::kNone);
}

void Integrator::outputs(const Context& ctx) const {
  ctx.output(0) = ctx.state();
}

void Integrator::derivatives(const Context& ctx, VectorMap xdot) const {
  xdot = ctx.input(0);
}

void Integrator::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(integrator, {
  .name = "Integrator",
  .category = "continuous",
  .summary = "x_dot = u, y = x",
  .params = {{"initial_condition", "vector", "0", "x(0); its length sets the width"},
             {"width", "integer", "1", "width when initial_condition is a number or absent"}},
  .inputs = {{"u", "width", "the derivative"}},
  .outputs = {{"y", "width", "the state x (no feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const int width = p.width("width", 1);
    if (!p.has("initial_condition"))
      return std::make_unique<Integrator>(Eigen::VectorXd::Zero(width));
    if (p.raw("initial_condition").is_number())
      return std::make_unique<Integrator>(p.vector("initial_condition", width));
    if (p.has("width")) return std::make_unique<Integrator>(p.vector("initial_condition", width));
    return std::make_unique<Integrator>(p.vector("initial_condition"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

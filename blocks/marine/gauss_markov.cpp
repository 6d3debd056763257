#include "blocks/marine/gauss_markov.hpp"

#include <cmath>

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

GaussMarkov::GaussMarkov(double time_constant, Eigen::VectorXd initial_condition)
    : inverse_time_constant_(detail::inverse_of_time_constant(time_constant)),
      initial_condition_(std::move(initial_condition)) {
  const int n = static_cast<int>(initial_condition_.size());
  if (n < 1) throw DiagramError("initial_condition must have at least one entry");
  if (!initial_condition_.allFinite()) throw DiagramError("initial_condition must be finite");
  declare_input("w", n);
  declare_output("b", n, false);
  declare_continuous_state(n);
  declare_state_coupling(StateCoupling::kDiagonal);
}

void GaussMarkov::outputs(const Context& ctx) const {
  ctx.output(0) = ctx.state();
}

void GaussMarkov::derivatives(const Context& ctx, VectorMap xdot) const {
  // Section 2: b_dot = -b / T + w.
  xdot = ctx.input(0) - inverse_time_constant_ * ctx.state();
}

void GaussMarkov::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(gauss_markov, {
  .name = "GaussMarkov",
  .category = "marine",
  .summary = "b_dot = -b / T + w, first-order Gauss-Markov disturbance (tau_w = b)",
  .params = {{"time_constant", "number", "", "the time constant T > 0"},
             {"initial_condition", "vector", "0", "b(0); an array's length sets the width"},
             {"width", "integer", "3", "width when initial_condition is a number or absent"}},
  .inputs = {{"w", "width", "the driving white noise"}},
  .outputs = {{"b", "width", "the process b (the state, no feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const double T = p.scalar("time_constant");
    int width = 3;
    if (p.has("width"))
      width = p.width("width");
    else if (p.has("initial_condition") && p.raw("initial_condition").is_array())
      width = static_cast<int>(p.vector("initial_condition").size());
    if (!p.has("initial_condition"))
      return std::make_unique<GaussMarkov>(T, Eigen::VectorXd::Zero(width));
    return std::make_unique<GaussMarkov>(T, p.vector("initial_condition", width));
  },
})
// clang-format on

}  // namespace flotilla::blocks

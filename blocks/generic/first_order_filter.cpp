#include "blocks/generic/first_order_filter.hpp"

#include <cmath>

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

FirstOrderFilter::FirstOrderFilter(double time_constant, Eigen::VectorXd initial_condition)
    : inverse_time_constant_(detail::inverse_of_time_constant(time_constant)),
      initial_condition_(std::move(initial_condition)),
      start_at_input_(false) {
  const int n = static_cast<int>(initial_condition_.size());
  declare_input("u", n);
  declare_output("y", n, false);
  declare_continuous_state(n);
  declare_state_coupling(StateCoupling::kDiagonal);
}

FirstOrderFilter::FirstOrderFilter(double time_constant, int width, bool start_at_input)
    : inverse_time_constant_(detail::inverse_of_time_constant(time_constant)),
      start_at_input_(start_at_input) {
  if (width < 1) throw DiagramError("width must be >= 1, got " + std::to_string(width));
  initial_condition_ = Eigen::VectorXd::Zero(width);
  declare_input("u", width);
  declare_output("y", width, false);
  declare_continuous_state(width);
  declare_state_coupling(StateCoupling::kDiagonal);
  if (start_at_input_) declare_initial_state_from_inputs();
}

void FirstOrderFilter::outputs(const Context& ctx) const {
  ctx.output(0) = ctx.state();
}

void FirstOrderFilter::derivatives(const Context& ctx, VectorMap xdot) const {
  xdot = inverse_time_constant_ * (ctx.input(0) - ctx.state());
}

void FirstOrderFilter::initial_conditions(const Context& ctx, VectorMap x0, VectorMap) const {
  if (start_at_input_)
    x0 = ctx.input(0);
  else
    x0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(first_order_filter, {
  .name = "FirstOrderFilter",
  .category = "continuous",
  .summary = "T x_dot = u - x, y = x (first-order low-pass, unit gain)",
  .params = {{"time_constant", "number", "", "the time constant T > 0"},
             {"initial_condition", "vector", "0", "x(0); its length sets the width"},
             {"width", "integer", "1", "width when initial_condition is a number or absent"},
             {"start_at_input", "boolean", "false",
              "x(0) = u(0) instead of initial_condition (which is then not allowed)"}},
  .inputs = {{"u", "width", "input"}},
  .outputs = {{"y", "width", "the filtered input x (no feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const double T = p.scalar("time_constant");
    const int width = detail::broadcast_width(p, {"initial_condition"});
    if (p.boolean("start_at_input", false)) {
      if (p.has("initial_condition"))
        throw p.error("initial_condition",
                      "not allowed with start_at_input: true (x(0) = u(0))");
      return std::make_unique<FirstOrderFilter>(T, width, true);
    }
    if (!p.has("initial_condition"))
      return std::make_unique<FirstOrderFilter>(T, width, false);
    return std::make_unique<FirstOrderFilter>(T, p.vector("initial_condition", width));
  },
})
// clang-format on

}  // namespace flotilla::blocks

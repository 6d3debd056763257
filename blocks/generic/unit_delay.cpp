#include "blocks/generic/unit_delay.hpp"

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

UnitDelay::UnitDelay(SampleTime sample_time, Eigen::VectorXd initial_condition)
    : initial_condition_(std::move(initial_condition)) {
  const int n = static_cast<int>(initial_condition_.size());
  declare_input("u", n);
  declare_output("y", n, false);
  declare_discrete_state(n, sample_time);
}

void UnitDelay::outputs(const Context& ctx) const {
  ctx.output(0) = ctx.discrete_state();
}

void UnitDelay::update(const Context& ctx, VectorMap xd_next) const {
  xd_next = ctx.input(0);
}

void UnitDelay::initial_conditions(const Context&, VectorMap, VectorMap xd0) const {
  xd0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(unit_delay, {
  .name = "UnitDelay",
  .category = "discrete",
  .summary = "y(t_k) = u(t_{k-1}): one sample of delay",
  .params = {{"sample_time", "number | [period, offset]", "", "the sample time"},
             {"initial_condition", "vector", "0", "y(t_0); its length sets the width"},
             {"width", "integer", "1", "width when initial_condition is a number or absent"}},
  .inputs = {{"u", "width", "input"}},
  .outputs = {{"y", "width", "u one sample earlier (no feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const int width = detail::broadcast_width(p, {"initial_condition"});
    return std::make_unique<UnitDelay>(p.sample_time("sample_time"),
                                       p.has("initial_condition")
                                           ? p.vector("initial_condition", width)
                                           : Eigen::VectorXd::Zero(width));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/generic/zero_order_hold.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

ZeroOrderHold::ZeroOrderHold(SampleTime sample_time, int width) {
  declare_input("u", width);
  declare_output("y", width, true);
  declare_discrete_state(0, sample_time);
}

void ZeroOrderHold::outputs(const Context& ctx) const {
  ctx.output(0) = ctx.input(0);
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(zero_order_hold, {
  .name = "ZeroOrderHold",
  .category = "discrete",
  .summary = "y = u sampled at each hit t_k = offset + k period, held until the next",
  .params = {{"sample_time", "number | [period, offset]", "", "the sample time"},
             {"width", "integer", "1", "the width of u and y"}},
  .inputs = {{"u", "width", "the signal to sample"}},
  .outputs = {{"y", "width", "u(t_k), held (direct feedthrough at the hits)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<ZeroOrderHold>(p.sample_time("sample_time"),
                                           p.width("width", 1));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/generic/clock.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Clock::Clock() {
  declare_output("y", 1, false);
}

void Clock::outputs(const Context& ctx) const {
  ctx.output(0)[0] = ctx.time();
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(clock, {
  .name = "Clock",
  .category = "sources",
  .summary = "y = t",
  .params = {},
  .inputs = {},
  .outputs = {{"y", "1", "the simulation time t"}},
  .make = [](const Params&) -> std::unique_ptr<Block> {
    return std::make_unique<Clock>();
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/generic/mux.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Mux::Mux(const std::vector<int>& widths) {
  if (widths.empty()) throw DiagramError("widths must list at least one input width");
  int total = 0;
  for (std::size_t i = 0; i < widths.size(); ++i) {
    declare_input("u" + std::to_string(i + 1), widths[i]);
    total += widths[i];
  }
  declare_output("y", total, true);
}

void Mux::outputs(const Context& ctx) const {
  VectorMap y = ctx.output(0);
  Eigen::Index offset = 0;
  for (int i = 0; i < ctx.num_inputs(); ++i) {
    const ConstVectorMap u = ctx.input(i);
    y.segment(offset, u.size()) = u;
    offset += u.size();
  }
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(mux, {
  .name = "Mux",
  .category = "math",
  .summary = "y = [u1; u2; ...], the concatenation of the inputs",
  .params = {{"widths", "array of integers", "", "the width of each input, e.g. [3, 1]"}},
  .inputs = {{"u1, u2, ...", "widths[i]", "the parts, one per entry of widths"}},
  .outputs = {{"y", "sum of widths", "the inputs stacked in order (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<Mux>(p.widths("widths"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

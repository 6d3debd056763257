#include "blocks/generic/demux.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Demux::Demux(const std::vector<int>& widths) {
  if (widths.empty()) throw DiagramError("widths must list at least one output width");
  int total = 0;
  for (int w : widths) {
    if (w < 1) throw DiagramError("every output width must be >= 1, got " + std::to_string(w));
    total += w;
  }
  declare_input("u", total);
  for (std::size_t i = 0; i < widths.size(); ++i)
    declare_output("y" + std::to_string(i + 1), widths[i], true);
}

void Demux::outputs(const Context& ctx) const {
  const ConstVectorMap u = ctx.input(0);
  Eigen::Index offset = 0;
  for (int i = 0; i < ctx.num_outputs(); ++i) {
    VectorMap y = ctx.output(i);
    y = u.segment(offset, y.size());
    offset += y.size();
  }
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(demux, {
  .name = "Demux",
  .category = "math",
  .summary = "[y1; y2; ...] = u, u split into parts",
  .params = {{"widths", "array of integers", "", "the width of each output, e.g. [3, 1]"}},
  .inputs = {{"u", "sum of widths", "the signal to split"}},
  .outputs = {{"y1, y2, ...", "widths[i]", "consecutive parts of u (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<Demux>(p.widths("widths"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

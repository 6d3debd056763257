#include "blocks/generic/selector.hpp"

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Selector::Selector(std::vector<int> indices, int width) : indices_(std::move(indices)) {
  if (indices_.empty()) throw DiagramError("indices must list at least one index");
  for (int i : indices_)
    if (i < 0 || i >= width)
      throw DiagramError("index " + std::to_string(i) + " is out of range for u of width " +
                         std::to_string(width) + " (indices are 0-based, in [0, " +
                         std::to_string(width - 1) + "])");
  declare_input("u", width);
  declare_output("y", static_cast<int>(indices_.size()), true);
}

void Selector::outputs(const Context& ctx) const {
  const ConstVectorMap u = ctx.input(0);
  VectorMap y = ctx.output(0);
  for (std::size_t i = 0; i < indices_.size(); ++i)
    y[static_cast<Eigen::Index>(i)] = u[indices_[i]];
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(selector, {
  .name = "Selector",
  .category = "math",
  .summary = "y = u[indices], 0-based",
  .params = {{"indices", "array of integers", "", "0-based indices into u, e.g. [0, 2]"},
             {"width", "integer", "", "the width of u"}},
  .inputs = {{"u", "width", "the signal to select from"}},
  .outputs = {{"y", "number of indices", "the selected elements (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<Selector>(detail::index_list(p, "indices"),
                                      p.width("width"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

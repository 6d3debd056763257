#include "blocks/generic/norm.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Norm::Norm(int width) {
  if (width < 1) throw DiagramError("width must be >= 1, got " + std::to_string(width));
  declare_input("u", width);
  declare_output("y", 1, true);
}

void Norm::outputs(const Context& ctx) const {
  ctx.output(0)[0] = ctx.input(0).norm();
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(norm, {
  .name = "Norm",
  .category = "math",
  .summary = "y = ||u||_2 (Euclidean norm)",
  .params = {{"width", "integer", "1", "the width of u"}},
  .inputs = {{"u", "width", "input"}},
  .outputs = {{"y", "1", "the Euclidean norm of u"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<Norm>(p.width("width", 1));
  },
})
// clang-format on

}  // namespace flotilla::blocks

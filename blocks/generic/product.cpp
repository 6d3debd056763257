#include "blocks/generic/product.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Product::Product(int inputs, int width) {
  if (inputs < 1)
    throw DiagramError("the number of inputs must be >= 1, got " + std::to_string(inputs));
  for (int i = 0; i < inputs; ++i) declare_input("u" + std::to_string(i + 1), width);
  declare_output("y", width, true);
}

void Product::outputs(const Context& ctx) const {
  VectorMap y = ctx.output(0);
  y = ctx.input(0);
  for (int i = 1; i < ctx.num_inputs(); ++i) y.array() *= ctx.input(i).array();
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(product, {
  .name = "Product",
  .category = "math",
  .summary = "y = u1 .* u2 .* ... (element-wise)",
  .params = {{"inputs", "integer", "2", "the number of inputs"},
             {"width", "integer", "1", "width of every input and of y"}},
  .inputs = {{"u1, u2, ...", "width", "the factors"}},
  .outputs = {{"y", "width", "the element-wise product (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const std::int64_t n = p.integer("inputs", 2);
    if (n < 1 || n > 1024)
      throw p.error("inputs", "expected an integer in [1, 1024], got " + std::to_string(n));
    return std::make_unique<Product>(static_cast<int>(n), p.width("width", 1));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/generic/sum.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Sum::Sum(const std::string& signs, int width) : signs_(signs) {
  if (signs.empty())
    throw DiagramError("signs must have one '+' or '-' per input, e.g. \"+-\", got \"\"");
  for (char c : signs)
    if (c != '+' && c != '-')
      throw DiagramError("signs must contain only '+' and '-', one per input, got \"" + signs +
                         "\"");
  for (std::size_t i = 0; i < signs_.size(); ++i) declare_input("u" + std::to_string(i + 1), width);
  declare_output("y", width, true);
}

// A sign is exactly +-1, so y - u is y + (-1) u to the last bit (a NaN too: the sum keeps
// the NaN operand). The first term keeps the product, which keeps a NaN's sign where the
// negation would flip it.
void Sum::outputs(const Context& ctx) const {
  VectorMap y = ctx.output(0);
  y = (negative(0) ? -1.0 : 1.0) * ctx.input(0);
  for (std::size_t i = 1; i < signs_.size(); ++i) {
    if (negative(i))
      y -= ctx.input(static_cast<int>(i));
    else
      y += ctx.input(static_cast<int>(i));
  }
}

std::optional<SignedSum> Sum::signed_sum() const {
  return SignedSum{negative(0) ? -1.0 : 1.0, std::string_view(signs_).substr(1)};
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(sum, {
  .name = "Sum",
  .category = "math",
  .summary = "y = s1 u1 + s2 u2 + ..., with signs such as \"+-+\"",
  .params = {{"signs", "string", "++",
              "one '+' or '-' per input; its length is the number of inputs"},
             {"width", "integer", "1", "width of every input and of y"}},
  .inputs = {{"u1, u2, ...", "width", "the terms, one per character of signs"}},
  .outputs = {{"y", "width", "the signed sum (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<Sum>(p.string("signs", "++"),
                                 p.width("width", 1));
  },
})
// clang-format on

}  // namespace flotilla::blocks

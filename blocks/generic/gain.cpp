#include "blocks/generic/gain.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Gain::Gain(Eigen::MatrixXd gain) : matrix_(std::move(gain)) {
  declare_input("u", static_cast<int>(matrix_.cols()));
  declare_output("y", static_cast<int>(matrix_.rows()), true);
}

Gain::Gain(double gain, int width) : scalar_(gain) {
  declare_input("u", width);
  declare_output("y", width, true);
}

void Gain::outputs(const Context& ctx) const {
  if (matrix_.size() == 0)
    ctx.output(0) = scalar_ * ctx.input(0);
  else
    ctx.output(0).noalias() = matrix_ * ctx.input(0);
}

std::optional<SignedSum> Gain::signed_sum() const {
  if (matrix_.size() != 0) return std::nullopt;
  return SignedSum{scalar_, {}};
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(gain, {
  .name = "Gain",
  .category = "math",
  .summary = "y = K u, with K a number (element-wise) or a matrix",
  .params = {{"gain", "number | matrix", "", "the gain K"},
             {"width", "integer", "1", "width of u and y when K is a number"}},
  .inputs = {{"u", "width, or columns of K", "input"}},
  .outputs = {{"y", "width, or rows of K", "K u (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    if (p.raw("gain").is_number())
      return std::make_unique<Gain>(p.scalar("gain"), p.width("width", 1));
    if (p.has("width")) throw p.error("width", "only allowed when the gain is a number");
    return std::make_unique<Gain>(p.matrix("gain"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/generic/constant.hpp"

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Constant::Constant(Eigen::VectorXd value) : value_(std::move(value)) {
  declare_output("y", static_cast<int>(value_.size()), false);
}

void Constant::outputs(const Context& ctx) const {
  ctx.output(0) = value_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(constant, {
  .name = "Constant",
  .category = "sources",
  .summary = "y = value",
  .params = {{"value", "vector", "",
              "the constant output; its length sets the width"},
             {"width", "integer", "length of value",
              "width when value is a number to repeat"}},
  .inputs = {},
  .outputs = {{"y", "width", "value"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<Constant>(p.vector(
        "value", detail::broadcast_width(p, {"value"})));
  },
})
// clang-format on

}  // namespace flotilla::blocks

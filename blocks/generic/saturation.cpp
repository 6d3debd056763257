#include "blocks/generic/saturation.hpp"

#include <limits>

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Saturation::Saturation(Eigen::VectorXd lower, Eigen::VectorXd upper)
    : lower_(std::move(lower)), upper_(std::move(upper)) {
  if (lower_.size() != upper_.size())
    throw DiagramError("lower and upper must have the same length, got " +
                       std::to_string(lower_.size()) + " and " + std::to_string(upper_.size()));
  for (Eigen::Index i = 0; i < lower_.size(); ++i)
    if (!(lower_[i] <= upper_[i]))
      throw DiagramError("expected lower <= upper, got lower[" + std::to_string(i) +
                         "] = " + detail::format_number(lower_[i]) + " > upper[" +
                         std::to_string(i) + "] = " + detail::format_number(upper_[i]));
  declare_input("u", static_cast<int>(lower_.size()));
  declare_output("y", static_cast<int>(lower_.size()), true);
}

void Saturation::outputs(const Context& ctx) const {
  ctx.output(0) = ctx.input(0).cwiseMax(lower_).cwiseMin(upper_);
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(saturation, {
  .name = "Saturation",
  .category = "math",
  .summary = "y = min(max(u, lower), upper), element-wise",
  .params = {{"lower", "vector", "-infinity", "lower bound (omit for none)"},
             {"upper", "vector", "+infinity", "upper bound (omit for none)"},
             {"width", "integer", "longest of lower, upper",
              "width when the bounds are numbers to repeat"}},
  .inputs = {{"u", "width", "input"}},
  .outputs = {{"y", "width", "u clamped to [lower, upper] (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const int width = detail::broadcast_width(p, {"lower", "upper"});
    return std::make_unique<Saturation>(
        p.has("lower") ? p.vector("lower", width) : Eigen::VectorXd::Constant(width, -inf),
        p.has("upper") ? p.vector("upper", width) : Eigen::VectorXd::Constant(width, inf));
  },
})
// clang-format on

}  // namespace flotilla::blocks

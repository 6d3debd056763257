#include "blocks/generic/sine.hpp"

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Sine::Sine(Eigen::VectorXd amplitude, Eigen::VectorXd frequency, Eigen::VectorXd phase,
           Eigen::VectorXd bias)
    : amplitude_(std::move(amplitude)),
      frequency_(std::move(frequency)),
      phase_(std::move(phase)),
      bias_(std::move(bias)) {
  const auto n = amplitude_.size();
  if (frequency_.size() != n || phase_.size() != n || bias_.size() != n)
    throw DiagramError("amplitude, frequency, phase and bias must have the same length, got " +
                       std::to_string(n) + ", " + std::to_string(frequency_.size()) + ", " +
                       std::to_string(phase_.size()) + " and " + std::to_string(bias_.size()));
  declare_output("y", static_cast<int>(n), false);
}

void Sine::outputs(const Context& ctx) const {
  ctx.output(0).array() = bias_ + amplitude_ * (frequency_ * ctx.time() + phase_).sin();
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(sine, {
  .name = "Sine",
  .category = "sources",
  .summary = "y = bias + amplitude * sin(frequency * t + phase), element-wise",
  .params = {{"amplitude", "vector", "1", "amplitude"},
             {"frequency", "vector", "1", "angular frequency, rad/s"},
             {"phase", "vector", "0", "phase at t = 0, rad"},
             {"bias", "vector", "0", "offset added to the sine"},
             {"width", "integer", "longest of the four",
              "width when all four are numbers to repeat"}},
  .inputs = {},
  .outputs = {{"y", "width", "the sine"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const int width = detail::broadcast_width(p, {"amplitude", "frequency", "phase", "bias"});
    auto get = [&](const char* key, double fallback) -> Eigen::VectorXd {
      return p.has(key) ? p.vector(key, width) : Eigen::VectorXd::Constant(width, fallback);
    };
    return std::make_unique<Sine>(get("amplitude", 1.0), get("frequency", 1.0),
                                  get("phase", 0.0), get("bias", 0.0));
  },
})
// clang-format on

}  // namespace flotilla::blocks

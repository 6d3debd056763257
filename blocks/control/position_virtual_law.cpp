#include "blocks/control/position_virtual_law.hpp"

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
constexpr int kZ1 = 0;
constexpr int kOmegaHat = 1;

Eigen::Vector3d checked_k1_over_a_d(const Eigen::Vector3d& k1, double a_d) {
  control::detail::require_positive_entries("k1", k1);
  control::detail::require_positive("a_d", a_d);
  return k1 / a_d;
}
}  // namespace

PositionVirtualLaw::PositionVirtualLaw(const Eigen::Vector3d& k1, double a_d)
    : k1_over_a_d_(checked_k1_over_a_d(k1, a_d)) {
  declare_input("z1", 3);
  declare_input("omega_hat", 3);
  declare_output("alpha", 3, true);
}

void PositionVirtualLaw::outputs(const Context& ctx) const {
  // (54): alpha_i2 = -k_i1 z_i1 / a_id + omega_hat
  ctx.output(0) = ctx.input(kOmegaHat) - k1_over_a_d_.cwiseProduct(Eigen::Vector3d(ctx.input(kZ1)));
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(position_virtual_law, {
  .name = "PositionVirtualLaw",
  .category = "control",
  .summary = "virtual law (54): alpha = -k1 z1 / a_d + omega_hat",
  .params = {{"k1", "vector", "", "the diagonal of k_i1 (3 entries > 0; a number: all equal)"},
             {"a_d", "number", "", "a_id = d_i + a_i0 > 0 (the vessel's in-degree plus a_i0)"}},
  .inputs = {{"z1", "3", "the surface error z_i1 (6)"},
             {"omega_hat", "3", "the estimate omega_hat of (53) (ZPredictor)"}},
  .outputs = {{"alpha", "3", "the virtual velocity alpha_i2 (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<PositionVirtualLaw>(control::detail::vector3_param(p, "k1"),
                                                p.scalar("a_d"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

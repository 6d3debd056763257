#include "blocks/control/virtual_law.hpp"

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
void check_gains(const Eigen::Vector3d& k1, double a_d) {
  control::detail::require_positive_entries("k1", k1);
  control::detail::require_positive("a_d", a_d);
}
}  // namespace

// (11) divides by a_id through its inverse, s = 1 / a_id and k_i1 s.
VirtualLaw::VirtualLaw(const Eigen::Vector3d& k1, double a_d)
    : VirtualLaw(
          [&] {
            check_gains(k1, a_d);
            const double inverse_a_d = 1.0 / a_d;
            return Gains{k1 * inverse_a_d, inverse_a_d};
          }(),
          "feedforward") {}

// (54) divides k_i1 by a_id and adds omega_hat as it is (s = 1).
PositionVirtualLaw::PositionVirtualLaw(const Eigen::Vector3d& k1, double a_d)
    : VirtualLaw(
          [&] {
            check_gains(k1, a_d);
            return Gains{k1 / a_d, 1.0};
          }(),
          "omega_hat") {}

VirtualLaw::VirtualLaw(const Gains& gains, const char* feedforward_input)
    : k1_over_a_d_(gains.k1_over_a_d), feedforward_scale_(gains.feedforward_scale) {
  declare_input("z1", 3);
  declare_input(feedforward_input, 3);
  declare_output("alpha", 3, true);
}

void VirtualLaw::outputs(const Context& ctx) const {
  // (11): alpha_i1 = (-k_i1 z_i1 + feed-forward) / a_id, as feed-forward / a_id - k_i1 / a_id z_i1;
  // (54): alpha_i2 = -k_i1 z_i1 / a_id + omega_hat (s = 1: 1 * omega_hat is omega_hat exactly).
  ctx.output(kAlpha) = feedforward_scale_ * ctx.input(kFeedforward) -
                       k1_over_a_d_.cwiseProduct(Eigen::Vector3d(ctx.input(kZ1)));
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(virtual_law, {
  .name = "VirtualLaw",
  .category = "control",
  .summary = "virtual law (11): alpha = (-k1 z1 + feedforward) / a_d",
  .params = {{"k1", "vector", "", "the diagonal of k_i1 (3 entries > 0; a number: all equal)"},
             {"a_d", "number", "", "a_id = d_i + a_i0 > 0 (the vessel's in-degree plus a_i0)"}},
  .inputs = {{"z1", "3", "the surface error z_i1 (6)"},
             {"feedforward", "3", "sum_j a_ij R_i^T R_j nu_j + a_i0 R_i^T eta0_dot "
                                  "(NeighborFeedforward)"}},
  .outputs = {{"alpha", "3", "the virtual velocity alpha_i1 (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<VirtualLaw>(control::detail::vector3_param(p, "k1"),
                                        p.scalar("a_d"));
  },
})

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

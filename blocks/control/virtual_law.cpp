#include "blocks/control/virtual_law.hpp"

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
constexpr int kZ1 = 0;
constexpr int kFeedforward = 1;

double checked_inverse_a_d(const Eigen::Vector3d& k1, double a_d) {
  control::detail::require_positive_entries("k1", k1);
  control::detail::require_positive("a_d", a_d);
  return 1.0 / a_d;
}
}  // namespace

VirtualLaw::VirtualLaw(const Eigen::Vector3d& k1, double a_d)
    : inverse_a_d_(checked_inverse_a_d(k1, a_d)) {
  k1_over_a_d_ = k1 * inverse_a_d_;
  declare_input("z1", 3);
  declare_input("feedforward", 3);
  declare_output("alpha", 3, true);
}

void VirtualLaw::outputs(const Context& ctx) const {
  // (11): alpha_i1 = (-k_i1 z_i1 + feed-forward) / a_id
  ctx.output(0) = inverse_a_d_ * ctx.input(kFeedforward) -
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
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/control/kinetic_law.hpp"

#include <vector>

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

KineticLaw::KineticLaw(const Eigen::Vector3d& k2, const Eigen::Matrix3d& M) : k2_(k2), M_(M) {
  control::detail::require_positive_entries("k2", k2_);
  control::detail::require_finite("M", M_);
  declare_input("nu", 3);
  declare_input("nu_r", 3);
  declare_input("nu_r_dot", 3);
  declare_input("estimate", 3);
  declare_output("tau", 3, true);
  declare_output("z2", 3, std::vector<int>{kNu, kNuR});
  declare_outputs_per_port();
}

void KineticLaw::output(const Context& ctx, int port) const {
  const Eigen::Vector3d z2 = ctx.input(kNu) - ctx.input(kNuR);  // (13)
  if (port == kZ2) {
    ctx.output(kZ2) = z2;
    return;
  }
  // (17): tau = -k_i2 z_i2 + M nu_ir_dot + W_hat^T phi
  VectorMap tau = ctx.output(kTau);
  tau.noalias() = M_ * Eigen::Vector3d(ctx.input(kNuRDot));
  tau += ctx.input(kEstimate) - k2_.cwiseProduct(z2);
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(kinetic_law, {
  .name = "KineticLaw",
  .category = "control",
  .summary = "kinetic law (17): tau = -k2 z2 + M nu_r_dot + estimate, z2 = nu - nu_r (13)",
  .params = {{"k2", "vector", "", "the diagonal of k_i2 (3 entries > 0; a number: all equal)"},
             {"M", "matrix", "", "the 3x3 inertia matrix M"}},
  .inputs = {{"nu", "3", "the vessel's velocity nu_i"},
             {"nu_r", "3", "the filtered virtual velocity nu_ir (DscFilter)"},
             {"nu_r_dot", "3", "its derivative (alpha - nu_r) / gamma (DscFilter)"},
             {"estimate", "3", "W_hat^T phi, the learned uncertainty (AdaptiveWeights)"}},
  .outputs = {{"tau", "3", "the control force tau_i (direct feedthrough)"},
              {"z2", "3", "the second surface z_i2 = nu - nu_r (direct feedthrough on nu and "
                          "nu_r)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<KineticLaw>(control::detail::vector3_param(p, "k2"),
                                        control::detail::matrix3_param(p, "M"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

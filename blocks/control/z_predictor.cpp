#include "blocks/control/z_predictor.hpp"

#include <vector>

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
// The checks run before any member is initialised from the values.
double checked_a_d(double a_d, const Eigen::Vector3d& h2, const Eigen::Vector3d& k1,
                   double gamma_omega, double leakage) {
  control::detail::require_positive("a_d", a_d);
  control::detail::require_positive_entries("h2", h2);
  control::detail::require_positive_entries("k1", k1);
  control::detail::require_positive("gamma_omega", gamma_omega);
  control::detail::require_nonnegative("leakage", leakage);
  return a_d;
}
}  // namespace

ZPredictor::ZPredictor(double a_d, const Eigen::Vector3d& h2, const Eigen::Vector3d& k1,
                       double gamma_omega, double leakage)
    : a_d_(checked_a_d(a_d, h2, k1, gamma_omega, leakage)),
      injection_(h2 + k1),
      gamma_omega_(gamma_omega),
      leakage_(leakage) {
  declare_input("z1", 3);
  declare_input("nu", 3);
  declare_output("omega_hat", 3, false);
  declare_output("z_hat", 3, false);
  declare_output("z_tilde", 3, std::vector<int>{kZ1});
  declare_outputs_per_port();
  declare_continuous_state(6);
  declare_initial_state_from_inputs();
}

void ZPredictor::output(const Context& ctx, int port) const {
  const ConstVectorMap x = ctx.state();
  if (port == kOmegaHat)
    ctx.output(kOmegaHat) = x.segment<3>(3);
  else if (port == kZHat)
    ctx.output(kZHat) = x.segment<3>(0);
  else
    ctx.output(kZTilde) = x.segment<3>(0) - ctx.input(kZ1);  // z_tilde = z_hat - z_i1
}

void ZPredictor::derivatives(const Context& ctx, VectorMap xdot) const {
  const ConstVectorMap x = ctx.state();
  const Eigen::Vector3d z_hat = x.segment<3>(0);
  const Eigen::Vector3d omega_hat = x.segment<3>(3);
  const Eigen::Vector3d nu = ctx.input(kNu);
  const Eigen::Vector3d z_tilde = z_hat - ctx.input(kZ1);
  const double r = nu[2];
  // S z_hat = [-z_hat[1], z_hat[0], 0], S = [[0, -1, 0], [1, 0, 0], [0, 0, 0]]
  const Eigen::Vector3d S_z_hat(-z_hat[1], z_hat[0], 0.0);
  // (52): z_hat_dot = -r_i S z_hat + a_id (nu_i - omega_hat) - (h_i2 + k_i1) z_tilde
  xdot.segment<3>(0) = -r * S_z_hat + a_d_ * (nu - omega_hat) - injection_.cwiseProduct(z_tilde);
  // (53): omega_hat_dot = Gamma_omega (a_id z_tilde - k_omega omega_hat)
  xdot.segment<3>(3) = gamma_omega_ * (a_d_ * z_tilde - leakage_ * omega_hat);
}

void ZPredictor::initial_conditions(const Context& ctx, VectorMap x0, VectorMap) const {
  x0.segment<3>(0) = ctx.input(kZ1);  // z_hat(0) = z_i1(0)
  x0.segment<3>(3).setZero();         // omega_hat(0) = 0
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(z_predictor, {
  .name = "ZPredictor",
  .category = "control",
  .summary = "z-predictor (52) and omega update (53): z_hat_dot = -r S z_hat + a_d (nu - "
             "omega_hat) - (h2 + k1) z_tilde, omega_hat_dot = gamma_omega (a_d z_tilde - leakage "
             "omega_hat), z_tilde = z_hat - z1, z_hat(0) = z1(0), omega_hat(0) = 0",
  .params = {{"a_d", "number", "", "a_id = d_i + a_i0 > 0 (the vessel's in-degree plus a_i0)"},
             {"h2", "vector", "", "the diagonal of h_i2 (3 entries > 0; a number: all equal)"},
             {"k1", "vector", "", "the diagonal of k_i1 (3 entries > 0; a number: all equal)"},
             {"gamma_omega", "number", "", "the adaptation gain Gamma_omega > 0"},
             {"leakage", "number", "", "the leakage k_omega >= 0"}},
  .inputs = {{"z1", "3", "the surface error z_i1 (6) (SurfaceError)"},
             {"nu", "3", "the vessel's velocity nu_i (its third entry is the yaw rate r_i)"}},
  .outputs = {{"omega_hat", "3", "the estimate omega_hat of (53) (a state; no feedthrough)"},
              {"z_hat", "3", "the predicted surface error z_hat of (52) (a state; no "
                             "feedthrough)"},
              {"z_tilde", "3", "the prediction error z_hat - z1 (direct feedthrough on z1 "
                               "only)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<ZPredictor>(p.scalar("a_d"), control::detail::vector3_param(p, "h2"),
                                        control::detail::vector3_param(p, "k1"),
                                        p.scalar("gamma_omega"), p.scalar("leakage"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

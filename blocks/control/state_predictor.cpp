#include "blocks/control/state_predictor.hpp"

#include <Eigen/LU>
#include <vector>

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
Eigen::Matrix3d checked_inverse(const Eigen::Matrix3d& M) {
  control::detail::require_finite("M", M);
  Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
  if (!lu.isInvertible()) throw DiagramError("M must be invertible (the inertia matrix)");
  return lu.inverse();
}
}  // namespace

StatePredictor::StatePredictor(const Eigen::Matrix3d& M, const Eigen::Vector3d& h,
                               const Eigen::Vector3d& k2)
    : inverse_M_(checked_inverse(M)), injection_(h + k2) {
  // h_i1 = 0 leaves the predictor damped by k_i2 (the paper's Remark 7 study scales h_i1
  // down to 0); only a negative or non-finite gain is refused.
  control::detail::require_nonnegative_entries("h", h);
  control::detail::require_positive_entries("k2", k2);
  declare_input("estimate", 3);
  declare_input("tau", 3);
  declare_input("nu", 3);
  declare_output("nu_hat", 3, false);
  declare_output("nu_tilde", 3, std::vector<int>{kNu});
  declare_outputs_per_port();
  declare_continuous_state(3);
  declare_initial_state_from_inputs();
}

void StatePredictor::output(const Context& ctx, int port) const {
  if (port == kNuHat)
    ctx.output(kNuHat) = ctx.state();
  else
    ctx.output(kNuTilde) = ctx.state() - ctx.input(kNu);  // nu_tilde = nu_hat - nu
}

void StatePredictor::derivatives(const Context& ctx, VectorMap xdot) const {
  const Eigen::Vector3d nu_tilde = ctx.state() - ctx.input(kNu);
  // (19): M nu_hat_dot = -W_hat^T phi + tau - (h_i1 + k_i2) nu_tilde
  const Eigen::Vector3d rhs =
      ctx.input(kTau) - ctx.input(kEstimate) - injection_.cwiseProduct(nu_tilde);
  xdot.noalias() = inverse_M_ * rhs;
}

void StatePredictor::initial_conditions(const Context& ctx, VectorMap x0, VectorMap) const {
  x0 = ctx.input(kNu);  // nu_hat(0) = nu(0), Remark 8
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(state_predictor, {
  .name = "StatePredictor",
  .category = "control",
  .summary = "state predictor (19): M nu_hat_dot = -estimate + tau - (h + k2) nu_tilde, "
             "nu_tilde = nu_hat - nu, nu_hat(0) = nu(0)",
  .params = {{"M", "matrix", "", "the 3x3 inertia matrix M (invertible)"},
             {"h", "vector", "", "the diagonal of h_i1 (3 entries >= 0; a number: all equal)"},
             {"k2", "vector", "", "the diagonal of k_i2 (3 entries > 0; a number: all equal)"}},
  .inputs = {{"estimate", "3", "W_hat^T phi, the learned uncertainty (AdaptiveWeights)"},
             {"tau", "3", "the control force tau_i (KineticLaw)"},
             {"nu", "3", "the vessel's velocity nu_i"}},
  .outputs = {{"nu_hat", "3", "the predicted velocity (the state; no feedthrough)"},
              {"nu_tilde", "3", "the prediction error nu_hat - nu (direct feedthrough on nu "
                                "only)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<StatePredictor>(control::detail::matrix3_param(p, "M"),
                                            control::detail::vector3_param(p, "h"),
                                            control::detail::vector3_param(p, "k2"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

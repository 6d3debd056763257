#include "blocks/marine/kinetics_3dof.hpp"

#include <Eigen/Cholesky>

#include "blocks/marine/marine_params.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

Kinetics3Dof::Kinetics3Dof(models::VesselModel model, const Eigen::Vector3d& initial_condition)
    : model_(std::move(model)),
      initial_condition_(detail::finite_3vector(initial_condition, "initial_condition")) {
  model_.validate("model");  // M symmetric positive definite, every coefficient finite
  mass_inverse_ = Eigen::LLT<Eigen::Matrix3d>(model_.M).solve(Eigen::Matrix3d::Identity());
  declare_input("tau", 3);
  declare_input("tau_w", 3);
  declare_input("eta", 3);
  declare_output("nu", 3, false);
  declare_output("f", 3, std::vector<int>{kTauW, kEta});
  declare_outputs_per_port();
  declare_continuous_state(3);
}

void Kinetics3Dof::output(const Context& ctx, int port) const {
  if (port == kNu) {
    ctx.output(kNu) = ctx.state();
    return;
  }
  // (14): f = C(nu) nu + D(nu) nu - R(psi)^T tau_w.
  const Eigen::Vector3d nu = ctx.state();
  const Eigen::Vector3d tau_w = ctx.input(kTauW);
  ctx.output(kF) = model_.lumped_uncertainty(nu, ctx.input(kEta)[2], tau_w);
}

void Kinetics3Dof::derivatives(const Context& ctx, VectorMap xdot) const {
  // (2): M nu_dot = -C(nu) nu - D(nu) nu + tau + R(psi)^T tau_w = tau - f, f of (14).
  const Eigen::Vector3d nu = ctx.state();
  const Eigen::Vector3d tau = ctx.input(kTau);
  const Eigen::Vector3d tau_w = ctx.input(kTauW);
  const Eigen::Vector3d rhs = tau - model_.lumped_uncertainty(nu, ctx.input(kEta)[2], tau_w);
  Eigen::Vector3d nu_dot;
  nu_dot.noalias() = mass_inverse_ * rhs;
  xdot = nu_dot;
}

void Kinetics3Dof::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(kinetics_3dof, {
  .name = "Kinetics3Dof",
  .category = "marine",
  .summary = "M nu_dot = -C(nu) nu - D(nu) nu + tau + R(psi)^T tau_w, 3-DOF vessel kinetics (2)",
  .params = {{"model", "object", "",
              "the vessel model: {\"M\": 3x3, \"coriolis\": {\"m11\", \"m22\", \"m23\"}, "
              "\"damping\": {\"d11\", \"d22\", \"d23\", \"d32\", \"d33\": [a, b, c]}}, "
              "as in models/cybership2.json"},
             {"initial_condition", "vector", "0", "nu(0) = [u, v, r] (3 numbers, or one for all)"}},
  .inputs = {{"tau", "3", "body-fixed control forces and moment"},
             {"tau_w", "3", "earth-fixed disturbance"},
             {"eta", "3", "the pose [x, y, psi]; only psi is read"}},
  .outputs = {{"nu", "3", "body-fixed velocity [u, v, r] (the state, no feedthrough)"},
              {"f", "3",
               "the lumped uncertainty C(nu) nu + D(nu) nu - R(psi)^T tau_w of (14) "
               "(feedthrough from tau_w and eta, not from tau)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    if (!p.has("model"))
      throw DiagramError(p.where() + ": missing parameter 'model' (expected a vessel model "
                         "object, as in models/cybership2.json)");
    models::VesselModel model =
        models::VesselModel::from_json(p.raw("model"), p.where() + "/model");
    if (!p.has("initial_condition")) return std::make_unique<Kinetics3Dof>(std::move(model));
    return std::make_unique<Kinetics3Dof>(std::move(model), p.vector("initial_condition", 3));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/marine/kinematics_3dof.hpp"

#include "blocks/marine/marine_params.hpp"
#include "framework/engine/registry.hpp"
#include "models/cybership2.hpp"

namespace flotilla::blocks {

Kinematics3Dof::Kinematics3Dof(const Eigen::Vector3d& initial_condition)
    : initial_condition_(detail::finite_3vector(initial_condition, "initial_condition")) {
  declare_input("nu", 3);
  declare_output("eta", 3, false);
  declare_continuous_state(3);
}

void Kinematics3Dof::outputs(const Context& ctx) const {
  ctx.output(kEta) = ctx.state();
}

void Kinematics3Dof::derivatives(const Context& ctx, VectorMap xdot) const {
  // (1): eta_dot = R(psi) nu.
  const Eigen::Vector3d nu = ctx.input(kNu);
  const Eigen::Matrix3d R = models::rotation(ctx.state()[2]);
  Eigen::Vector3d eta_dot;
  eta_dot.noalias() = R * nu;
  xdot = eta_dot;
}

void Kinematics3Dof::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(kinematics_3dof, {
  .name = "Kinematics3Dof",
  .category = "marine",
  .summary = "eta_dot = R(psi) nu, 3-DOF vessel kinematics (1)",
  .params = {{"initial_condition", "vector", "0",
              "eta(0) = [x, y, psi] (3 numbers, or one for all)"}},
  .inputs = {{"nu", "3", "body-fixed velocity [u, v, r]"}},
  .outputs = {{"eta", "3", "earth-fixed pose [x, y, psi] (the state, no feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    if (!p.has("initial_condition")) return std::make_unique<Kinematics3Dof>();
    return std::make_unique<Kinematics3Dof>(p.vector("initial_condition", 3));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"
#include "models/cybership2.hpp"

namespace flotilla::blocks {

// The kinetics of a 3-DOF surface vessel, (2) of the paper (docs/scenario.md, section 1):
//   M nu_dot = -C(nu) nu - D(nu) nu + tau + R(psi)^T tau_w,
// with M, C(nu) and D(nu) from a models::VesselModel, solved with M^{-1} computed once.
//
// Inputs: "tau" (3, body-fixed control forces and moment), "tau_w" (3, the earth-fixed
// disturbance) and "eta" (3, the pose; only psi = eta[2] is read).
// Outputs: "nu" (3, the state, no feedthrough) and "f" (3), the true lumped uncertainty
// f = C(nu) nu + D(nu) nu - R(psi)^T tau_w of (14), for logging; f reads tau_w and eta at
// the same instant but not tau, so the outputs are declared per port and a controller
// may read f without an algebraic loop through tau.
class Kinetics3Dof final : public Block {
 public:
  static constexpr int kTau = 0, kTauW = 1, kEta = 2;  // inputs
  static constexpr int kNu = 0, kF = 1;                // outputs

  explicit Kinetics3Dof(models::VesselModel model,
                        const Eigen::Vector3d& initial_condition = Eigen::Vector3d::Zero());
  void output(const Context& ctx, int port) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  models::VesselModel model_;
  Eigen::Matrix3d mass_inverse_;
  Eigen::Vector3d initial_condition_;
};

}  // namespace flotilla::blocks

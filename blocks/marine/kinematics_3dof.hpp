#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The kinematics of a 3-DOF surface vessel, (1) of the paper (docs/scenario.md, section 1):
//   eta_dot = R(psi) nu,  eta = [x, y, psi] earth-fixed,  nu = [u, v, r] body-fixed,
//   R(psi) = [[cos psi, -sin psi, 0], [sin psi, cos psi, 0], [0, 0, 1]].
// Input "nu" (3); output "eta" (3, the state, no feedthrough); eta(0) = initial_condition.
class Kinematics3Dof final : public Block {
 public:
  static constexpr int kNu = 0;   // input
  static constexpr int kEta = 0;  // output

  explicit Kinematics3Dof(const Eigen::Vector3d& initial_condition = Eigen::Vector3d::Zero());
  void outputs(const Context& ctx) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  Eigen::Vector3d initial_condition_;
};

}  // namespace flotilla::blocks

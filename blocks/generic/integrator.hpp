#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// x_dot = u, y = x, x(0) = initial_condition.
class Integrator final : public Block {
 public:
  explicit Integrator(Eigen::VectorXd initial_condition);
  void outputs(const Context& ctx) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  Eigen::VectorXd initial_condition_;
};

}  // namespace flotilla::blocks

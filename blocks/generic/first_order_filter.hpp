#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// T x_dot = u - x, y = x (a first-order low-pass filter with unit DC gain), element-wise.
// x(0) is either initial_condition or, when starting at the input, u(0).
class FirstOrderFilter final : public Block {
 public:
  // x(0) = initial_condition; its length sets the width.
  FirstOrderFilter(double time_constant, Eigen::VectorXd initial_condition);
  // start_at_input: x(0) = u(0) (the block then reads its inputs in initial_conditions());
  // otherwise x(0) = 0.
  FirstOrderFilter(double time_constant, int width, bool start_at_input);
  void outputs(const Context& ctx) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  double inverse_time_constant_;
  Eigen::VectorXd initial_condition_;
  bool start_at_input_;
};

}  // namespace flotilla::blocks

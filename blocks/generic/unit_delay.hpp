#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"
#include "framework/engine/sample_time.hpp"

namespace flotilla::blocks {

// At each hit t_k: y = xd, then xd_next = u, so y(t_k) = u(t_{k-1}) and
// y(t_0) = initial_condition. No feedthrough; the width is that of initial_condition.
class UnitDelay final : public Block {
 public:
  UnitDelay(SampleTime sample_time, Eigen::VectorXd initial_condition);
  void outputs(const Context& ctx) const override;
  void update(const Context& ctx, VectorMap xd_next) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  Eigen::VectorXd initial_condition_;
};

}  // namespace flotilla::blocks

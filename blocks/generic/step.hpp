#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = initial for t < step_time, final for t >= step_time. No inputs.
class Step final : public Block {
 public:
  // initial and final must have the same length, the width of y.
  Step(double step_time, Eigen::VectorXd initial, Eigen::VectorXd final_value);
  void outputs(const Context& ctx) const override;

 private:
  double step_time_;
  Eigen::VectorXd initial_;
  Eigen::VectorXd final_;
};

}  // namespace flotilla::blocks

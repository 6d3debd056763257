#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = min(max(u, lower), upper), element-wise, with lower <= upper.
class Saturation final : public Block {
 public:
  Saturation(Eigen::VectorXd lower, Eigen::VectorXd upper);
  void outputs(const Context& ctx) const override;

 private:
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace flotilla::blocks

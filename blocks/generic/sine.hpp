#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = bias + amplitude * sin(frequency * t + phase), element-wise; frequency in rad/s,
// phase in rad. No inputs. All four vectors have the width of y.
class Sine final : public Block {
 public:
  Sine(Eigen::VectorXd amplitude, Eigen::VectorXd frequency, Eigen::VectorXd phase,
       Eigen::VectorXd bias);
  void outputs(const Context& ctx) const override;

 private:
  Eigen::ArrayXd amplitude_;
  Eigen::ArrayXd frequency_;
  Eigen::ArrayXd phase_;
  Eigen::ArrayXd bias_;
};

}  // namespace flotilla::blocks

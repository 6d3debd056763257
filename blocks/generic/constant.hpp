#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = value. No inputs; the width is that of value.
class Constant final : public Block {
 public:
  explicit Constant(Eigen::VectorXd value);
  void outputs(const Context& ctx) const override;

 private:
  Eigen::VectorXd value_;
};

}  // namespace flotilla::blocks

#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = K u, with K a matrix (rows x cols) or a scalar (acting on a vector of `width`).
class Gain final : public Block {
 public:
  explicit Gain(Eigen::MatrixXd gain);
  Gain(double gain, int width);
  void outputs(const Context& ctx) const override;
  std::optional<SignedSum> signed_sum() const override;  // a scalar gain: y = K u

 private:
  Eigen::MatrixXd matrix_;  // empty when scalar
  double scalar_ = 1.0;
};

}  // namespace flotilla::blocks

#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"
#include "framework/engine/sample_time.hpp"

namespace flotilla::blocks {

// At each hit t_k: y = C xd + D u, then xd_next = A xd + B u; xd(t_0) = initial_condition
// (zeros by default). A is n x n, B n x m, C p x n, D p x m. y has direct feedthrough
// only when D is nonzero.
class DiscreteStateSpace final : public Block {
 public:
  DiscreteStateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D,
                     SampleTime sample_time);
  DiscreteStateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D,
                     SampleTime sample_time, Eigen::VectorXd initial_condition);
  void outputs(const Context& ctx) const override;
  void update(const Context& ctx, VectorMap xd_next) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  Eigen::MatrixXd A_, B_, C_, D_;
  Eigen::VectorXd initial_condition_;
  bool feedthrough_;
};

}  // namespace flotilla::blocks

#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"
#include "framework/engine/params.hpp"

namespace flotilla::blocks {

// x_dot = A x + B u, y = C x + D u, x(0) = initial_condition (zeros by default).
// A is n x n, B n x m, C p x n, D p x m. y has direct feedthrough only when D is nonzero.
class StateSpace final : public Block {
 public:
  StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D);
  StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D,
             Eigen::VectorXd initial_condition);
  void outputs(const Context& ctx) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  Eigen::MatrixXd A_, B_, C_, D_;
  Eigen::VectorXd initial_condition_;
  bool feedthrough_;
};

namespace detail {

// Checks the shapes of (A, B, C, D, initial_condition) of a state-space block; throws a
// DiagramError saying which matrix has which shape and what was expected.
void check_state_space(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                       const Eigen::MatrixXd& D, const Eigen::VectorXd& initial_condition);

// The parameters of a state-space block (StateSpace, DiscreteStateSpace) as a diagram gives
// them: the matrices "A", "B", "C", "D" and "initial_condition" (n = rows of A entries, a
// number standing for n equal ones; zeros when absent). The block checks their shapes.
struct StateSpaceParams {
  Eigen::MatrixXd A, B, C, D;
  Eigen::VectorXd initial_condition;
};
StateSpaceParams state_space_params(const Params& p);

}  // namespace detail

}  // namespace flotilla::blocks

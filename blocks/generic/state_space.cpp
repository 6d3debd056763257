#include "blocks/generic/state_space.hpp"

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace detail {

namespace {
std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}
}  // namespace

void check_state_space(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                       const Eigen::MatrixXd& D, const Eigen::VectorXd& initial_condition) {
  const auto n = A.rows();
  if (A.cols() != n) throw DiagramError("A must be square (n x n), got " + shape(A));
  if (B.rows() != n)
    throw DiagramError("B must have as many rows as A (" + std::to_string(n) + "), got " +
                       shape(B));
  if (C.cols() != n)
    throw DiagramError("C must have as many columns as A (" + std::to_string(n) + "), got " +
                       shape(C));
  if (D.rows() != C.rows() || D.cols() != B.cols())
    throw DiagramError("D must be " + std::to_string(C.rows()) + "x" + std::to_string(B.cols()) +
                       " (rows of C x columns of B), got " + shape(D));
  if (B.cols() < 1) throw DiagramError("B must have at least one column (one input)");
  if (C.rows() < 1) throw DiagramError("C must have at least one row (one output)");
  if (initial_condition.size() != n)
    throw DiagramError("initial_condition must have " + std::to_string(n) +
                       " entries (the rows of A), got " + std::to_string(initial_condition.size()));
}

StateSpaceParams state_space_params(const Params& p) {
  StateSpaceParams m;
  m.A = p.matrix("A");
  const int n = static_cast<int>(m.A.rows());
  m.B = p.matrix("B");
  m.C = p.matrix("C");
  m.D = p.matrix("D");
  m.initial_condition =
      p.has("initial_condition") ? p.vector("initial_condition", n) : Eigen::VectorXd::Zero(n);
  return m;
}

}  // namespace detail

StateSpace::StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D)
    : StateSpace(A, std::move(B), std::move(C), std::move(D), Eigen::VectorXd::Zero(A.rows())) {}

StateSpace::StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D,
                       Eigen::VectorXd initial_condition)
    : A_(std::move(A)),
      B_(std::move(B)),
      C_(std::move(C)),
      D_(std::move(D)),
      initial_condition_(std::move(initial_condition)) {
  detail::check_state_space(A_, B_, C_, D_, initial_condition_);
  feedthrough_ = (D_.array() != 0.0).any();
  declare_input("u", static_cast<int>(B_.cols()));
  declare_output("y", static_cast<int>(C_.rows()), feedthrough_);
  declare_continuous_state(static_cast<int>(A_.rows()));
}

void StateSpace::outputs(const Context& ctx) const {
  VectorMap y = ctx.output(0);
  y.noalias() = C_ * ctx.state();
  if (feedthrough_) y.noalias() += D_ * ctx.input(0);
}

void StateSpace::derivatives(const Context& ctx, VectorMap xdot) const {
  xdot.noalias() = A_ * ctx.state();
  xdot.noalias() += B_ * ctx.input(0);
}

void StateSpace::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(state_space, {
  .name = "StateSpace",
  .category = "continuous",
  .summary = "x_dot = A x + B u, y = C x + D u",
  .params = {{"A", "matrix", "", "n x n state matrix"},
             {"B", "matrix", "", "n x m input matrix"},
             {"C", "matrix", "", "p x n output matrix"},
             {"D", "matrix", "", "p x m feedthrough matrix (all zeros: no feedthrough)"},
             {"initial_condition", "vector", "0", "x(0), n entries (a number: all equal)"}},
  .inputs = {{"u", "m, columns of B", "input"}},
  .outputs = {{"y", "p, rows of C", "C x + D u (direct feedthrough only when D is nonzero)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    detail::StateSpaceParams m = detail::state_space_params(p);
    return std::make_unique<StateSpace>(std::move(m.A), std::move(m.B), std::move(m.C),
                                        std::move(m.D), std::move(m.initial_condition));
  },
})
// clang-format on

}  // namespace flotilla::blocks

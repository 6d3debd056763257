#include "blocks/generic/discrete_state_space.hpp"

#include "blocks/generic/state_space.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

DiscreteStateSpace::DiscreteStateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                                       Eigen::MatrixXd D, SampleTime sample_time)
    : DiscreteStateSpace(A, std::move(B), std::move(C), std::move(D), sample_time,
                         Eigen::VectorXd::Zero(A.rows())) {}

DiscreteStateSpace::DiscreteStateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                                       Eigen::MatrixXd D, SampleTime sample_time,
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
  declare_discrete_state(static_cast<int>(A_.rows()), sample_time);
}

void DiscreteStateSpace::outputs(const Context& ctx) const {
  VectorMap y = ctx.output(0);
  y.noalias() = C_ * ctx.discrete_state();
  if (feedthrough_) y.noalias() += D_ * ctx.input(0);
}

// xd_next is a buffer of its own (it arrives holding a copy of xd), so writing it while
// reading ctx.discrete_state() is no aliasing.
void DiscreteStateSpace::update(const Context& ctx, VectorMap xd_next) const {
  xd_next.noalias() = A_ * ctx.discrete_state();
  xd_next.noalias() += B_ * ctx.input(0);
}

void DiscreteStateSpace::initial_conditions(const Context&, VectorMap, VectorMap xd0) const {
  xd0 = initial_condition_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(discrete_state_space, {
  .name = "DiscreteStateSpace",
  .category = "discrete",
  .summary = "xd[k+1] = A xd[k] + B u[k], y[k] = C xd[k] + D u[k]",
  .params = {{"A", "matrix", "", "n x n state matrix"},
             {"B", "matrix", "", "n x m input matrix"},
             {"C", "matrix", "", "p x n output matrix"},
             {"D", "matrix", "", "p x m feedthrough matrix (all zeros: no feedthrough)"},
             {"sample_time", "number | [period, offset]", "", "the sample time"},
             {"initial_condition", "vector", "0", "xd at the first hit, n entries"}},
  .inputs = {{"u", "m, columns of B", "input, read at the hits"}},
  .outputs = {{"y", "p, rows of C",
               "C xd + D u, held between hits (feedthrough only if D != 0)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    detail::StateSpaceParams m = detail::state_space_params(p);
    const SampleTime st = p.sample_time("sample_time");
    return std::make_unique<DiscreteStateSpace>(std::move(m.A), std::move(m.B), std::move(m.C),
                                                std::move(m.D), st,
                                                std::move(m.initial_condition));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/neural/adaptive_weights.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXd>;
using MatrixMap = Eigen::Map<Eigen::MatrixXd>;

double checked_gamma(double gamma) {
  if (!(gamma > 0.0) || !std::isfinite(gamma))
    throw DiagramError("gamma must be a positive number, got " + detail::format_number(gamma));
  return gamma;
}
}  // namespace

AdaptiveWeights::AdaptiveWeights(double gamma, double leakage, Eigen::MatrixXd initial_condition)
    : gamma_(checked_gamma(gamma)),
      leakage_(leakage),
      initial_condition_(std::move(initial_condition)),
      s_(initial_condition_.rows()),
      n_(initial_condition_.cols()) {
  if (!(leakage_ >= 0.0) || !std::isfinite(leakage_))
    throw DiagramError("leakage must be a number >= 0, got " + detail::format_number(leakage_));
  if (s_ < 1 || n_ < 1)
    throw DiagramError("W_hat must be s x n with s, n >= 1 (basis_size, width), got " +
                       std::to_string(s_) + "x" + std::to_string(n_));
  if (s_ * n_ > kMaxPortWidth)
    throw DiagramError("too many weights: " + std::to_string(s_) + "x" + std::to_string(n_) +
                       " exceeds " + std::to_string(kMaxPortWidth));
  if (!initial_condition_.allFinite())
    throw DiagramError("initial_condition must have finite entries");
  declare_input("phi", static_cast<int>(s_));
  declare_input("e", static_cast<int>(n_));
  declare_output("estimate", static_cast<int>(n_), std::vector<int>{kPhi});
  declare_output("rate_norm", 1, std::vector<int>{kPhi, kE});
  declare_outputs_per_port();
  declare_continuous_state(static_cast<int>(s_ * n_));
  declare_state_coupling(StateCoupling::kDiagonal);  // (20): the leakage -k_W W_hat
}

AdaptiveWeights::AdaptiveWeights(double gamma, double leakage, int basis_size, int width)
    : AdaptiveWeights(gamma, leakage,
                      Eigen::MatrixXd::Zero(std::max(basis_size, 0), std::max(width, 0))) {}

void AdaptiveWeights::output(const Context& ctx, int port) const {
  const ConstMatrixMap W(ctx.state().data(), s_, n_);
  const ConstVectorMap phi = ctx.input(kPhi);
  if (port == kEstimate) {
    VectorMap estimate = ctx.output(kEstimate);
    for (Eigen::Index j = 0; j < n_; ++j) estimate[j] = W.col(j).dot(phi);  // W_hat^T phi
    return;
  }
  // ||W_hat_dot||_F with W_hat_dot of (20), column by column.
  const ConstVectorMap e = ctx.input(kE);
  double sum = 0.0;
  for (Eigen::Index j = 0; j < n_; ++j) sum += (e[j] * phi - leakage_ * W.col(j)).squaredNorm();
  ctx.output(kRateNorm)[0] = gamma_ * std::sqrt(sum);
}

void AdaptiveWeights::derivatives(const Context& ctx, VectorMap xdot) const {
  const ConstMatrixMap W(ctx.state().data(), s_, n_);
  MatrixMap W_dot(xdot.data(), s_, n_);
  const ConstVectorMap phi = ctx.input(kPhi);
  const ConstVectorMap e = ctx.input(kE);
  // (20): W_hat_dot = Gamma (phi e^T - k_W W_hat), column j = Gamma (e_j phi - k_W W_hat_j)
  for (Eigen::Index j = 0; j < n_; ++j) W_dot.col(j) = gamma_ * (e[j] * phi - leakage_ * W.col(j));
}

void AdaptiveWeights::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0 = ConstVectorMap(initial_condition_.data(), s_ * n_);  // column-major
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(adaptive_weights, {
  .name = "AdaptiveWeights",
  .category = "neural",
  .summary = "adaptive law (20): W_hat_dot = Gamma (phi e^T - k_W W_hat); outputs W_hat^T phi",
  .params = {{"gamma", "number", "", "the adaptation gain Gamma > 0"},
             {"leakage", "number", "", "the leakage k_W >= 0"},
             {"basis_size", "integer", "", "s, the width of phi"},
             {"width", "integer", "3", "n, the width of e and of the estimate"},
             {"initial_condition", "matrix", "0", "W_hat(0), s x n (default zeros)"}},
  .inputs = {{"phi", "basis_size", "the basis phi (RadialBasis)"},
             {"e", "width", "the learning signal: nu_tilde (PNDSC, (20)) or -z2 (NDSC)"}},
  .outputs = {{"estimate", "width", "W_hat^T phi (direct feedthrough on phi only)"},
              {"rate_norm", "1", "||W_hat_dot||_F, the Frobenius norm of the derivative "
                                 "(direct feedthrough on phi and e)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const int s = p.width("basis_size");
    const int n = p.width("width", 3);
    if (!p.has("initial_condition"))
      return std::make_unique<AdaptiveWeights>(p.scalar("gamma"), p.scalar("leakage"), s, n);
    return std::make_unique<AdaptiveWeights>(p.scalar("gamma"), p.scalar("leakage"),
                                             p.matrix("initial_condition", s, n));
  },
})
// clang-format on

}  // namespace flotilla::blocks

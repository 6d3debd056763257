#include "blocks/control/neighbor_feedforward.hpp"

#include <utility>

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"
#include "models/rotation.hpp"

namespace flotilla::blocks {

NeighborFeedforward::NeighborFeedforward(Eigen::VectorXd a, double a0) : a_(std::move(a)), a0_(a0) {
  control::detail::check_weights(a_, a0_);
  const int m = static_cast<int>(a_.size());
  declare_input("eta", 3);
  if (m > 0) {
    declare_input("neighbor_etas", 3 * m);
    declare_input("neighbor_nus", 3 * m);
  }
  eta0_dot_input_ = declare_input("eta0_dot", 3);
  declare_output("v", 3, true);
}

void NeighborFeedforward::outputs(const Context& ctx) const {
  // sum_j a_ij R_j nu_j + a_i0 eta0_dot in the earth-fixed frame, then R_i^T: the
  // feed-forward terms of (11).
  Eigen::Vector3d sum = a0_ * Eigen::Vector3d(ctx.input(eta0_dot_input_));
  if (a_.size() > 0) {
    const ConstVectorMap etas = ctx.input(kNeighborEtas);
    const ConstVectorMap nus = ctx.input(kNeighborNus);
    for (Eigen::Index j = 0; j < a_.size(); ++j)
      sum.noalias() += a_[j] * (models::rotation(etas[3 * j + 2]) * nus.segment<3>(3 * j));
  }
  ctx.output(kV).noalias() = models::rotation(ctx.input(kEta)[2]).transpose() * sum;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(neighbor_feedforward, {
  .name = "NeighborFeedforward",
  .category = "control",
  .summary = "feed-forward of the virtual law (11): v = sum_j a_ij R_i^T R_j nu_j "
             "+ a_i0 R_i^T eta0_dot",
  .params = {{"a", "vector", "", "the m neighbour weights a_ij >= 0 ([] for no neighbours), "
                                 "in the order of the neighbour inputs"},
             {"a0", "number", "", "a_i0 >= 0, the weight of the leader (1: receives it)"}},
  .inputs = {{"eta", "3", "eta_i, the vessel's pose (its heading psi_i is read)"},
             {"neighbor_etas", "3 m", "the neighbours' poses eta_j, stacked (their headings "
                                      "are read; absent when m = 0)"},
             {"neighbor_nus", "3 m", "the neighbours' velocities nu_j, stacked (absent when "
                                     "m = 0)"},
             {"eta0_dot", "3", "the leader's velocity eta_0_dot (earth-fixed)"}},
  .outputs = {{"v", "3", "the feed-forward, in the vessel's body frame (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<NeighborFeedforward>(control::detail::weights_param(p, "a"),
                                                 p.scalar("a0"));
  },
})
// clang-format on

}  // namespace flotilla::blocks

#include "blocks/control/surface_error.hpp"

#include <string>
#include <utility>

#include "blocks/control/control_params.hpp"
#include "framework/engine/registry.hpp"
#include "models/rotation.hpp"

namespace flotilla::blocks {

SurfaceError::SurfaceError(Eigen::VectorXd a, double a0, const Eigen::Vector3d& offset,
                           const Eigen::MatrixXd& neighbor_offsets)
    : a_(std::move(a)), a0_(a0), offset_(offset) {
  const int m = static_cast<int>(a_.size());
  control::detail::check_weights(a_, a0_);
  const bool shape_ok = m == 0 ? neighbor_offsets.size() == 0
                               : neighbor_offsets.rows() == m && neighbor_offsets.cols() == 3;
  if (!shape_ok)
    throw DiagramError(
        "neighbor_offsets must be " + std::to_string(m) + "x3 (one row P_j per weight in a), got " +
        std::to_string(neighbor_offsets.rows()) + "x" + std::to_string(neighbor_offsets.cols()));
  neighbor_offsets_ =
      m == 0 ? Eigen::Matrix3Xd(3, 0) : Eigen::Matrix3Xd(neighbor_offsets.transpose());
  declare_input("eta", 3);
  if (m > 0) declare_input("neighbors", 3 * m);
  eta0_input_ = declare_input("eta0", 3);
  declare_output("z1", 3, true);
}

void SurfaceError::outputs(const Context& ctx) const {
  const Eigen::Vector3d eta = ctx.input(kEta);
  // The bracket of (6), in the earth-fixed frame.
  Eigen::Vector3d sum = a0_ * (eta - offset_ - Eigen::Vector3d(ctx.input(eta0_input_)));
  if (a_.size() > 0) {
    const ConstVectorMap neighbors = ctx.input(kNeighbors);
    for (Eigen::Index j = 0; j < a_.size(); ++j)
      sum += a_[j] * (eta - offset_ - neighbors.segment<3>(3 * j) + neighbor_offsets_.col(j));
  }
  ctx.output(kZ1).noalias() = models::rotation(eta[2]).transpose() * sum;  // R_i^T {...}, (6)
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(surface_error, {
  .name = "SurfaceError",
  .category = "control",
  .summary = "distributed surface error (6): z1 = R_i^T {sum_j a_ij (eta_i - P_i - eta_j + P_j) "
             "+ a_i0 (eta_i - P_i - eta_0)}",
  .params = {{"a", "vector", "", "the m neighbour weights a_ij >= 0 ([] for no neighbours), "
                                 "in the order of the neighbors input"},
             {"a0", "number", "", "a_i0 >= 0, the weight of the leader (1: receives it)"},
             {"offset", "vector", "", "P_i, the vessel's formation offset (3)"},
             {"neighbor_offsets", "matrix", "none (when a is [])",
              "m x 3, row j = P_j, the neighbours' offsets (absent when a is [])"}},
  .inputs = {{"eta", "3", "eta_i = [x, y, psi], the vessel's pose"},
             {"neighbors", "3 m", "the neighbours' poses eta_j, stacked (absent when m = 0)"},
             {"eta0", "3", "eta_0, the leader's pose"}},
  .outputs = {{"z1", "3", "z_i1, in the vessel's body frame (direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    Eigen::VectorXd a = control::detail::weights_param(p, "a");
    const int m = static_cast<int>(a.size());
    return std::make_unique<SurfaceError>(
        std::move(a), p.scalar("a0"), control::detail::vector3_param(p, "offset"),
        control::detail::neighbor_offsets_param(p, "neighbor_offsets", m));
  },
})
// clang-format on

}  // namespace flotilla::blocks

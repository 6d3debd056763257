#include "blocks/marine/formation_metrics.hpp"

#include <cmath>

#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
Eigen::Matrix3Xd checked_offsets(const Eigen::MatrixXd& offsets) {
  if (offsets.rows() < 1 || offsets.cols() != 3)
    throw DiagramError("offsets must be an N x 3 matrix (row i = P_i, N >= 1), got " +
                       std::to_string(offsets.rows()) + "x" + std::to_string(offsets.cols()));
  if (offsets.rows() > kMaxPortWidth / 3)
    throw DiagramError("offsets: too many vessels (" + std::to_string(offsets.rows()) + ")");
  if (!offsets.allFinite()) throw DiagramError("offsets must be finite");
  return offsets.transpose();
}
}  // namespace

FormationMetrics::FormationMetrics(const Eigen::MatrixXd& offsets)
    : offsets_(checked_offsets(offsets)) {
  declare_input("eta", 3 * vessels());
  declare_input("eta0", 3);
  declare_output("formation_error", 1, std::vector<int>{kEta});
  declare_output("centroid_error", 1, std::vector<int>{kEta, kEta0});
  declare_outputs_per_port();
}

void FormationMetrics::output(const Context& ctx, int port) const {
  const double* eta = ctx.input(kEta).data();
  const int n = vessels();
  if (port == kFormationError) {
    // (4): the largest distance between q_i = eta_i - P_i and q_j = eta_j - P_j.
    double largest = 0.0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d qi = Eigen::Vector3d::Map(eta + 3 * i) - offsets_.col(i);
      for (int j = i + 1; j < n; ++j) {
        const double d = (qi - (Eigen::Vector3d::Map(eta + 3 * j) - offsets_.col(j))).squaredNorm();
        if (d > largest || std::isnan(d)) largest = d;  // a NaN stays
      }
    }
    ctx.output(kFormationError)[0] = std::sqrt(largest);
    return;
  }
  // (5): || (1/N) sum_i eta_i - eta_0 ||.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) sum += Eigen::Vector3d::Map(eta + 3 * i);
  const Eigen::Vector3d eta0 = ctx.input(kEta0);
  ctx.output(kCentroidError)[0] = (sum / static_cast<double>(n) - eta0).norm();
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(formation_metrics, {
  .name = "FormationMetrics",
  .category = "marine",
  .summary = "e_F = max_ij ||eta_i - eta_j - (P_i - P_j)|| (4), e_C = ||mean_i eta_i - eta0|| (5)",
  .params = {{"offsets", "matrix", "", "N x 3, row i the formation offset P_i of vessel i"}},
  .inputs = {{"eta", "3 N", "every vessel's pose [x, y, psi] stacked, vessel 1 first"},
             {"eta0", "3", "the leader's pose"}},
  .outputs = {{"formation_error", "1", "e_F of (4) (feedthrough from eta)"},
              {"centroid_error", "1", "e_C of (5) (feedthrough from eta and eta0)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const Eigen::MatrixXd offsets = p.matrix("offsets");
    if (offsets.cols() != 3)
      throw p.error("offsets", "expected an N x 3 matrix (row i = P_i), got " +
                                   std::to_string(offsets.rows()) + "x" +
                                   std::to_string(offsets.cols()));
    return std::make_unique<FormationMetrics>(offsets);
  },
})
// clang-format on

}  // namespace flotilla::blocks

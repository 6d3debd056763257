#include "blocks/neural/radial_basis.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {
// g^d, the number of centres, checked against the largest port width.
int centre_count(int dimension, Eigen::Index grid_size) {
  if (dimension < 1) throw DiagramError("dimension must be >= 1, got " + std::to_string(dimension));
  if (grid_size < 1) throw DiagramError("grid must have at least one value");
  std::int64_t count = 1;
  for (int a = 0; a < dimension; ++a) {
    count *= grid_size;
    if (count + 1 > kMaxPortWidth)
      throw DiagramError("too many centres: " + std::to_string(grid_size) + "^" +
                         std::to_string(dimension) + " exceeds " + std::to_string(kMaxPortWidth));
  }
  return static_cast<int>(count);
}

double checked_inverse_width_squared(double width) {
  if (!(width > 0.0) || !std::isfinite(width))
    throw DiagramError("width must be a positive number, got " + detail::format_number(width));
  return 1.0 / (width * width);
}
}  // namespace

RadialBasis::RadialBasis(int dimension, const Eigen::VectorXd& grid, double width, bool bias)
    : inverse_width_squared_(checked_inverse_width_squared(width)), first_(bias ? 1 : 0) {
  const int count = centre_count(dimension, grid.size());
  if (!grid.allFinite()) throw DiagramError("grid must have finite values");
  const auto g = static_cast<int>(grid.size());
  centres_by_axis_.resize(count, dimension);
  // Centre k: its coordinates are the base-g digits of k, the first axis the most significant.
  for (int k = 0; k < count; ++k) {
    int rest = k;
    for (int a = dimension - 1; a >= 0; --a) {
      centres_by_axis_(k, a) = grid[rest % g];
      rest /= g;
    }
  }
  declare_input("x", dimension);
  declare_output("phi", first_ + count, true);
}

void RadialBasis::outputs(const Context& ctx) const {
  const ConstVectorMap x = ctx.input(kX);
  VectorMap phi = ctx.output(kPhi);
  if (first_ == 1) phi[0] = 1.0;  // the bias
  // g_k = exp(-||x - c_k||^2 / w^2): the squared distances axis by axis over all centres
  // at once (contiguous, vectorised), summed in the order of ||.||^2, then the exponentials.
  auto g = phi.tail(centres_by_axis_.rows()).array();
  g = (centres_by_axis_.col(0).array() - x[0]).square();
  for (Eigen::Index a = 1; a < centres_by_axis_.cols(); ++a)
    g += (centres_by_axis_.col(a).array() - x[a]).square();
  for (Eigen::Index k = 0; k < g.size(); ++k) g[k] = std::exp(-g[k] * inverse_width_squared_);
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(radial_basis, {
  .name = "RadialBasis",
  .category = "neural",
  .summary = "Gaussian radial basis on a grid: phi = [1, exp(-||x - c_k||^2 / w^2)], "
             "centres grid^d",
  .params = {{"dimension", "integer", "3", "d, the width of x"},
             {"grid", "vector", "[-1, 0, 1]", "the centre coordinates on each axis (g values)"},
             {"width", "number", "1", "the width w > 0 of the Gaussians"},
             {"bias", "boolean", "true", "phi starts with a constant 1"}},
  .inputs = {{"x", "dimension", "the point (the paper: nu = [u, v, r])"}},
  .outputs = {{"phi", "g^d (+ 1 with the bias)",
               "[1, g_1, ..., g_G], centres with the first coordinate varying slowest "
               "(direct feedthrough)"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    const int dimension = p.width("dimension", 3);
    Eigen::VectorXd grid = Eigen::Vector3d(-1.0, 0.0, 1.0);
    if (p.has("grid")) grid = p.vector("grid");
    return std::make_unique<RadialBasis>(dimension, grid, p.scalar("width", 1.0),
                                         p.boolean("bias", true));
  },
})
// clang-format on

}  // namespace flotilla::blocks

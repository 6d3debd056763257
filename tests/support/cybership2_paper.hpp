#pragma once
// The CyberShip II of docs/scenario.md, section 1, written out from the paper (not computed
// by the model): a test point, R(psi), C(nu) and D(nu). For the model's tests and the vessel
// blocks' (tests/models/cybership2_test.cpp, tests/blocks/marine_test.cpp).
#include <Eigen/Core>
#include <cmath>

namespace flotilla::test {

// A test point: psi not 0, every velocity component nonzero and of mixed signs.
inline constexpr double kPsi = 0.7;
inline const Eigen::Vector3d kNu(0.4, -0.25, 0.3);
inline const Eigen::Vector3d kTauW(0.8, -0.6, 0.15);

inline Eigen::Matrix3d rotation_by_hand(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

inline Eigen::Matrix3d paper_coriolis(const Eigen::Vector3d& nu) {
  const double u = nu[0], v = nu[1], r = nu[2];
  const double c13 = -33.8 * v - 1.0948 * r;
  const double c23 = 25.8 * u;
  Eigen::Matrix3d C;
  C << 0, 0, c13, 0, 0, c23, -c13, -c23, 0;
  return C;
}

inline Eigen::Matrix3d paper_damping(const Eigen::Vector3d& nu) {
  const double u = nu[0], v = std::abs(nu[1]), r = std::abs(nu[2]);
  Eigen::Matrix3d D;
  D << 0.72 + 1.33 * std::abs(u) + 5.87 * u * u, 0, 0,                //
      0, 0.8896 + 36.5 * v + 0.805 * r, 7.25 + 0.845 * v + 3.45 * r,  //
      0, 0.0313 + 3.96 * v + 0.130 * r, 1.90 - 0.080 * v + 0.75 * r;
  return D;
}

}  // namespace flotilla::test

#pragma once
// The rotation of the vessel kinematics (1), eta_dot = R(psi) nu:
//
//   R(psi) = [[cos psi, -sin psi, 0], [sin psi, cos psi, 0], [0, 0, 1]],
//
// from the body-fixed frame (u, v, r) to the earth-fixed frame (x, y, psi); psi is the
// third component of the pose eta. The control laws write R_i = R(psi_i) for vessel i.
// Fixed-size, so it allocates nothing on the right-hand-side path.
#include <Eigen/Core>
#include <cmath>

namespace flotilla::blocks::control {

inline Eigen::Matrix3d rotation(double psi) {
  const double c = std::cos(psi);
  const double s = std::sin(psi);
  Eigen::Matrix3d R;
  R << c, -s, 0.0,  //
      s, c, 0.0,    //
      0.0, 0.0, 1.0;
  return R;
}

}  // namespace flotilla::blocks::control

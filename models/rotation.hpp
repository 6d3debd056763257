#pragma once
// R(psi) of the kinematics (1), eta_dot = R(psi) nu: the rotation from body-fixed
// (u, v, r) to earth-fixed (x, y, psi) coordinates,
//
//   R(psi) = [[cos psi, -sin psi, 0], [sin psi, cos psi, 0], [0, 0, 1]].
//
// The one place of this formula: the vessel model, the marine blocks and the control
// laws (R_i = R(psi_i)) all call it. Inline and fixed-size: free of allocation on the
// right-hand-side path.
#include <Eigen/Core>
#include <cmath>

namespace flotilla::models {

inline Eigen::Matrix3d rotation(double psi) {
  const double c = std::cos(psi);
  const double s = std::sin(psi);
  Eigen::Matrix3d R;
  R << c, -s, 0.0,  //
      s, c, 0.0,    //
      0.0, 0.0, 1.0;
  return R;
}

}  // namespace flotilla::models

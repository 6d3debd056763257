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
#include <bit>
#include <cmath>
#include <cstdint>

namespace flotilla::models {

// (cos psi, sin psi), remembered per thread for the last few headings: a right-hand side
// of the formation asks for R(psi_i) of each vessel in four blocks (the kinematics, the
// kinetics' f, the surface error, the neighbours' feed-forward), about 24 times for 5
// headings, and sin and cos were 8 % of its cost. A remembered pair is the one std::cos and
// std::sin gave for the same bits of psi: the numbers do not change.
struct Heading {
  std::uint64_t bits = 0;  // psi's bits; the entries start as the pair of psi = +0
  double cos = 1.0;
  double sin = 0.0;
};

namespace detail {
// The pair's slot, valid until this thread asks for another heading of the same slot.
inline const Heading& remembered_heading(double psi) {
  thread_local Heading remembered[8];
  const auto bits = std::bit_cast<std::uint64_t>(psi);
  Heading& h = remembered[(bits ^ (bits >> 13) ^ (bits >> 29)) & 7];
  if (h.bits != bits) h = {bits, std::cos(psi), std::sin(psi)};
  return h;
}
}  // namespace detail

inline Heading heading(double psi) {
  return detail::remembered_heading(psi);
}

inline Eigen::Matrix3d rotation(double psi) {
  // Read at once from the slot (a copy of the pair measured 0.15 us slower per evaluation
  // of the formation, 24 calls).
  const Heading& h = detail::remembered_heading(psi);
  const double c = h.cos;
  const double s = h.sin;
  Eigen::Matrix3d R;
  R << c, -s, 0.0,  //
      s, c, 0.0,    //
      0.0, 0.0, 1.0;
  return R;
}

}  // namespace flotilla::models

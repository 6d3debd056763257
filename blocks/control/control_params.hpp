#pragma once
// Parameter conversions shared by the control blocks' registry factories: neighbour
// weights (which may be an empty array: no neighbours), 3-vectors and 3x3 matrices, and
// the checks of the gains. Used only when a block is made, never on the right-hand-side
// path.
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/params.hpp"

namespace flotilla::blocks::control::detail {

// The neighbour weights a_ij of one vessel: an array of numbers, possibly empty (no
// neighbours), or a number (one neighbour).
inline Eigen::VectorXd weights_param(const Params& p, const std::string& key) {
  const Json& v = p.raw(key);
  if (v.is_array() && v.empty()) return Eigen::VectorXd(0);
  return p.vector(key);
}

// The neighbours' offsets P_j, one row each (m x 3); absent when there are no neighbours.
inline Eigen::MatrixXd neighbor_offsets_param(const Params& p, const std::string& key, int m) {
  if (m == 0) {
    if (p.has(key)) throw p.error(key, "not allowed without neighbours (the weights a are [])");
    return Eigen::MatrixXd(0, 3);
  }
  return p.matrix(key, m, 3);
}

// A 3-vector; a number stands for three equal entries.
inline Eigen::Vector3d vector3_param(const Params& p, const std::string& key) {
  return p.vector(key, 3);
}

inline Eigen::Matrix3d matrix3_param(const Params& p, const std::string& key) {
  return p.matrix(key, 3, 3);
}

// Constructor checks. They throw DiagramErrors naming the parameter, without the file,
// which Registry::make adds.
inline void require_positive(const std::string& name, double x) {
  if (!(x > 0.0) || !std::isfinite(x))
    throw DiagramError(name + " must be a positive number, got " + format_number(x));
}

inline void require_nonnegative(const std::string& name, double x) {
  if (!(x >= 0.0) || !std::isfinite(x))
    throw DiagramError(name + " must be a number >= 0, got " + format_number(x));
}

template <class Vector>
void require_positive_entries(const std::string& name, const Vector& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k)
    require_positive(name + "[" + std::to_string(k) + "]", v[k]);
}

template <class Vector>
void require_nonnegative_entries(const std::string& name, const Vector& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k)
    require_nonnegative(name + "[" + std::to_string(k) + "]", v[k]);
}

template <class Matrix>
void require_finite(const std::string& name, const Matrix& m) {
  if (!m.allFinite()) throw DiagramError(name + " must have finite entries");
}

// The weights of one vessel: a_ij >= 0, a_i0 >= 0, and a_id = d_i + a_i0 > 0 (the vessel
// receives some neighbour's or the leader's information, as Assumption 1 requires).
inline void check_weights(const Eigen::VectorXd& a, double a0) {
  require_nonnegative_entries("a", a);
  require_nonnegative("a0", a0);
  if (!(a.sum() + a0 > 0.0))
    throw DiagramError(
        "the vessel receives no information: the weights a and a0 are all 0 (a_id = sum(a) + "
        "a0 must be > 0, Assumption 1)");
}

}  // namespace flotilla::blocks::control::detail

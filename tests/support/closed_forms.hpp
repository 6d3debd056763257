#pragma once
// Closed-form solutions the tests compare runs against.
#include <cmath>

namespace flotilla::test {

// Unit step response of m x'' + c x' + k x = F (underdamped, from rest).
inline double step_response(double t, double m, double c, double k, double force) {
  const double wn = std::sqrt(k / m);
  const double zeta = c / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return force / k *
         (1.0 - std::exp(-zeta * wn * t) *
                    (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t)));
}

}  // namespace flotilla::test

#pragma once
// The first-order Gauss-Markov ocean disturbance of docs/scenario.md, section 2:
//
//   b_dot = -b / T + w(t),   tau_w = b,   b(0) = 0
//
// with w band-limited white noise, held constant on each [k Ts, (k+1) Ts) at
// w_k[c] = sigma_w[c] n_k[c], n_k[c] standard normal. sigma_w is chosen so that the
// stationary standard deviation of b is sigma_b: for Ts << T the held noise acts as
// white noise of intensity sigma_w^2 Ts, and the stationary variance of b is
// T sigma_w^2 Ts / 2, hence sigma_w = sigma_b sqrt(2 / (T Ts)).
#include <Eigen/Core>
#include <cmath>

namespace flotilla::models {

struct GaussMarkovSpec {
  double time_constant = 10.0;                               // T [s]
  Eigen::Vector3d sigma_b = Eigen::Vector3d(1.0, 1.0, 0.5);  // stationary std of b
  double sample_period = 0.1;                                // Ts [s] of the noise w

  // The standard deviation of each held noise sample: sigma_b sqrt(2 / (T Ts)).
  Eigen::Vector3d sigma_w() const {
    return sigma_b * std::sqrt(2.0 / (time_constant * sample_period));
  }
};

}  // namespace flotilla::models

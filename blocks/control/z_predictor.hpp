#pragma once
#include <Eigen/Core>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The z-predictor (52) and the omega update (53) of the Section 4 controller, which uses
// relative positions only (docs/scenario.md, section 7):
//
//   z_hat_dot     = -r_i S z_hat + a_id (nu_i - omega_hat) - (h_i2 + k_i1) z_tilde,   (52)
//   omega_hat_dot = Gamma_omega (a_id z_tilde - k_omega omega_hat),                   (53)
//
// with z_tilde = z_hat - z_i1, S = [[0, -1, 0], [1, 0, 0], [0, 0, 0]], r_i = nu_i[2] the
// yaw rate, h_i2 = diag(h2), k_i1 = diag(k1), z_hat(0) = z_i1(0) (the predictor starts at
// its input z1, which it reads in initial_conditions()) and omega_hat(0) = 0.
// State [z_hat (3), omega_hat (3)]. Inputs (both 3): "z1" (the surface error (6)) and "nu"
// (the vessel's velocity). Outputs, per port: "omega_hat" (3; no feedthrough), "z_hat" (3;
// no feedthrough) and "z_tilde" (3; z_hat - z1, direct feedthrough on z1 only).
class ZPredictor final : public Block {
 public:
  static constexpr int kZ1 = 0, kNu = 1;                       // inputs
  static constexpr int kOmegaHat = 0, kZHat = 1, kZTilde = 2;  // outputs

  // a_d: a_id > 0; h2, k1: the diagonals of h_i2 and k_i1 (> 0); gamma_omega: Gamma_omega
  // > 0; leakage: k_omega >= 0.
  ZPredictor(double a_d, const Eigen::Vector3d& h2, const Eigen::Vector3d& k1, double gamma_omega,
             double leakage);
  void output(const Context& ctx, int port) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;

 private:
  double a_d_;
  Eigen::Vector3d injection_;  // h2 + k1, the diagonal of h_i2 + k_i1
  double gamma_omega_;
  double leakage_;
};

}  // namespace flotilla::blocks

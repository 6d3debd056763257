#pragma once
// The 3-DOF surface-vessel model of CyberShip II (docs/scenario.md, section 1), as
// the paper prints it:
//
//   kinematics (1):  eta_dot = R(psi) nu,   eta = [x, y, psi],  nu = [u, v, r]
//   kinetics   (2):  M nu_dot = -C(nu) nu - D(nu) nu + tau + R(psi)^T tau_w
//   lumped uncertainty (14):  f = C(nu) nu + D(nu) nu - R(psi)^T tau_w
//
//   C(nu) = [[0, 0, c13], [0, 0, c23], [-c13, -c23, 0]],  c13 = -m22 v - m23 r,  c23 = m11 u
//   D(nu) = [[d11, 0, 0], [0, d22, d23], [0, d32, d33]]
//   d11 = a + b |u| + c u^2                   (the triple d11 = [a, b, c])
//   dij = a + b |v| + c |r|  for ij in 22, 23, 32, 33
//
// A physical model only: it knows nothing of blocks or contexts. Every method is
// allocation-free (fixed-size Eigen types), so a block may call it on its
// right-hand-side path.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "models/rotation.hpp"

namespace flotilla::models {

// The three coefficients of one damping entry, a + b x + c y (x, y as documented above).
struct DampingTriple {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
};

struct VesselModel {
  // The inertia matrix, rigid body plus added mass: symmetric positive definite.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  // The coefficients of C(nu).
  double m11 = 0.0;
  double m22 = 0.0;
  double m23 = 0.0;
  // The coefficients of D(nu).
  DampingTriple d11;
  DampingTriple d22;
  DampingTriple d23;
  DampingTriple d32;
  DampingTriple d33;

  Eigen::Matrix3d coriolis(const Eigen::Vector3d& nu) const;
  Eigen::Matrix3d damping(const Eigen::Vector3d& nu) const;
  // f of (14): C(nu) nu + D(nu) nu - R(psi)^T tau_w, tau_w earth-fixed.
  Eigen::Vector3d lumped_uncertainty(const Eigen::Vector3d& nu, double psi,
                                     const Eigen::Vector3d& tau_w) const;

  // Throws flotilla::DiagramError("<where>: ...") unless every number is finite and M is
  // symmetric positive definite.
  void validate(const std::string& where) const;

  // Reads a model from JSON:
  //   {"description": "...",                       (optional)
  //    "M": [[...], [...], [...]],
  //    "coriolis": {"m11": .., "m22": .., "m23": ..},
  //    "damping": {"d11": [a, b, c], "d22": [...], "d23": [...], "d32": [...], "d33": [...]}}
  // `where` locates j, e.g. "diagram.json: /blocks/2/params/model" (messages then read
  // "diagram.json: /blocks/2/params/model/damping/d32/1: expected a number, got ..."), or
  // "file.json: " for a whole file ("file.json: /M: ..."). Unknown keys are rejected.
  // Throws flotilla::DiagramError naming the JSON path of a missing or mistyped value.
  static VesselModel from_json(const nlohmann::ordered_json& j, const std::string& where);
};

// Reads and parses a model file (see VesselModel::from_json); errors name the file.
VesselModel load_vessel_model(const std::string& path);

}  // namespace flotilla::models

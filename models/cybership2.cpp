#include "models/cybership2.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <initializer_list>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"

namespace flotilla::models {

Eigen::Matrix3d VesselModel::coriolis(const Eigen::Vector3d& nu) const {
  // C(nu) of (2): rigid-body and added-mass Coriolis and centripetal terms, as printed.
  const double c13 = -m22 * nu[1] - m23 * nu[2];
  const double c23 = m11 * nu[0];
  Eigen::Matrix3d C;
  C << 0.0, 0.0, c13, 0.0, 0.0, c23, -c13, -c23, 0.0;
  return C;
}

Eigen::Matrix3d VesselModel::damping(const Eigen::Vector3d& nu) const {
  // D(nu) of (2).
  const double au = std::abs(nu[0]);
  const double av = std::abs(nu[1]);
  const double ar = std::abs(nu[2]);
  const auto vr = [av, ar](const DampingTriple& d) { return d.a + d.b * av + d.c * ar; };
  Eigen::Matrix3d D;
  D << d11.a + d11.b * au + d11.c * nu[0] * nu[0], 0.0, 0.0,  //
      0.0, vr(d22), vr(d23),                                  //
      0.0, vr(d32), vr(d33);
  return D;
}

Eigen::Vector3d VesselModel::lumped_uncertainty(const Eigen::Vector3d& nu, double psi,
                                                const Eigen::Vector3d& tau_w) const {
  // f of (14): C(nu) nu + D(nu) nu - R(psi)^T tau_w.
  Eigen::Vector3d f;
  f.noalias() = (coriolis(nu) + damping(nu)) * nu;
  f.noalias() -= rotation(psi).transpose() * tau_w;
  return f;
}

namespace {

using Json = nlohmann::ordered_json;

// "<where><pointer>: <what>"; `where` may end in ": " (a whole file), and then the root
// pointer "" adds nothing.
DiagramError model_error(const std::string& where, const std::string& pointer,
                         const std::string& what) {
  std::string location = where + pointer;
  if (location.size() >= 2 && location.compare(location.size() - 2, 2, ": ") == 0)
    return DiagramError(location + what);
  return DiagramError(location + ": " + what);
}

void check_object(const Json& j, const std::string& where, const std::string& pointer,
                  std::initializer_list<const char*> keys, const char* what) {
  if (!j.is_object())
    throw model_error(where, pointer, std::string("expected ") + what + ", got " + j.dump());
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const char* k : keys) known = known || key == k;
    if (known) continue;
    std::string list;
    for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
    throw model_error(where, pointer + "/" + key,
                      "unknown key '" + key + "' (expected: " + list + ")");
  }
}

const Json& member(const Json& j, const std::string& where, const std::string& pointer,
                   const char* key, const char* expected) {
  const auto it = j.find(key);
  if (it == j.end())
    throw model_error(where, pointer + "/" + key,
                      std::string("missing (expected ") + expected + ")");
  return *it;
}

double number(const Json& j, const std::string& where, const std::string& pointer) {
  if (!j.is_number()) throw model_error(where, pointer, "expected a number, got " + j.dump());
  const double x = j.get<double>();
  if (!std::isfinite(x))
    throw model_error(where, pointer, "expected a finite number, got " + j.dump());
  return x;
}

void check_array(const Json& j, const std::string& where, const std::string& pointer,
                 const char* expected) {
  if (!j.is_array() || j.size() != 3)
    throw model_error(where, pointer, std::string("expected ") + expected + ", got " + j.dump());
}

DampingTriple triple(const Json& damping, const std::string& where, const char* key) {
  constexpr const char* kExpected = "an array of 3 numbers [a, b, c]";
  const std::string pointer = std::string("/damping/") + key;
  const Json& j = member(damping, where, "/damping", key, kExpected);
  check_array(j, where, pointer, kExpected);
  return {number(j[0], where, pointer + "/0"), number(j[1], where, pointer + "/1"),
          number(j[2], where, pointer + "/2")};
}

}  // namespace

void VesselModel::validate(const std::string& where) const {
  if (!M.allFinite()) throw model_error(where, "/M", "every entry must be finite");
  const double scale = M.cwiseAbs().maxCoeff();
  if (!((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale))
    throw model_error(where, "/M", "the inertia matrix must be symmetric");
  if (Eigen::LLT<Eigen::Matrix3d>(M).info() != Eigen::Success)
    throw model_error(where, "/M", "the inertia matrix must be positive definite");
  for (double x : {m11, m22, m23, d11.a, d11.b, d11.c, d22.a, d22.b, d22.c, d23.a, d23.b, d23.c,
                   d32.a, d32.b, d32.c, d33.a, d33.b, d33.c})
    if (!std::isfinite(x))
      throw model_error(where, "", "every coefficient must be finite, got " + format_number(x));
}

VesselModel VesselModel::from_json(const Json& j, const std::string& where) {
  check_object(j, where, "", {"description", "M", "coriolis", "damping"},
               "a vessel model object {\"M\": ..., \"coriolis\": ..., \"damping\": ...}");
  if (j.contains("description") && !j["description"].is_string())
    throw model_error(where, "/description", "expected a string, got " + j["description"].dump());

  VesselModel model;
  constexpr const char* kMatrix = "a 3x3 matrix as an array of 3 rows of 3 numbers";
  const Json& M = member(j, where, "", "M", kMatrix);
  check_array(M, where, "/M", kMatrix);
  for (int i = 0; i < 3; ++i) {
    const std::string row = "/M/" + std::to_string(i);
    check_array(M[i], where, row, "a row of 3 numbers");
    for (int k = 0; k < 3; ++k)
      model.M(i, k) = number(M[i][k], where, row + "/" + std::to_string(k));
  }

  constexpr const char* kCoriolis = "an object {\"m11\": .., \"m22\": .., \"m23\": ..}";
  const Json& coriolis = member(j, where, "", "coriolis", kCoriolis);
  check_object(coriolis, where, "/coriolis", {"m11", "m22", "m23"}, kCoriolis);
  model.m11 =
      number(member(coriolis, where, "/coriolis", "m11", "a number"), where, "/coriolis/m11");
  model.m22 =
      number(member(coriolis, where, "/coriolis", "m22", "a number"), where, "/coriolis/m22");
  model.m23 =
      number(member(coriolis, where, "/coriolis", "m23", "a number"), where, "/coriolis/m23");

  constexpr const char* kDamping =
      "an object {\"d11\": [a, b, c], \"d22\": .., \"d23\": .., \"d32\": .., \"d33\": ..}";
  const Json& damping = member(j, where, "", "damping", kDamping);
  check_object(damping, where, "/damping", {"d11", "d22", "d23", "d32", "d33"}, kDamping);
  model.d11 = triple(damping, where, "d11");
  model.d22 = triple(damping, where, "d22");
  model.d23 = triple(damping, where, "d23");
  model.d32 = triple(damping, where, "d32");
  model.d33 = triple(damping, where, "d33");

  model.validate(where);
  return model;
}

VesselModel load_vessel_model(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DiagramError(path + ": cannot open the vessel model file");
  Json j;
  try {
    j = Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw DiagramError(path + ": not valid JSON: " + e.what());
  }
  return VesselModel::from_json(j, path + ": ");
}

}  // namespace flotilla::models

// The CyberShip II model (docs/scenario.md, section 1) and the Gauss-Markov disturbance
// specification (section 2): the model files, C(nu), D(nu), R(psi), the lumped
// uncertainty (14), and the errors of a malformed model.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "framework/engine/error.hpp"
#include "models/cybership2.hpp"
#include "models/gauss_markov.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/support/cybership2_paper.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::cybership2_test {
namespace {

using models::VesselModel;

std::string model_path(const std::string& name) {
  return test::source_dir() + "/models/" + name;
}

nlohmann::ordered_json model_json(const std::string& name) {
  std::ifstream in(model_path(name));
  return nlohmann::ordered_json::parse(in);
}

// The paper's test point, C(nu), D(nu) and R(psi) (tests/support/cybership2_paper.hpp).
using test::kNu;
using test::kPsi;
using test::kTauW;
using test::paper_coriolis;
using test::paper_damping;
using test::rotation_by_hand;

double relative_error(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  return (actual - expected).norm() / expected.norm();
}

TEST(CyberShip2, PaperFileHoldsThePrintedNumbers) {
  const VesselModel m = models::load_vessel_model(model_path("cybership2.json"));
  Eigen::Matrix3d M;
  M << 25.8, 0, 0, 0, 33.8, 1.0948, 0, 1.0948, 2.76;
  EXPECT_EQ(m.M, M);
  EXPECT_EQ(m.m11, 25.8);
  EXPECT_EQ(m.m22, 33.8);
  EXPECT_EQ(m.m23, 1.0948);
  EXPECT_LT(relative_error(m.coriolis(kNu), paper_coriolis(kNu)), 1e-15);
  EXPECT_LT(relative_error(m.damping(kNu), paper_damping(kNu)), 1e-15);
  // At another point, with the other signs.
  const Eigen::Vector3d nu2(-1.1, 0.6, -0.45);
  EXPECT_LT(relative_error(m.coriolis(nu2), paper_coriolis(nu2)), 1e-15);
  EXPECT_LT(relative_error(m.damping(nu2), paper_damping(nu2)), 1e-15);
  // C(nu) is skew-symmetric.
  EXPECT_EQ(m.coriolis(kNu) + m.coriolis(kNu).transpose(), Eigen::Matrix3d::Zero());
}

TEST(CyberShip2, RotationIsEquationOne) {
  EXPECT_LT(relative_error(models::rotation(kPsi), rotation_by_hand(kPsi)), 1e-16);
  EXPECT_LT(relative_error(models::rotation(-2.5), rotation_by_hand(-2.5)), 1e-16);
  EXPECT_EQ(models::rotation(0.0), Eigen::Matrix3d::Identity());
}

TEST(CyberShip2, LumpedUncertaintyIsEquation14) {
  const VesselModel m = models::load_vessel_model(model_path("cybership2.json"));
  const Eigen::Vector3d expected = paper_coriolis(kNu) * kNu + paper_damping(kNu) * kNu -
                                   rotation_by_hand(kPsi).transpose() * kTauW;
  EXPECT_LT(relative_error(m.lumped_uncertainty(kNu, kPsi, kTauW), expected), 1e-14);
}

TEST(CyberShip2, SkjetneFileDiffersOnlyInD32) {
  const VesselModel paper = models::load_vessel_model(model_path("cybership2.json"));
  const VesselModel skjetne = models::load_vessel_model(model_path("cybership2_skjetne2004.json"));
  EXPECT_EQ(paper.M, skjetne.M);
  EXPECT_EQ(paper.coriolis(kNu), skjetne.coriolis(kNu));
  const Eigen::Matrix3d Dp = paper.damping(kNu);
  const Eigen::Matrix3d Ds = skjetne.damping(kNu);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      if (i != 2 || k != 1) {
        EXPECT_EQ(Dp(i, k), Ds(i, k)) << i << "," << k;
      }
  const double v = std::abs(kNu[1]), r = std::abs(kNu[2]);
  EXPECT_NEAR(Dp(2, 1), 0.0313 + 3.96 * v + 0.130 * r, 1e-15);
  EXPECT_NEAR(Ds(2, 1), -(0.0313 + 3.956 * v + 0.130 * r), 1e-15);
  EXPECT_GT(Dp(2, 1), 0.0);
  EXPECT_LT(Ds(2, 1), 0.0);
}

TEST(CyberShip2, FilesHaveADescription) {
  for (const char* name : {"cybership2.json", "cybership2_skjetne2004.json"}) {
    const auto j = model_json(name);
    ASSERT_TRUE(j.contains("description")) << name;
    EXPECT_NE(j["description"].get<std::string>().find("d32"), std::string::npos) << name;
  }
}

constexpr const char* kWhere = "d.json: /blocks/1/params/model";

void expect_model_error(const nlohmann::ordered_json& j, const std::string& fragment) {
  EXPECT_DIAGRAM_ERROR(VesselModel::from_json(j, kWhere), fragment);
}

TEST(CyberShip2, FromJsonErrorsNameTheJsonPath) {
  const auto good = model_json("cybership2.json");
  EXPECT_NO_THROW(VesselModel::from_json(good, kWhere));

  expect_model_error(nlohmann::ordered_json::array(),
                     "d.json: /blocks/1/params/model: expected a vessel model object");

  auto j = good;
  j.erase("M");
  expect_model_error(j, "d.json: /blocks/1/params/model/M: missing (expected a 3x3 matrix");
  j = good;
  j["M"][1] = {0.0, 33.8};
  expect_model_error(
      j, "d.json: /blocks/1/params/model/M/1: expected a row of 3 numbers, got [0.0,33.8]");
  j = good;
  j["M"][2][1] = "x";
  expect_model_error(j, "d.json: /blocks/1/params/model/M/2/1: expected a number, got \"x\"");
  j = good;
  j["M"][2][1] = 0.5;
  expect_model_error(j, "d.json: /blocks/1/params/model/M: the inertia matrix must be symmetric");
  j = good;
  j["M"][2][2] = -2.76;
  expect_model_error(
      j, "d.json: /blocks/1/params/model/M: the inertia matrix must be positive definite");
  j = good;
  j["coriolis"].erase("m23");
  expect_model_error(j, "d.json: /blocks/1/params/model/coriolis/m23: missing (expected a number)");
  j = good;
  j["coriolis"]["m12"] = 1.0;
  expect_model_error(
      j,
      "d.json: /blocks/1/params/model/coriolis/m12: unknown key 'm12' (expected: m11, m22, m23)");
  j = good;
  j["damping"]["d32"][1] = true;
  expect_model_error(j,
                     "d.json: /blocks/1/params/model/damping/d32/1: expected a number, got true");
  j = good;
  j["damping"]["d22"] = {1.0, 2.0};
  expect_model_error(j,
                     "d.json: /blocks/1/params/model/damping/d22: expected an array of 3 numbers "
                     "[a, b, c], got [1.0,2.0]");
  j = good;
  j["damping"].erase("d33");
  expect_model_error(j, "d.json: /blocks/1/params/model/damping/d33: missing");
  j = good;
  j["damping"] = 3;
  expect_model_error(j, "d.json: /blocks/1/params/model/damping: expected an object");
  j = good;
  j["mass"] = 1;
  expect_model_error(j,
                     "d.json: /blocks/1/params/model/mass: unknown key 'mass' (expected: "
                     "description, M, coriolis, damping)");
  j = good;
  j["description"] = 1;
  expect_model_error(j, "d.json: /blocks/1/params/model/description: expected a string, got 1");
}

TEST(CyberShip2, FileErrorsNameTheFile) {
  const std::string dir = test::temp_dir("cybership2_test");
  EXPECT_DIAGRAM_ERROR(models::load_vessel_model(dir + "/absent.json"),
                       dir + "/absent.json: cannot open the vessel model file");
  { std::ofstream(dir + "/broken.json") << "{\"M\": ["; }
  EXPECT_DIAGRAM_ERROR(models::load_vessel_model(dir + "/broken.json"),
                       dir + "/broken.json: not valid JSON");
  auto j = model_json("cybership2.json");
  j["damping"]["d11"][0] = "fast";
  { std::ofstream(dir + "/mistyped.json") << j.dump(2); }
  EXPECT_DIAGRAM_ERROR(models::load_vessel_model(dir + "/mistyped.json"),
                       dir + "/mistyped.json: /damping/d11/0: expected a number, got \"fast\"");
  { std::ofstream(dir + "/array.json") << "[]"; }
  EXPECT_DIAGRAM_ERROR(models::load_vessel_model(dir + "/array.json"),
                       dir + "/array.json: expected a vessel model object");
}

TEST(CyberShip2, ValidateRejectsNonFiniteCoefficients) {
  VesselModel m = models::load_vessel_model(model_path("cybership2.json"));
  m.d23.b = std::nan("");
  EXPECT_DIAGRAM_ERROR(m.validate("model"), "model: every coefficient must be finite, got nan");
}

TEST(GaussMarkovSpec, SigmaWGivesTheStationaryDeviation) {
  const models::GaussMarkovSpec spec;  // the scenario's T = 10, Ts = 0.1, sigma_b
  EXPECT_EQ(spec.time_constant, 10.0);
  EXPECT_EQ(spec.sample_period, 0.1);
  EXPECT_EQ(spec.sigma_b, Eigen::Vector3d(1.0, 1.0, 0.5));
  const Eigen::Vector3d sigma_w = spec.sigma_w();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sigma_w[c], spec.sigma_b[c] * std::sqrt(2.0), 1e-15);

  // The process sampled at the hold instants is exactly b_{k+1} = a b_k + T (1 - a) w_k,
  // a = exp(-Ts / T), with stationary variance T^2 sigma_w^2 (1 - a) / (1 + a); for
  // Ts << T that is sigma_b^2 up to a relative (Ts / T)^2 / 12.
  const double T = spec.time_constant;
  const double a = std::exp(-spec.sample_period / T);
  for (int c = 0; c < 3; ++c) {
    const double variance = T * T * sigma_w[c] * sigma_w[c] * (1.0 - a) / (1.0 + a);
    const double expected = spec.sigma_b[c] * spec.sigma_b[c];
    EXPECT_NEAR(variance / expected, 1.0, 1e-5);
  }
}

}  // namespace
}  // namespace flotilla::cybership2_test

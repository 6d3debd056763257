// The paper's study end to end (docs/scenario.md): PNDSC against NDSC over the full 70 s,
// through `flotilla compare` as the README runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace flotilla::test::paper_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(PaperSection3, PndscAgainstNdscOverTheFullRun) {
  const std::string out = temp_dir("paper_section3");
  const CommandResult r = run_flotilla(
      "compare diagrams/paper/formation.json --variant adaptation=pndsc,ndsc --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  const json pndsc = json::parse(read_file(out + "/pndsc/metrics.json"));
  const json ndsc = json::parse(read_file(out + "/ndsc/metrics.json"));
  for (const json* m : {&pndsc, &ndsc}) {
    // Both track: the surface error at t* and the formation error over the last 20 s.
    EXPECT_LT((*m)["z1_final"].get<double>(), 0.02);
    EXPECT_LT((*m)["eF_max_last20"].get<double>(), 0.02);
    EXPECT_LT((*m)["eC_max_last20"].get<double>(), 0.02);
    // Vessel 1's learned W^T phi follows the true f after the transient: the RMS error
    // over the last 20 s is under 30 % of the RMS of f on every axis.
    for (int axis = 0; axis < 3; ++axis) {
      const double error = (*m)["f1_rms_error_last20"][axis].get<double>();
      const double scale = (*m)["f1_rms_last20"][axis].get<double>();
      EXPECT_GT(scale, 0.1) << "axis " << axis;
      EXPECT_LT(error, 0.3 * scale) << "axis " << axis;
    }
  }
  // The paper's claim: PNDSC learns smoothly, ||W_hat_dot||_L2 at least ten times smaller
  // for every vessel; and its control effort varies less.
  ASSERT_EQ(pndsc["wdot_L2"].size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_GT(pndsc["wdot_L2"][i].get<double>(), 0.0);
    EXPECT_LT(10.0 * pndsc["wdot_L2"][i].get<double>(), ndsc["wdot_L2"][i].get<double>())
        << "vessel " << i + 1;
    EXPECT_LT(pndsc["tau_tv"][i].get<double>(), ndsc["tau_tv"][i].get<double>())
        << "vessel " << i + 1;
    EXPECT_EQ(pndsc["tau_peak"][i].size(), 3u);
  }

  // The table and the five figures.
  const std::string table = read_file(out + "/comparison.md");
  for (const char* metric : {"wdot_L2", "nut_L2", "z2_L2", "tau_L2", "tau_peak", "tau_tv",
                             "z1_final", "eF_max_last20", "eC_max_last20"})
    EXPECT_NE(table.find(std::string("| ") + metric + " |"), std::string::npos) << metric;
  for (const char* figure : {"fig4_trajectories", "fig5_outputs", "fig6_learning_ndsc",
                             "fig7_learning_pndsc", "fig8_inputs"}) {
    const fs::path png = fs::path(out) / "figures" / (std::string(figure) + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 20000u) << png;
  }
  // The log has the columns the issue names, on the 0.01 s grid over [0, 70].
  const Csv log = read_csv(out + "/pndsc/signals.csv");
  EXPECT_EQ(log.rows(), 7001u);
  for (int i = 1; i <= 5; ++i)
    for (const char* c : {"x", "y", "psi", "u", "v", "r"})
      EXPECT_NO_THROW(log.at(c + std::to_string(i)));
  for (const char* c : {"tau1_u", "tau5_r", "z1norm", "eF", "eC", "f1_u", "f1_v", "f1_r", "fhat1_u",
                        "fhat1_v", "fhat1_r"})
    EXPECT_NO_THROW(log.at(c)) << c;
}

}  // namespace
}  // namespace flotilla::test::paper_test

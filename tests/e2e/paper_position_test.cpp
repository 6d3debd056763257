// The paper's Section 4 end to end: formation tracking from relative positions only,
// against Section 3's velocity information, both with PNDSC learning.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace flotilla::test::paper_position_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(PaperSection4, PositionOnlyTracksAndOmegaHatFollowsOmega) {
  const std::string out = temp_dir("paper_section4");
  const CommandResult r = run_flotilla(
      "compare diagrams/paper/formation.json --variant information=velocity,position --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json position = json::parse(read_file(out + "/position/metrics.json"));
  const json velocity = json::parse(read_file(out + "/velocity/metrics.json"));
  const json report = json::parse(read_file(out + "/position/run.json"));
  EXPECT_EQ(report["variants"]["vessel1/information"], "position");
  EXPECT_EQ(report["variants"]["vessel1/adaptation"], "pndsc");

  // The position-only run tracks.
  EXPECT_LT(position["z1_final"].get<double>(), 0.05);
  EXPECT_LT(position["eF_max_last20"].get<double>(), 0.05);
  // omega_hat follows omega after the transient: over the last 20 s the RMS error is
  // under 10 % of omega's RMS (the leakage k_omega biases omega_hat by about 3 %,
  // docs/scenario.md section 7).
  double error2 = 0.0, scale2 = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    error2 += std::pow(position["om1_rms_error_last20"][axis].get<double>(), 2);
    scale2 += std::pow(position["om1_rms_last20"][axis].get<double>(), 2);
  }
  EXPECT_GT(std::sqrt(scale2), 0.1);
  EXPECT_LT(std::sqrt(error2), 0.1 * std::sqrt(scale2));
  EXPECT_GT(std::sqrt(error2), 0.0);  // an estimate, not the true signal
  // With velocity information the virtual law uses the true omega itself.
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_EQ(velocity["om1_rms_error_last20"][axis].get<double>(), 0.0);

  for (const char* figure : {"fig4_trajectories", "fig5_outputs", "fig8_inputs", "omega_estimate"})
    EXPECT_TRUE(fs::exists(fs::path(out) / "figures" / (std::string(figure) + ".png"))) << figure;
  const Csv log = read_csv(out + "/position/signals.csv");
  for (const char* c : {"om1_u", "om1_v", "om1_r", "omhat1_u", "omhat1_v", "omhat1_r"})
    EXPECT_NO_THROW(log.at(c)) << c;
}

TEST(PaperSection4, CompareRejectsAnUnknownVariantOrChoice) {
  const CommandResult unknown_variant = run_flotilla(
      "compare diagrams/paper/formation.json --variant informaton=velocity,position "
      "--out " +
      temp_dir("paper_bad_variant"));
  EXPECT_EQ(unknown_variant.exit_code, 2);
  EXPECT_NE(unknown_variant.err.find("no variant 'informaton'"), std::string::npos)
      << unknown_variant.err;
  const CommandResult unknown_choice = run_flotilla(
      "compare diagrams/paper/formation.json --variant information=velocity,radar "
      "--out " +
      temp_dir("paper_bad_choice"));
  EXPECT_EQ(unknown_choice.exit_code, 2);
  EXPECT_NE(unknown_choice.err.find("no choice 'radar'"), std::string::npos) << unknown_choice.err;
  EXPECT_NE(unknown_choice.err.find("choices: velocity, position"), std::string::npos)
      << unknown_choice.err;
}

}  // namespace
}  // namespace flotilla::test::paper_position_test

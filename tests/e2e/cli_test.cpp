// The flotilla command line on every diagram of the repository.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "framework/engine/registry.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::test::cli_test {
namespace {

class EveryDiagram : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDiagram, CheckDescribesBlocksStatesSampleTimesAndOrder) {
  const CommandResult r = run_flotilla("check " + GetParam());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("blocks:"), std::string::npos);
  EXPECT_NE(r.out.find("continuous states"), std::string::npos);
  EXPECT_NE(r.out.find("sample times"), std::string::npos);
  EXPECT_NE(r.out.find("execution order:"), std::string::npos);
  EXPECT_NE(r.out.find("1. "), std::string::npos);
}

TEST_P(EveryDiagram, GraphWritesDot) {
  const CommandResult r = run_flotilla("graph " + GetParam());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("digraph ", 0), 0u);
  EXPECT_NE(r.out.find(" -> "), std::string::npos);
  EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n");
}

TEST_P(EveryDiagram, RunsToCompletionTwiceWithByteIdenticalCsv) {
  const std::string name = std::filesystem::path(GetParam()).stem().string();
  const std::string a = temp_dir("run_a_" + name);
  const std::string b = temp_dir("run_b_" + name);
  const CommandResult ra = run_flotilla("run " + GetParam() + " --out " + a);
  const CommandResult rb = run_flotilla("run " + GetParam() + " --out " + b);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  const std::string csv = read_file(a + "/signals.csv");
  EXPECT_GT(csv.size(), 100u);
  EXPECT_EQ(csv, read_file(b + "/signals.csv"));
  const auto report = nlohmann::json::parse(read_file(a + "/run.json"));
  // A diagram with a Stop block ends there (it is run to its end: status "stopped").
  const bool stops =
      read_file(source_dir() + "/" + GetParam()).find("\"type\": \"Stop\"") != std::string::npos;
  EXPECT_EQ(report["status"], stops ? "stopped" : "completed");
  EXPECT_GT(report["statistics"]["steps"].get<long>(), 0);
  EXPECT_GT(report["statistics"]["rhs_evaluations"].get<long>(), 0);
  EXPECT_GE(report["statistics"]["wall_seconds"].get<double>(), 0.0);
  EXPECT_TRUE(report["solver"].contains("rtol"));
  EXPECT_TRUE(report.contains("variants"));
  EXPECT_EQ(read_csv(a + "/signals.csv").rows(),
            report["statistics"]["output_rows"].get<std::size_t>());
}

INSTANTIATE_TEST_SUITE_P(Repository, EveryDiagram, ::testing::ValuesIn(diagram_files(false)),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Cli, BlocksListsEveryTypeWithPortsAndParameters) {
  const CommandResult r = run_flotilla("blocks");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const BlockType* type : Registry::global().all())
    EXPECT_NE(("\n" + r.out).find("\n" + type->name + "  ["), std::string::npos) << type->name;
  EXPECT_NE(r.out.find("param gain"), std::string::npos);
  EXPECT_NE(r.out.find("in   u"), std::string::npos);
}

TEST(Cli, VariantOnTheCommandLineChangesTheResultAndIsRecorded) {
  const std::string a = temp_dir("variant_step");
  const std::string b = temp_dir("variant_sine");
  const std::string diagram = "diagrams/examples/mass_spring_damper.json";
  ASSERT_EQ(run_flotilla("run " + diagram + " --out " + a).exit_code, 0);
  ASSERT_EQ(run_flotilla("run " + diagram + " --variant force=sine --out " + b).exit_code, 0);
  EXPECT_NE(read_file(a + "/signals.csv"), read_file(b + "/signals.csv"));
  EXPECT_EQ(nlohmann::json::parse(read_file(a + "/run.json"))["variants"]["force"], "step");
  EXPECT_EQ(nlohmann::json::parse(read_file(b + "/run.json"))["variants"]["force"], "sine");
}

TEST(Cli, ParamAndSolverOverridesApply) {
  const std::string dir = temp_dir("overrides");
  const CommandResult r = run_flotilla(
      "run diagrams/examples/mass_spring_damper.json --param k=9 --param \"c=2*0.3\" "
      "--t-final 2 --solver adams --rtol 1e-8 --output-interval 0.5 --out " +
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(read_file(dir + "/run.json"));
  EXPECT_EQ(report["parameters"]["k"], 9.0);
  EXPECT_DOUBLE_EQ(report["parameters"]["c"].get<double>(), 0.6);
  EXPECT_EQ(report["solver"]["method"], "adams");
  EXPECT_EQ(report["solver"]["t_final"], 2.0);
  const Csv csv = read_csv(dir + "/signals.csv");
  EXPECT_EQ(csv.rows(), 5u);  // 0, 0.5, ..., 2
  EXPECT_EQ(csv.at("time").back(), 2.0);
}

TEST(Cli, HelpOnEachCommand) {
  for (const char* cmd :
       {"--help", "run --help", "check --help", "blocks --help", "graph --help"}) {
    const CommandResult r = run_flotilla(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
}

}  // namespace
// An --out folder may hold any character: gnuplot's command line quotes it as one word, so
// a quote and a ';' in it neither break the figures nor run anything.
TEST(Cli, FiguresOfAFolderWithAQuoteAndASemicolon) {
  const std::string dir = temp_dir("quote_in_out");
  const std::string out = dir + "/it's; touch pwned";
  const CommandResult r = run_flotilla(
      "compare diagrams/examples/mass_spring_damper.json --variant force=step,sine --t-final 2 "
      "--out \"" +
      out + "\"");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/figures/response.png")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(source_dir() + "/pwned"));
  EXPECT_FALSE(std::filesystem::exists(out + "/figures/pwned"));
}

}  // namespace flotilla::test::cli_test

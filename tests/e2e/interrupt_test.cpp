// An interrupted run (SIGINT) stops cleanly: exit code 2, run.json.partial says so, and the
// CSV (signals.csv.partial: only a completed run is signals.csv) holds every row up to the
// interruption. tests/e2e/survive_test.cpp has the other signals, commands and a previous
// run in the folder.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace flotilla::test::interrupt_test {
namespace {

TEST(Interrupt, SigintKeepsTheLogAndRecordsTheStatus) {
  const std::string dir = temp_dir("interrupt");
  // Van der Pol over 10^7 s takes far longer than the one second before SIGINT (its 10^9
  // output rows are beyond the default limits, raised here: the run is never finished).
  const std::string cmd = "cd '" + source_dir() + "' && timeout --preserve-status -s INT 1 '" +
                          flotilla_binary() +
                          "' run diagrams/examples/van_der_pol_stiff.json --t-final 1e7 --max-rows "
                          "1e10 --max-log-bytes 1e12 --out '" +
                          dir + "' > '" + dir + "/out.txt' 2> '" + dir + "/err.txt'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << read_file(dir + "/err.txt");
  const auto report = nlohmann::json::parse(read_file(dir + "/run.json.partial"));
  EXPECT_EQ(report["status"], "interrupted");
  const double end = report["end_time"].get<double>();
  EXPECT_GT(end, 0.0);
  EXPECT_LT(end, 1e7);
  const Csv csv = read_csv(dir + "/signals.csv.partial");  // parses: every row complete
  ASSERT_GT(csv.rows(), 10u);
  EXPECT_LE(csv.at("time").back(), end);
  EXPECT_GE(csv.at("time").back(), end - 0.5);  // the last row is the last output time
  EXPECT_NE(read_file(dir + "/err.txt").find("interrupted at t ="), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/signals.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run.json"));
}

}  // namespace
}  // namespace flotilla::test::interrupt_test

// A run whose solver fails midway stops with a clear message and exit code 2, and
// keeps every row it logged until then (in signals.csv.partial and run.json.partial: only a
// completed run is signals.csv and run.json).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace flotilla::test::failure_test {
namespace {

// x' = x^2, x(0) = 1: x(t) = 1 / (1 - t) escapes to infinity at t = 1.
const char* kFiniteEscape = R"({
  "blocks": [
    {"name": "x", "type": "Integrator", "params": {"initial_condition": 1.0}},
    {"name": "square", "type": "Product", "params": {"inputs": 2}}
  ],
  "connections": [
    {"from": "x.y", "to": ["square.u1", "square.u2"]},
    {"from": "square.y", "to": "x.u"}
  ],
  "log": {"x": "x.y"},
  "solver": {"method": "bdf", "rtol": 1e-8, "atol": 1e-10, "t_final": 2.0, "output_interval": 0.01}
})";

TEST(SolverFailure, FiniteEscapeKeepsTheLoggedRowsAndReportsTheTime) {
  const std::string dir = temp_dir("finite_escape");
  const std::string diagram = dir + "/escape.json";
  std::ofstream(diagram) << kFiniteEscape;
  const CommandResult r = run_flotilla("run " + diagram + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_FALSE(r.signalled);
  EXPECT_NE(r.err.find("flotilla: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("solver failed at t = 0.99"), std::string::npos) << r.err;

  const Csv csv = read_csv(dir + "/out/signals.csv.partial");
  ASSERT_GT(csv.rows(), 90u);
  const auto& t = csv.at("time");
  const auto& x = csv.at("x");
  EXPECT_LT(t.back(), 1.0);
  EXPECT_GE(t.back(), 0.98);
  // The rows are the true solution: to 1e-5 up to t = 0.9, to 1e-3 as the blow-up nears
  // (the problem's condition number grows like 1 / (1 - t)^2).
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(x[i], 1.0 / (1.0 - t[i]), (t[i] <= 0.9 ? 1e-5 : 1e-3) * x[i]) << "t = " << t[i];

  const auto report = nlohmann::json::parse(read_file(dir + "/out/run.json.partial"));
  EXPECT_EQ(report["status"], "failed");
  EXPECT_NE(report["message"].get<std::string>().find("solver failed"), std::string::npos);
  EXPECT_GT(report["end_time"].get<double>(), 0.99);
  EXPECT_LT(report["end_time"].get<double>(), 1.0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/signals.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/run.json"));
}

// The message says why: the solution grows without bound, which state, from what; the
// step stopped at the minimum step (1000 units of roundoff of t = 1: 2.2e-13) instead of
// creeping on to 1e-152.
TEST(SolverFailure, FiniteEscapeSaysTheSolutionGrowsWithoutBoundAndWhichState) {
  const std::string dir = temp_dir("finite_escape_message");
  const std::string diagram = dir + "/escape.json";
  std::ofstream(diagram) << kFiniteEscape;
  const CommandResult r = run_flotilla("run " + diagram + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the step fell to the minimum step 2.22e-13 (1000 units of roundoff of t, "
                       "solver.min_step)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the solution grows without bound near t = 0.9999"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("'x' (" + diagram + ": /blocks/0) is "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(1 at t = 0)"), std::string::npos) << r.err;
  const auto report = nlohmann::json::parse(read_file(dir + "/out/run.json.partial"));
  EXPECT_EQ(report["solver"]["min_step"].get<double>(), 0.0);  // the automatic rule
  // BDF's own solution escapes a little before the true one (x is 1e11 where
  // 1 / (1 - t) is 2e6), within 1e-5 of the singularity.
  EXPECT_GT(report["end_time"].get<double>(), 1.0 - 1e-5);
  EXPECT_LT(report["end_time"].get<double>(), 1.0);
}

// Two gains of 1e308 in series overflow to inf: the message names the second, the first
// block whose output is not finite, and says its inputs are finite.
TEST(SolverFailure, OverflowNamesTheFirstBlockWhoseOutputIsNotFinite) {
  const std::string dir = temp_dir("gain_overflow");
  const std::string diagram = dir + "/overflow.json";
  std::ofstream(diagram) << R"({
  "blocks": [
    {"name": "one", "type": "Constant", "params": {"value": 1.0}},
    {"name": "g1", "type": "Gain", "params": {"gain": 1e308}},
    {"name": "g2", "type": "Gain", "params": {"gain": 1e308}},
    {"name": "x", "type": "Integrator"}
  ],
  "connections": [
    {"from": "one.y", "to": "g1.u"}, {"from": "g1.y", "to": "g2.u"}, {"from": "g2.y", "to": "x.u"}
  ],
  "log": {"x": "x.y"},
  "solver": {"t_final": 1.0, "output_interval": 0.1}
})";
  for (const char* method : {"bdf", "adams", "rk4"}) {
    SCOPED_TRACE(method);
    const CommandResult r =
        run_flotilla("run " + diagram + " --solver " + method + " --out " + dir + "/out_" + method);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("the first block whose output is not finite is 'g2' (" + diagram +
                         ": /blocks/2): its output y is inf at t = 0"),
              std::string::npos)
        << r.err;
  }
}

}  // namespace
}  // namespace flotilla::test::failure_test

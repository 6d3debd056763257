// A run whose solver fails midway stops with a clear message and exit code 2, and
// keeps every row it logged until then (in signals.csv.partial and run.json.partial: only a
// completed run is signals.csv and run.json).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace flotilla::test {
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

}  // namespace
}  // namespace flotilla::test

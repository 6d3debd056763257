// The switching blocks in small diagrams run by the Simulator with CVODE (rtol 1e-10): each
// event's time against its closed form within 1e-9, its row in DIR/events.csv, and the
// outputs between events against the closed form (through an Integrator of them).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "framework/io/json_loader.hpp"
#include "framework/studies/run_directory.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::switching_diagrams_test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;

struct EventRow {
  double time;
  std::string block;
  std::string what;
};

struct DiagramRun {
  RunResult result;
  std::vector<EventRow> events;  // DIR/events.csv
  test::Csv signals;             // DIR/signals.csv
  std::string dir;
};

std::vector<EventRow> read_events(const std::string& path) {
  std::istringstream lines(test::read_file(path));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "time,block,event");
  std::vector<EventRow> out;
  while (std::getline(lines, line)) {
    const std::size_t a = line.find(',');
    const std::size_t b = line.find(',', a + 1);
    out.push_back(
        {std::stod(line.substr(0, a)), line.substr(a + 1, b - a - 1), line.substr(b + 1)});
  }
  return out;
}

// `blocks` and `connections` (JSON arrays) and `log` with the solver at rtol 1e-10, run to
// `t_final` into a fresh directory. With max_step 0.1: the surfaces here read sources that no
// state depends on, so nothing else keeps CVODE's steps (up to seconds long where the states'
// derivatives are constant) from stepping over both crossings of a sine (the sign at the two
// ends of the step is the same); Simulink's default max step, (t_final - t_start) / 50, plays
// the same part.
DiagramRun run_diagram(const std::string& name, const std::string& blocks,
                       const std::string& connections, const std::string& log, double t_final) {
  DiagramRun run;
  run.dir = test::temp_dir("switching_" + name);
  const std::string path = run.dir + "/" + name + ".json";
  std::ofstream(path) << R"({"blocks": )" << blocks << R"(, "connections": )" << connections
                      << R"(, "log": )" << log
                      << R"(, "solver": {"method": "bdf", "rtol": 1e-10, "atol": 1e-12, )"
                      << R"("max_step": 0.1, "t_final": )" << t_final
                      << R"(, "output_interval": 0.05}})";
  const LoadedDiagram diagram = load_diagram(path);
  run.result = run_to_directory(diagram, diagram.solver, run.dir + "/out");
  run.events = read_events(run.dir + "/out/events.csv");
  run.signals = test::read_csv(run.dir + "/out/signals.csv");
  return run;
}

void expect_events(const DiagramRun& run, const std::vector<EventRow>& expected) {
  ASSERT_EQ(run.events.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    SCOPED_TRACE("event " + std::to_string(k));
    EXPECT_NEAR(run.events[k].time, expected[k].time, kTol);
    EXPECT_EQ(run.events[k].block, expected[k].block);
    EXPECT_EQ(run.events[k].what, expected[k].what);
  }
  EXPECT_EQ(run.result.stats.events, static_cast<int>(expected.size()));
}

// The last logged value of `column`.
double final_value(const DiagramRun& run, const std::string& column) {
  return run.signals.at(column).back();
}

// sin t against 0.5: u1 (1) passes from pi/6 to 5pi/6, u3 (-1) elsewhere. The integral of y
// to t = 3 is -pi/6 + 4pi/6 - (3 - 5pi/6) = 4pi/3 - 3.
TEST(SwitchingDiagrams, SwitchOnASine) {
  const DiagramRun run =
      run_diagram("switch",
                  R"([{"name": "s", "type": "Sine"},
          {"name": "one", "type": "Constant", "params": {"value": 1}},
          {"name": "minus", "type": "Constant", "params": {"value": -1}},
          {"name": "sw", "type": "Switch", "params": {"threshold": 0.5}},
          {"name": "x", "type": "Integrator"}])",
                  R"([{"from": "one.y", "to": "sw.u1"}, {"from": "s.y", "to": "sw.u2"},
          {"from": "minus.y", "to": "sw.u3"}, {"from": "sw.y", "to": "x.u"}])",
                  R"({"y": "sw.y", "x": "x.y"})", 3.0);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  expect_events(run, {{kPi / 6, "sw", "rising"}, {5 * kPi / 6, "sw", "falling"}});
  EXPECT_NEAR(final_value(run, "x"), 4 * kPi / 3 - 3, kTol);
  EXPECT_EQ(final_value(run, "y"), -1.0);
}

// control = 2 + 1.5 sin t over inputs 10, 20, 30: through 3 rising at asin(2/3) and falling at
// pi - asin(2/3), through 2 falling at pi, through 1 falling at pi + asin(2/3) (below 1: out
// of range, the last input) and rising at 2 pi - asin(2/3) (and through 2 at 2 pi, after the
// end).
TEST(SwitchingDiagrams, MultiportSwitchOnASine) {
  const double a = std::asin(2.0 / 3.0);
  const DiagramRun run =
      run_diagram("multiport",
                  R"([{"name": "c", "type": "Sine", "params": {"amplitude": 1.5, "bias": 2}},
          {"name": "k10", "type": "Constant", "params": {"value": 10}},
          {"name": "k20", "type": "Constant", "params": {"value": 20}},
          {"name": "k30", "type": "Constant", "params": {"value": 30}},
          {"name": "mp", "type": "MultiportSwitch"},
          {"name": "x", "type": "Integrator"}])",
                  R"([{"from": "c.y", "to": "mp.control"}, {"from": "k10.y", "to": "mp.u1"},
          {"from": "k20.y", "to": "mp.u2"}, {"from": "k30.y", "to": "mp.u3"},
          {"from": "mp.y", "to": "x.u"}])",
                  R"({"x": "x.y"})", 6.2);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  expect_events(run, {{a, "mp", "control=3:rising"},
                      {kPi - a, "mp", "control=3:falling"},
                      {kPi, "mp", "control=2:falling"},
                      {kPi + a, "mp", "control=1:falling"},
                      {2 * kPi - a, "mp", "control=1:rising"}});
  // u2 to asin(2/3), u3 to pi - a, u2 to pi, u1 to pi + a, u3 to 2pi - a, then u1.
  const double x =
      20 * a + 30 * (kPi - 2 * a) + 20 * a + 10 * a + 30 * (kPi - 2 * a) + 10 * (6.2 - 2 * kPi + a);
  EXPECT_NEAR(final_value(run, "x"), x, 1e-8);
}

// sin t into a relay with points +-0.5 and outputs 1, -1: off at the start (u(0) = 0 is
// between), on at pi/6, off at 7pi/6, on at 13pi/6.
TEST(SwitchingDiagrams, RelayHysteresisOnASine) {
  const DiagramRun run = run_diagram(
      "relay",
      R"([{"name": "s", "type": "Sine"},
          {"name": "r", "type": "Relay", "params": {"on_switch_value": 0.5,
            "off_switch_value": -0.5, "off_output_value": -1}},
          {"name": "x", "type": "Integrator"}])",
      R"([{"from": "s.y", "to": "r.u"}, {"from": "r.y", "to": "x.u"}])", R"({"x": "x.y"})", 7.0);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  expect_events(run, {{kPi / 6, "r", "on:rising"},
                      {7 * kPi / 6, "r", "off:falling"},
                      {13 * kPi / 6, "r", "on:rising"}});
  EXPECT_NEAR(final_value(run, "x"), -kPi / 6 + kPi - kPi + (7.0 - 13 * kPi / 6), kTol);
}

// sin t through 0.5 rising only: hits at pi/6 and 13pi/6, not at 5pi/6.
TEST(SwitchingDiagrams, HitCrossingOnASine) {
  const DiagramRun run = run_diagram("hit",
                                     R"([{"name": "s", "type": "Sine"},
          {"name": "hit", "type": "HitCrossing", "params": {"offset": 0.5,
            "direction": "rising"}},
          {"name": "x", "type": "Integrator"}])",
                                     R"([{"from": "s.y", "to": ["hit.u", "x.u"]}])",
                                     R"({"hit": "hit.y", "x": "x.y"})", 7.5);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  expect_events(run, {{kPi / 6, "hit", "rising"}, {13 * kPi / 6, "hit", "rising"}});
  for (double y : run.signals.at("hit")) EXPECT_EQ(y, 0.0);  // 1 only at the hits' instants
  // The integral of sin t: CVODE's global error at rtol 1e-10 (1.6e-8 here), not an event's.
  EXPECT_NEAR(final_value(run, "x"), 1.0 - std::cos(7.5), 1e-7);
}

// sin t > 0.5 from pi/6 to 5pi/6: the integral of y is 2pi/3.
TEST(SwitchingDiagrams, RelationalOperatorOnASine) {
  const DiagramRun run =
      run_diagram("relational",
                  R"([{"name": "s", "type": "Sine"},
          {"name": "half", "type": "Constant", "params": {"value": 0.5}},
          {"name": "gt", "type": "RelationalOperator", "params": {"operator": ">"}},
          {"name": "x", "type": "Integrator"}])",
                  R"([{"from": "s.y", "to": "gt.u1"}, {"from": "half.y", "to": "gt.u2"},
          {"from": "gt.y", "to": "x.u"}])",
                  R"({"x": "x.y"})", 3.0);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  expect_events(run, {{kPi / 6, "gt", "rising"}, {5 * kPi / 6, "gt", "falling"}});
  EXPECT_NEAR(final_value(run, "x"), 2 * kPi / 3, kTol);
}

// t >= 1 AND t <= 2 (two RelationalOperators on a Clock): the AND is 1 on [1, 2], its integral
// 1; the events are the operators'.
TEST(SwitchingDiagrams, LogicalOperatorOfTwoRelations) {
  const DiagramRun run = run_diagram(
      "logical",
      R"([{"name": "t", "type": "Clock"},
          {"name": "one", "type": "Constant", "params": {"value": 1}},
          {"name": "two", "type": "Constant", "params": {"value": 2}},
          {"name": "after", "type": "RelationalOperator", "params": {"operator": ">="}},
          {"name": "before", "type": "RelationalOperator", "params": {"operator": "<="}},
          {"name": "both", "type": "LogicalOperator", "params": {"operator": "AND"}},
          {"name": "x", "type": "Integrator"}])",
      R"([{"from": "t.y", "to": ["after.u1", "before.u1"]}, {"from": "one.y", "to": "after.u2"},
          {"from": "two.y", "to": "before.u2"}, {"from": "after.y", "to": "both.u1"},
          {"from": "before.y", "to": "both.u2"}, {"from": "both.y", "to": "x.u"}])",
      R"({"x": "x.y"})", 3.0);
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  expect_events(run, {{1.0, "after", "rising"}, {2.0, "before", "rising"}});
  EXPECT_NEAR(final_value(run, "x"), 1.0, kTol);
}

// A Clock compared with 2.5 (>=) into Stop: the relation's crossing is located at 2.5 and
// the major step after it stops the run there. Needs the simulator's major steps (calls of
// Block::major_step), which the lead wires in the engine.
constexpr const char* kStopBlocks =
    R"([{"name": "t", "type": "Clock"},
        {"name": "limit", "type": "Constant", "params": {"value": 2.5}},
        {"name": "reached", "type": "RelationalOperator", "params": {"operator": ">="}},
        {"name": "stop", "type": "Stop"},
        {"name": "x", "type": "Integrator"}])";
constexpr const char* kStopConnections =
    R"([{"from": "t.y", "to": ["reached.u1", "x.u"]}, {"from": "limit.y", "to": "reached.u2"},
        {"from": "reached.y", "to": "stop.u"}])";

TEST(SwitchingDiagrams, StopEndsTheRunAtARelationsCrossing) {
  const DiagramRun run = run_diagram("stop", kStopBlocks, kStopConnections, R"({"x": "x.y"})", 5.0);
  ASSERT_EQ(run.result.status, RunResult::Status::kStopped) << run.result.message;
  EXPECT_NEAR(run.result.end_time, 2.5, kTol);
  EXPECT_NE(run.result.message.find("stopped by block 'stop'"), std::string::npos)
      << run.result.message;
  EXPECT_NE(run.result.message.find("its input is non-zero (u = 1)"), std::string::npos)
      << run.result.message;
  expect_events(run, {{2.5, "reached", "rising"}});
  const auto& t = run.signals.at("time");
  const auto& x = run.signals.at("x");
  ASSERT_FALSE(t.empty());
  EXPECT_LE(t.back(), 2.5 + kTol);
  EXPECT_GE(t.back(), 2.45 - kTol);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(x[i], t[i] * t[i] / 2, 1e-9);
}

// The same through `flotilla run`: exit 0, "stopped" in run.json, the CSV up to 2.5.
TEST(SwitchingDiagrams, StopThroughTheCommandLine) {
  const std::string dir = test::temp_dir("switching_stop_cli");
  std::ofstream(dir + "/stop.json")
      << R"({"blocks": )" << kStopBlocks << R"(, "connections": )" << kStopConnections
      << R"(, "log": {"x": "x.y"}, "solver": {"rtol": 1e-10, "atol": 1e-12, "t_final": 5,)"
      << R"( "output_interval": 0.1}})";
  const test::CommandResult r =
      test::run_flotilla("run " + dir + "/stop.json --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto report = nlohmann::json::parse(test::read_file(dir + "/out/run.json"));
  EXPECT_EQ(report["status"], "stopped");
  EXPECT_NEAR(report["end_time"].get<double>(), 2.5, kTol);
  const test::Csv csv = test::read_csv(dir + "/out/signals.csv");
  ASSERT_GE(csv.rows(), 25u);
  EXPECT_NEAR(csv.at("time")[24], 2.4, 1e-12);
  EXPECT_LE(csv.at("time").back(), 2.5 + kTol);
  const std::vector<EventRow> events = read_events(dir + "/out/events.csv");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].time, 2.5, kTol);
  EXPECT_EQ(events[0].block, "reached");
}

}  // namespace
}  // namespace flotilla::switching_diagrams_test

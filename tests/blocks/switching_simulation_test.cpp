// The switching math blocks (Saturation, DeadZone, Sign, Abs, CoulombViscousFriction,
// Quantizer, MinMax) in whole diagrams run by the Simulator with CVODE: Sine sources into
// the block, an Integrator after it. The event times against the closed form (asin of
// the threshold) within 1e-9 at rtol 1e-10, the events.csv rows, and the integral of the
// block's output against its closed form (so that the output by mode is the right one
// between the events).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/studies/run_directory.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::switching_simulation_test {
namespace {

using std::numbers::pi;
using testing::make_block;

struct Outcome {
  RunResult result;
  std::vector<MemoryEventSink::Event> events;
  Eigen::VectorXd integral;           // int.y at the final time
  std::vector<std::string> csv_rows;  // events.csv, without its header
};

// sources[k] (Sine parameters) into input k of a block `type` named "blk", whose output
// an Integrator "int" integrates from 0 to final_time.
System diagram(const std::string& type, const Json& params, const std::vector<Json>& sources) {
  DiagramBuilder b;
  Block& block = b.add("blk", make_block(type, params));
  const int width = block.output_ports()[0].width;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const std::string src = "src" + std::to_string(k + 1);
    b.add(src, make_block("Sine", sources[k]));
    b.connect(src + ".y", "blk." + block.input_ports()[k].name);
  }
  b.add("int", make_block("Integrator", {{"width", width}}));
  b.connect("blk.y", "int.u");
  return std::move(b).build();
}

SolverSettings tight(double final_time) {
  SolverSettings s;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-12;
  s.final_time = final_time;
  s.output_interval = final_time / 4.0;
  return s;
}

std::vector<std::string> events_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,block,event");
  while (std::getline(in, line)) rows.push_back(line);
  return rows;
}

Outcome run(const std::string& type, const Json& params, const std::vector<Json>& sources,
            double final_time) {
  Outcome out;
  const System system = diagram(type, params, sources);
  Simulator sim(system, tight(final_time));
  MemorySink sink;
  MemoryEventSink events;
  RunOptions options;
  options.events = &events;
  const int width = system.blocks()[0].block->output_ports()[0].width;
  std::vector<std::pair<std::string, std::string>> log;
  for (int i = 0; i < width; ++i)
    log.push_back({"x" + std::to_string(i), "int.y[" + std::to_string(i) + "]"});
  out.result = sim.run(resolve_log(system, log), sink, options);
  out.events = events.events();
  out.integral.resize(width);
  for (int i = 0; i < width; ++i) out.integral[i] = sink.column("x" + std::to_string(i)).back();
  // The same run to a directory, for events.csv.
  const auto dir = std::filesystem::temp_directory_path() / ("flotilla_switching_" + type);
  std::filesystem::remove_all(dir);
  LoadedDiagram loaded;
  loaded.file = type + " (test)";
  loaded.system = diagram(type, params, sources);
  loaded.solver = tight(final_time);
  loaded.log = log;
  const RunResult r = run_to_directory(loaded, loaded.solver, (dir / "out").string());
  EXPECT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  out.csv_rows = events_csv(dir / "out" / "events.csv");
  std::filesystem::remove_all(dir);
  return out;
}

// Expects the run's events at `times` (within 1e-9) with these `what`s, from block "blk",
// and the events.csv rows to say the same.
void expect_events(const Outcome& r, const std::vector<double>& times,
                   const std::vector<std::string>& what) {
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  ASSERT_EQ(r.events.size(), times.size());
  ASSERT_EQ(r.csv_rows.size(), times.size());
  EXPECT_EQ(r.result.stats.events, static_cast<int>(times.size()));
  for (std::size_t k = 0; k < times.size(); ++k) {
    SCOPED_TRACE("event " + std::to_string(k));
    EXPECT_NEAR(r.events[k].time, times[k], 1e-9);
    EXPECT_EQ(r.events[k].block, "blk");
    EXPECT_EQ(r.events[k].what, what[k]);
    const std::string& row = r.csv_rows[k];
    EXPECT_EQ(row.substr(row.find(',')), ",blk," + what[k]);
    EXPECT_NEAR(std::stod(row.substr(0, row.find(','))), times[k], 1e-9);
  }
}

const Json kSin = {{"frequency", 1.0}};
const Json kCos = {{"frequency", 1.0}, {"phase", pi / 2}};

TEST(SwitchingSimulation, SaturationSwitchesAtItsLimits) {
  const Outcome r = run("Saturation", {{"lower", -0.5}, {"upper", 0.5}}, {kSin}, 2 * pi);
  expect_events(r, {pi / 6, 5 * pi / 6, 7 * pi / 6, 11 * pi / 6},
                {"upper:rising", "upper:falling", "lower:falling", "lower:rising"});
  // Over a period the clipped sine integrates to 0; over [0, pi] to 2 - sqrt 3 + pi / 3.
  EXPECT_NEAR(r.integral[0], 0.0, 1e-8);
  const Outcome half = run("Saturation", {{"lower", -0.5}, {"upper", 0.5}}, {kSin}, pi);
  EXPECT_NEAR(half.integral[0], 2.0 - std::sqrt(3.0) + pi / 3, 1e-8);
}

TEST(SwitchingSimulation, DeadZoneSwitchesAtBothEnds) {
  const Outcome r = run("DeadZone", Json::object(), {kSin}, pi);
  expect_events(r, {pi / 6, 5 * pi / 6}, {"upper:rising", "upper:falling"});
  // The integral of sin t - 1/2 over [pi / 6, 5 pi / 6].
  EXPECT_NEAR(r.integral[0], std::sqrt(3.0) - pi / 3, 1e-8);
}

TEST(SwitchingSimulation, SignSwitchesAtZero) {
  const Outcome r = run("Sign", Json::object(), {kCos}, 5.0);
  expect_events(r, {pi / 2, 3 * pi / 2}, {"falling", "rising"});
  // +1 until pi / 2, -1 until 3 pi / 2, +1 to 5.
  EXPECT_NEAR(r.integral[0], pi / 2 - pi + (5.0 - 3 * pi / 2), 1e-8);
}

TEST(SwitchingSimulation, AbsSwitchesAtTheKink) {
  const Outcome r = run("Abs", Json::object(), {kCos}, pi);
  expect_events(r, {pi / 2}, {"falling"});
  EXPECT_NEAR(r.integral[0], 2.0, 1e-8);
}

TEST(SwitchingSimulation, CoulombViscousFrictionSwitchesAtZero) {
  const Outcome r = run("CoulombViscousFriction", {{"offset", 0.5}, {"gain", 2.0}}, {kCos}, 2.0);
  expect_events(r, {pi / 2}, {"falling"});
  // 2 sin 2 + 0.5 (pi / 2 - (2 - pi / 2)).
  EXPECT_NEAR(r.integral[0], 2.0 * std::sin(2.0) + 0.5 * (pi - 2.0), 1e-8);
}

TEST(SwitchingSimulation, QuantizerJumpsAtTheHalfSteps) {
  const Outcome r = run("Quantizer", {{"quantization_interval", 0.5}}, {kSin}, pi);
  const double t1 = std::asin(0.25), t2 = std::asin(0.75);
  expect_events(r, {t1, t2, pi - t2, pi - t1},
                {"up:rising", "up:rising", "down:falling", "down:falling"});
  // Level 1 (y = 0.5) on [t1, t2] and [pi - t2, pi - t1], level 2 (y = 1) between.
  EXPECT_NEAR(r.integral[0], 0.5 * 2 * (t2 - t1) + 1.0 * (pi - 2 * t2), 1e-8);
}

TEST(SwitchingSimulation, MinMaxOfTwoInputsSwitchesWhereTheyCross) {
  const Outcome r = run("MinMax", {{"function", "max"}, {"inputs", 2}}, {kSin, kCos}, pi);
  expect_events(r, {pi / 4}, {"rising"});
  // cos until pi / 4, then sin: sin(pi / 4) + cos(pi / 4) + 1.
  EXPECT_NEAR(r.integral[0], std::sqrt(2.0) + 1.0, 1e-8);
}

TEST(SwitchingSimulation, MinMaxOverTheElementsOfOneInput) {
  const Json sin_cos = {{"frequency", 1.0}, {"phase", {0.0, pi / 2}}};
  const Outcome r = run("MinMax", {{"function", "min"}, {"width", 2}}, {sin_cos}, 3 * pi / 2);
  expect_events(r, {pi / 4, 5 * pi / 4}, {"rising", "rising"});
  // sin until pi / 4, cos until 5 pi / 4, sin to 3 pi / 2.
  const double expected = (1.0 - std::cos(pi / 4)) + (std::sin(5 * pi / 4) - std::sin(pi / 4)) +
                          (std::cos(5 * pi / 4) - std::cos(3 * pi / 2));
  EXPECT_NEAR(r.integral[0], expected, 1e-8);
}

}  // namespace
}  // namespace flotilla::switching_simulation_test

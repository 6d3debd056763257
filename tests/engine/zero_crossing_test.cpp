// State events: zero crossings located by CVODE's root finding, handled by the blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/studies/run_directory.hpp"
#include "tests/support/test_ball.hpp"

namespace flotilla::zero_crossing_test {
namespace {

using testing::Ball;
using testing::ball_system;
using testing::Bounce;
using testing::closed_form;
using testing::kE;
using testing::kG;
using testing::kH0;
using testing::tight;

TEST(ZeroCrossings, BouncingBallTenBouncesMatchTheClosedForm) {
  std::vector<Bounce> bounces;
  const System system = ball_system(true, &bounces);
  const std::vector<Bounce> exact = closed_form(10);
  Simulator sim(system, tight(exact.back().time + 0.1));
  MemorySink sink;
  MemoryEventSink events;
  RunOptions options;
  options.events = &events;
  const RunResult r = sim.run(resolve_log(system, {{"h", "ball.h"}}), sink, options);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  ASSERT_EQ(bounces.size(), 10u);
  for (std::size_t k = 0; k < exact.size(); ++k) {
    EXPECT_NEAR(bounces[k].time, exact[k].time, 1e-9 * exact[k].time) << "bounce " << k + 1;
    EXPECT_NEAR(bounces[k].rebound, exact[k].rebound, 1e-9 * exact[k].rebound)
        << "bounce " << k + 1;
  }
  ASSERT_EQ(events.events().size(), 10u);
  EXPECT_EQ(r.stats.events, 10);
  EXPECT_EQ(events.events()[0].block, "ball");
  EXPECT_EQ(events.events()[0].what, "falling");
  EXPECT_EQ(events.events()[0].time, bounces[0].time);
  // The ball never goes below the floor by more than the tolerance at the output times.
  for (double h : sink.column("h")) EXPECT_GT(h, -1e-6);
}

TEST(ZeroCrossings, WithoutTheSurfaceTheBallFallsThroughTheFloor) {
  const std::vector<Bounce> exact = closed_form(2);
  std::vector<Bounce> bounces;
  const System system = ball_system(false, &bounces);
  Simulator sim(system, tight(exact[1].time));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"h", "ball.h"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  EXPECT_TRUE(bounces.empty());
  EXPECT_EQ(r.stats.events, 0);
  // At the second bounce the true height is 0; this one is many metres below the floor.
  EXPECT_LT(sink.column("h").back(), -10.0);
}

// Two surfaces of one block and one of another, all crossing at t = 1 (x' = 1, x(0) = 0).
class Crosser final : public Block {
 public:
  Crosser(int surfaces, bool stop, std::vector<std::vector<Crossing>>* calls)
      : stop_(stop), calls_(calls) {
    declare_output("x", 1, false);
    declare_continuous_state(1);
    std::vector<ZeroCrossingSurface> s = {{"up", CrossingDirection::kRising},
                                          {"down", CrossingDirection::kFalling}};
    s.resize(static_cast<std::size_t>(surfaces));
    if (surfaces == 1) s[0].name = "";
    declare_zero_crossings(std::move(s));
    declare_modes(1);
  }
  void outputs(const Context& ctx) const override {
    ctx.output(0)[0] = ctx.state()[0] + ctx.modes()[0];
  }
  void derivatives(const Context&, VectorMap xdot) const override { xdot[0] = 1.0; }
  void zero_crossings(const Context& ctx, std::span<double> g) const override {
    g[0] = ctx.state()[0] - 1.0;
    if (g.size() > 1) g[1] = 1.0 - ctx.state()[0];
  }
  void on_zero_crossing(const Context& ctx, EventContext& event) const override {
    calls_->emplace_back(event.crossings().begin(), event.crossings().end());
    event.modes()[0] = ctx.modes()[0] + 10.0;
    if (stop_) event.request_stop("x reached 1");
  }

 private:
  bool stop_;
  std::vector<std::vector<Crossing>>* calls_;
};

TEST(ZeroCrossings, SimultaneousCrossingsAreOneEventInExecutionOrder) {
  std::vector<std::vector<Crossing>> calls_a, calls_b;
  DiagramBuilder b;
  b.add("a", std::make_unique<Crosser>(2, false, &calls_a));
  b.add("b", std::make_unique<Crosser>(1, false, &calls_b));
  const System system = std::move(b).build();
  SolverSettings s;
  s.final_time = 2.0;
  s.output_interval = 0.5;
  Simulator sim(system, s);
  MemorySink sink;
  MemoryEventSink events;
  RunOptions options;
  options.events = &events;
  const RunResult r = sim.run(resolve_log(system, {{"a", "a.x"}}), sink, options);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  ASSERT_EQ(calls_a.size(), 1u);
  ASSERT_EQ(calls_a[0].size(), 2u);
  EXPECT_EQ(calls_a[0][0].surface, 0);
  EXPECT_EQ(calls_a[0][0].direction, CrossingDirection::kRising);
  EXPECT_EQ(calls_a[0][1].surface, 1);
  EXPECT_EQ(calls_a[0][1].direction, CrossingDirection::kFalling);
  ASSERT_EQ(calls_b.size(), 1u);
  ASSERT_EQ(events.events().size(), 2u);
  EXPECT_EQ(events.events()[0].block, "a");
  EXPECT_EQ(events.events()[0].what, "up:rising down:falling");
  EXPECT_EQ(events.events()[1].block, "b");
  EXPECT_EQ(events.events()[1].what, "rising");
  EXPECT_NEAR(events.events()[0].time, 1.0, 1e-9);
  EXPECT_EQ(events.events()[0].time, events.events()[1].time);
  EXPECT_EQ(r.stats.events, 2);
  // The mode set by the handler holds: the output at t = 2 is x + 10.
  EXPECT_NEAR(sink.column("a").back(), 12.0, 1e-9);
  EXPECT_EQ(sim.modes()[0], 10.0);
}

TEST(ZeroCrossings, AHandlerCanStopTheRun) {
  std::vector<std::vector<Crossing>> calls;
  DiagramBuilder b;
  b.add("stopper", std::make_unique<Crosser>(1, true, &calls));
  const System system = std::move(b).build();
  SolverSettings s;
  s.final_time = 5.0;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "stopper.x"}}), sink);
  EXPECT_EQ(r.status, RunResult::Status::kStopped);
  EXPECT_NEAR(r.end_time, 1.0, 1e-9);
  EXPECT_NE(r.message.find("stopped by block 'stopper'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("x reached 1"), std::string::npos) << r.message;
  EXPECT_EQ(to_string(r.status), "stopped");
}

// rk4 has no root finding: the surfaces are watched at its stops (the output times), so
// the first bounce is taken at the first output time after it.
TEST(ZeroCrossings, Rk4WatchesZeroCrossingsAtItsOutputTimes) {
  std::vector<Bounce> bounces;
  const System system = ball_system(true, &bounces);
  const std::vector<Bounce> exact = closed_form(1);
  SolverSettings s = tight(2.0);
  s.method = Method::kRk4;
  s.rk4_step = 1e-3;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"h", "ball.h"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  ASSERT_EQ(bounces.size(), 1u);
  EXPECT_GT(bounces[0].time, exact[0].time);
  EXPECT_LE(bounces[0].time, exact[0].time + s.output_interval + 1e-12);
  EXPECT_NEAR(std::fmod(bounces[0].time + 1e-9, s.output_interval), 0.0, 1e-8);
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ZeroCrossings, EventsCsvIsWrittenAndByteIdenticalOnARerun) {
  const auto dir = std::filesystem::temp_directory_path() / "flotilla_zero_crossing_test";
  std::filesystem::remove_all(dir);
  std::vector<Bounce> bounces;
  LoadedDiagram diagram;
  diagram.file = "ball (test)";
  diagram.system = ball_system(true, &bounces);
  diagram.solver = tight(6.0);
  diagram.log = {{"h", "ball.h"}};
  std::string first;
  for (int run = 0; run < 2; ++run) {
    const RunResult r = run_to_directory(diagram, diagram.solver, (dir / "out").string());
    ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
    const std::string text = read_all(dir / "out" / "events.csv");
    if (run == 0) first = text;
    EXPECT_EQ(text, first);
    EXPECT_NE(read_all(dir / "out" / "run.json").find("\"events\": 3"), std::string::npos);
  }
  EXPECT_EQ(first.substr(0, 17), "time,block,event\n");
  std::istringstream lines(first);
  std::string header, line;
  std::getline(lines, header);
  std::getline(lines, line);
  EXPECT_EQ(line.substr(line.find(',')), ",ball,falling");
  EXPECT_NEAR(std::stod(line.substr(0, line.find(','))), std::sqrt(2.0 * kH0 / kG), 1e-9);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "events.csv.partial"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flotilla::zero_crossing_test

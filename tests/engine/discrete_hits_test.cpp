// Discrete sample hits land exactly on offset + k * period, from an integer tick.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/gain.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::discrete_hits_test {
namespace {

// A test block: at each hit it records ctx.time(); its state counts the hits.
class HitRecorder final : public Block {
 public:
  HitRecorder(SampleTime st, std::vector<double>* times) : times_(times) {
    declare_input("u", 1);
    declare_output("count", 1, false);
    declare_discrete_state(1, st);
  }
  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.discrete_state(); }
  void update(const Context& ctx, VectorMap next) const override {
    times_->push_back(ctx.time());
    next[0] += 1.0;
  }

 private:
  std::vector<double>* times_;  // test instrumentation only
};

System recorder_system(std::vector<SampleTime> rates, std::vector<std::vector<double>>& times) {
  DiagramBuilder b;
  b.add("x", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Constant(1, 1.0)));
  b.add("k", std::make_unique<blocks::Gain>(-0.5, 1));
  b.connect("x.y", "k.u");
  b.connect("k.y", "x.u");
  times.resize(rates.size());
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const std::string name = "rec" + std::to_string(i);
    b.add(name, std::make_unique<HitRecorder>(rates[i], &times[i]));
    b.connect("x.y", name + ".u");
  }
  return std::move(b).build();
}

TEST(DiscreteHits, ExactlyOffsetPlusKPeriodOver1e5Periods) {
  const SampleTime st{0.001, 0.00025};
  std::vector<std::vector<double>> times;
  System system = recorder_system({st}, times);
  SolverSettings s;
  s.final_time = 100.0;
  s.output_interval = 10.0;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"n", "rec0.count"}, {"x", "x.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  // Hits at 0.00025, 0.00125, ..., 99.99925: 10^5 of them, each bit-exact.
  ASSERT_EQ(times[0].size(), 100000u);
  for (std::int64_t k = 0; k < 100000; ++k)
    ASSERT_EQ(times[0][k], 0.00025 + static_cast<double>(k) * 0.001) << "hit " << k;
  EXPECT_EQ(r.stats.discrete_hits, 100000);
  // Accumulating t += period would have drifted: show the integer tick matters here.
  double accumulated = 0.00025;
  for (int k = 1; k < 100000; ++k) accumulated += 0.001;
  EXPECT_NE(accumulated, times[0].back());
  // The continuous state is untouched by the re-initialisations: x = exp(-t/2).
  EXPECT_NEAR(sink.column("x").back(), std::exp(-50.0), 1e-6 * std::exp(-50.0) + 1e-14);
  // Outputs at a hit are computed before its update (Simulink): the count held after
  // the last hit is the number of hits before it.
  EXPECT_EQ(sink.column("n").back(), 99999.0);
}

TEST(DiscreteHits, TwoRatesCoincideOnceAndKeepTheirOwnTicks) {
  std::vector<std::vector<double>> times;
  System system = recorder_system({{0.1, 0.0}, {0.25, 0.05}}, times);
  SolverSettings s;
  s.final_time = 10.0;
  s.output_interval = 0.5;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r = sim.run({}, sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  ASSERT_EQ(times[0].size(), 101u);  // 0, 0.1, ..., 10
  ASSERT_EQ(times[1].size(), 40u);   // 0.05, 0.3, ..., 9.8
  for (std::size_t k = 0; k < times[0].size(); ++k)
    EXPECT_EQ(times[0][k], 0.1 * static_cast<double>(k));
  for (std::size_t k = 0; k < times[1].size(); ++k)
    EXPECT_EQ(times[1][k], 0.05 + 0.25 * static_cast<double>(k));
  // 0.05 + 0.25 k meets 0.1 m at t = 0.55, 1.05, ...: 20 shared instants among 141 hits.
  EXPECT_EQ(r.stats.discrete_hits, 101 + 40 - 20);
}

// A block with a sample time and continuous state is refused when the diagram is built.
class Hybrid final : public Block {
 public:
  Hybrid() {
    declare_output("y", 1, false);
    declare_continuous_state(1);
    declare_discrete_state(1, SampleTime{0.1, 0.0});
  }
  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.state(); }
};

TEST(DiscreteHits, BlockWithSampleTimeAndContinuousStateIsRefusedAtBuild) {
  DiagramBuilder b;
  b.add("h", std::make_unique<Hybrid>(), SourceLocation{"a.json", "/blocks/0"});
  try {
    std::move(b).build();
    FAIL() << "expected a DiagramError";
  } catch (const DiagramError& e) {
    EXPECT_STREQ(e.what(),
                 "a.json: /blocks/0: block 'h' has a sample time and continuous state; a block "
                 "is one or the other");
  }
}

}  // namespace
}  // namespace flotilla::discrete_hits_test

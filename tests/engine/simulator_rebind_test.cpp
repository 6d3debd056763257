// A Simulator re-bound to a build of its diagram with other parameter values (what a
// sweep's next case does: System::take_blocks_from, then Simulator::rebind) gives, to the
// bit, the rows and counters of a new Simulator of that build; it keeps its integrator
// (KLU's symbolic analysis with it) when nothing the integrator was made from differs, and
// makes a new one when something does (the settings, a per-state atol).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/engine/log_columns.hpp"
#include "framework/engine/signal_sink.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::simulator_rebind_test {
namespace {

using test::example_diagram;

LoadedDiagram load_with(const std::string& name, const std::string& parameter, double value) {
  LoadOptions options;
  options.parameters[parameter] = Json(value);
  return load_diagram(example_diagram(name), options);
}

struct Logged {
  RunResult result;
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
};

Logged run(Simulator& sim, const LoadedDiagram& d) {
  MemorySink sink;
  Logged out;
  out.result = sim.run(resolve_log(d.system, d.log), sink);
  out.times = sink.times();
  out.rows = sink.rows();
  return out;
}

void expect_same(const Logged& rebound, const Logged& fresh, const std::string& what) {
  EXPECT_EQ(rebound.result.status, RunResult::Status::kCompleted) << what;
  EXPECT_EQ(rebound.result.status, fresh.result.status) << what;
  EXPECT_EQ(rebound.times, fresh.times) << what;
  EXPECT_EQ(rebound.rows, fresh.rows) << what;  // doubles compared with ==: to the bit
  EXPECT_EQ(rebound.result.stats.steps, fresh.result.stats.steps) << what;
  EXPECT_EQ(rebound.result.stats.rhs_evaluations, fresh.result.stats.rhs_evaluations) << what;
  EXPECT_EQ(rebound.result.stats.linear_setups, fresh.result.stats.linear_setups) << what;
  EXPECT_EQ(rebound.result.stats.events, fresh.result.stats.events) << what;
  EXPECT_EQ(rebound.result.stats.time_events, fresh.result.stats.time_events) << what;
  EXPECT_EQ(rebound.result.stats.discrete_hits, fresh.result.stats.discrete_hits) << what;
}

struct Case {
  const char* example;
  const char* parameter;
  double first;  // the value the Simulator is made and first run with
  double next;   // the value it is re-bound to
};

// Zero crossings and their events (bouncing_ball, thermostat), sample hits
// (sampled_data_loop), time events (tank_lookup), a transport delay's major steps and
// breaking points (delayed_process_pi), klu (mass_chain), per-state atol (robertson).
TEST(SimulatorRebind, GivesTheNumbersOfANewSimulatorToTheBit) {
  const std::vector<Case> cases = {{"bouncing_ball", "restitution", 0.8, 0.7},
                                   {"thermostat", "band", 0.5, 0.8},
                                   {"sampled_data_loop", "Kp", 1.5, 2.0},
                                   {"tank_lookup", "t_switch", 15.0, 11.0},
                                   {"delayed_process_pi", "Kp", 0.625, 0.5},
                                   {"mass_chain", "k", 10.0, 14.0},
                                   {"robertson", "k1", 0.04, 0.05}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.example);
    LoadedDiagram kept = load_with(c.example, c.parameter, c.first);
    Simulator sim(kept.system, kept.solver);
    const Logged first = run(sim, kept);
    ASSERT_EQ(first.result.status, RunResult::Status::kCompleted) << first.result.message;

    LoadedDiagram next = load_with(c.example, c.parameter, c.next);
    kept.system.take_blocks_from(std::move(next.system));
    sim.rebind(next.solver);
    const Logged rebound = run(sim, kept);

    LoadedDiagram fresh_build = load_with(c.example, c.parameter, c.next);
    Simulator fresh_sim(fresh_build.system, fresh_build.solver);
    const Logged fresh = run(fresh_sim, fresh_build);
    expect_same(rebound, fresh, c.example);
    EXPECT_NE(rebound.rows, first.rows) << "the parameter changes nothing: no test";
    // Run again without re-binding: a run starts afresh.
    expect_same(run(sim, kept), fresh, std::string(c.example) + ", run again");
  }
}

// The chain of 20 masses with klu: the re-bound run keeps the KLU analysis (none of its
// own), and factors anew on it, so its numbers are a new solver's.
TEST(SimulatorRebind, KeepsTheIntegratorAndKlusAnalysis) {
  LoadedDiagram kept = load_with("mass_chain", "k", 10.0);
  Simulator sim(kept.system, kept.solver);
  const Logged first = run(sim, kept);
  ASSERT_EQ(first.result.stats.linear_solver, "klu");
  EXPECT_EQ(first.result.stats.symbolic_analyses, 1);
  for (double k : {12.0, 8.0, 30.0}) {
    LoadedDiagram next = load_with("mass_chain", "k", k);
    kept.system.take_blocks_from(std::move(next.system));
    sim.rebind(next.solver);
    const Logged rebound = run(sim, kept);
    EXPECT_EQ(rebound.result.stats.symbolic_analyses, 0) << "k = " << k;
    EXPECT_GT(rebound.result.stats.linear_setups, 0) << "k = " << k;
    LoadedDiagram fresh_build = load_with("mass_chain", "k", k);
    Simulator fresh_sim(fresh_build.system, fresh_build.solver);
    const Logged fresh = run(fresh_sim, fresh_build);
    EXPECT_EQ(fresh.result.stats.symbolic_analyses, 1);
    expect_same(rebound, fresh, "k = " + std::to_string(k));
  }
  // Other settings: a new integrator (and analysis), the numbers of those settings.
  SolverSettings tighter = kept.solver;
  tighter.relative_tolerance = 1e-8;
  sim.rebind(tighter);
  const Logged rebound = run(sim, kept);
  EXPECT_EQ(rebound.result.stats.symbolic_analyses, 1);
  LoadedDiagram fresh_build = load_with("mass_chain", "k", 30.0);
  Simulator fresh_sim(fresh_build.system, tighter);
  expect_same(rebound, run(fresh_sim, fresh_build), "rtol = 1e-8");
}

// Robertson's species atol is a parameter: the re-bound blocks' state options come with
// them, and the integrator made for the old atol is not re-used.
TEST(SimulatorRebind, TakesTheNewBlocksStateOptions) {
  LoadedDiagram kept = load_with("robertson", "species_atol", 1e-12);
  Simulator sim(kept.system, kept.solver);
  ASSERT_EQ(run(sim, kept).result.status, RunResult::Status::kCompleted);
  LoadedDiagram next = load_with("robertson", "species_atol", 1e-6);
  kept.system.take_blocks_from(std::move(next.system));
  sim.rebind(next.solver);
  ASSERT_FALSE(sim.absolute_tolerances().empty());
  EXPECT_EQ(sim.absolute_tolerances()[0], 1e-6);
  const Logged rebound = run(sim, kept);
  LoadedDiagram fresh_build = load_with("robertson", "species_atol", 1e-6);
  Simulator fresh_sim(fresh_build.system, fresh_build.solver);
  expect_same(rebound, run(fresh_sim, fresh_build), "species_atol = 1e-6");
}

}  // namespace
}  // namespace flotilla::simulator_rebind_test

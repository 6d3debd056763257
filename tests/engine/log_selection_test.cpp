// An output row between sample hits and major steps computes only the outputs its logged
// columns read (steps_for_columns). Logging fewer columns must not change a logged value:
// each example runs with its own log and with every signal of the diagram logged besides,
// and its own columns must agree to the bit at every row. (Mutation check, by hand: with
// steps_for_columns keeping only the columns' direct writers, 5 of the 15 fail.)
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::log_selection_test {
namespace {

struct Logged {
  MemorySink sink;
  RunResult result;
};

Logged run_with(const LoadedDiagram& d, const std::vector<LogColumn>& columns) {
  Logged r;
  Simulator sim(d.system, d.solver);
  r.result = sim.run(columns, r.sink);
  return r;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

class LogSelection : public ::testing::TestWithParam<std::string> {};

TEST_P(LogSelection, OwnColumnsAreTheSameWhenEverySignalIsLogged) {
  const LoadedDiagram d =
      load_diagram(test::source_dir() + "/diagrams/examples/" + GetParam() + ".json");
  const std::vector<LogColumn> own = resolve_log(d.system, d.log);
  ASSERT_FALSE(own.empty());
  std::vector<LogColumn> every = own;
  for (int offset = 0; offset < d.system.signal_size(); ++offset)
    every.push_back({"signal " + std::to_string(offset), offset});

  const Logged alone = run_with(d, own);
  const Logged beside = run_with(d, every);
  ASSERT_TRUE(ran_to_end(alone.result.status)) << alone.result.message;
  ASSERT_EQ(alone.result.status, beside.result.status);
  EXPECT_EQ(alone.result.stats.steps, beside.result.stats.steps);
  ASSERT_EQ(alone.sink.times(), beside.sink.times());
  ASSERT_GT(alone.sink.times().size(), 10u);
  for (std::size_t row = 0; row < alone.sink.rows().size(); ++row)
    for (std::size_t c = 0; c < own.size(); ++c)
      ASSERT_TRUE(same_bits(alone.sink.rows()[row][c], beside.sink.rows()[row][c]))
          << own[c].name << " at t = " << alone.sink.times()[row] << ": "
          << alone.sink.rows()[row][c] << " against " << beside.sink.rows()[row][c];
}

// Hybrid and sampled examples (hits, zero crossings, major-step blocks, per-port blocks,
// transport delays) and plain continuous ones.
INSTANTIATE_TEST_SUITE_P(Examples, LogSelection,
                         ::testing::Values("mass_spring_damper", "mass_chain", "thermostat",
                                           "bouncing_ball", "stick_slip", "tank_stop",
                                           "tank_lookup", "dc_motor_pid", "discrete_pid_loop",
                                           "sampled_data_loop", "delayed_process_pi",
                                           "delayed_process_smith", "saturated_pi",
                                           "pendulum_torque", "van_der_pol_fcn"));

}  // namespace
}  // namespace flotilla::log_selection_test

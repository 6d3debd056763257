// The output grid does not change the trajectory: CVODE's steps are its own, towards the
// next sample hit or the end, and the logged values are interpolated from them. Each
// diagram runs with four output intervals; the step counts agree and the values at the
// times the grids share agree to the last bit.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::grid_independence_test {
namespace {

struct GridCase {
  std::string diagram;            // under diagrams/
  std::vector<double> intervals;  // each a multiple of the last
};

struct GridRun {
  MemorySink sink;
  RunResult result;
};

GridRun run_with_interval(const LoadedDiagram& d, double interval) {
  SolverSettings s = d.solver;
  s.output_interval = interval;
  GridRun r;
  Simulator sim(d.system, s);
  r.result = sim.run(resolve_log(d.system, d.log), r.sink);
  return r;
}

class GridIndependence : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridIndependence, StepsAndSharedTimesAreTheSameForEveryOutputInterval) {
  const GridCase& c = GetParam();
  const LoadedDiagram d = load_diagram(test::source_dir() + "/diagrams/" + c.diagram + ".json");
  const double coarsest = c.intervals.front();
  std::vector<GridRun> runs;
  for (double interval : c.intervals) {
    runs.push_back(run_with_interval(d, interval));
    ASSERT_EQ(runs.back().result.status, RunResult::Status::kCompleted)
        << "interval " << interval << ": " << runs.back().result.message;
  }
  const GridRun& reference = runs.front();
  for (std::size_t k = 1; k < runs.size(); ++k) {
    SCOPED_TRACE("output interval " + std::to_string(c.intervals[k]));
    const GridRun& r = runs[k];
    EXPECT_EQ(r.result.stats.steps, reference.result.stats.steps);
    EXPECT_EQ(r.result.stats.rhs_evaluations, reference.result.stats.rhs_evaluations);
    // The rows of the finer grid at the coarsest grid's times: every `stride`-th row.
    const auto stride = static_cast<std::size_t>(std::llround(coarsest / c.intervals[k]));
    ASSERT_EQ(r.sink.times().size(), (reference.sink.times().size() - 1) * stride + 1);
    int compared = 0;
    for (const std::string& name : reference.sink.columns()) {
      const std::vector<double> column = reference.sink.column(name);
      const std::vector<double> fine = r.sink.column(name);
      for (std::size_t i = 0; i < column.size(); ++i) {
        ASSERT_EQ(fine[i * stride], column[i]) << name << " at t = " << reference.sink.times()[i];
        ++compared;
      }
    }
    EXPECT_GT(compared, 10);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Diagrams, GridIndependence,
    ::testing::Values(GridCase{"examples/van_der_pol_stiff", {2.0, 1.0, 0.1, 0.01}},
                      GridCase{"examples/oregonator", {4.0, 1.0, 0.5, 0.1}},
                      GridCase{"examples/robertson", {400.0, 40.0, 20.0, 4.0}},
                      GridCase{"examples/sampled_data_loop", {0.2, 0.1, 0.05, 0.01}},
                      GridCase{"examples/mass_spring_damper", {1.0, 0.5, 0.1, 0.01}}),
    [](const auto& info) {
      std::string name = info.param.diagram.substr(info.param.diagram.find('/') + 1);
      return name;
    });

}  // namespace
}  // namespace flotilla::grid_independence_test

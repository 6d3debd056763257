// Two stiff classics from chemical kinetics as diagrams of generic blocks:
// Robertson's reactions (per-block absolute tolerance and non-negativity) and the
// Oregonator (BDF with the dense solver at loose tolerance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::stiff_chemistry_test {
namespace {

struct ChemistryRun {
  MemorySink sink;
  RunResult result;
};

ChemistryRun run(const LoadedDiagram& d, const SolverSettings& s) {
  ChemistryRun r;
  Simulator sim(d.system, s);
  r.result = sim.run(resolve_log(d.system, d.log), r.sink);
  return r;
}

LoadedDiagram robertson(double species_atol, bool nonnegative) {
  LoadOptions options;
  options.parameters["species_atol"] = species_atol;
  options.parameters["nonnegative"] = nonnegative;
  return load_diagram(test::source_dir() + "/diagrams/examples/robertson.json", options);
}

double value_at(const ChemistryRun& r, const std::string& column, double t) {
  const auto& times = r.sink.times();
  const auto it = std::find_if(times.begin(), times.end(),
                               [&](double s) { return std::fabs(s - t) < 1e-9 * t; });
  if (it == times.end()) throw std::out_of_range("no row at t = " + std::to_string(t));
  return r.sink.column(column)[static_cast<std::size_t>(it - times.begin())];
}

// The values at t = 40 that every stiff solver's documentation prints (Hindmarsh's
// cvRoberts_dns: 7.1583e-01 9.1855e-06 2.8417e-01), here to 4 digits.
TEST(Robertson, PerBlockAtolGivesTheClassicValuesAtForty) {
  const LoadedDiagram d = robertson(1e-12, true);
  const ChemistryRun r = run(d, d.solver);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  EXPECT_NEAR(value_at(r, "y1", 40.0), 0.7158271, 0.5e-4 * 0.7158271);
  EXPECT_NEAR(value_at(r, "y2", 40.0), 9.185535e-6, 0.5e-4 * 9.185535e-6);
  EXPECT_NEAR(value_at(r, "y3", 40.0), 0.2841638, 0.5e-4 * 0.2841638);
}

// atol = rtol = 1e-6 on every species: y2 (~1e-5) is below the error control's notice,
// and without a constraint BDF's y2 goes negative and the run drifts to nonsense (the
// known instability of too large an atol). "nonnegative" keeps every species in [0, 1]
// and the sum (a linear invariant, which BDF keeps) at 1.
TEST(Robertson, NonnegativeKeepsTheSpeciesInTheUnitIntervalAtLooseAtol) {
  const LoadedDiagram d = robertson(1e-6, true);
  const ChemistryRun r = run(d, d.solver);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  ASSERT_DOUBLE_EQ(r.sink.times().back(), 1e5);
  for (const char* name : {"y1", "y2", "y3"})
    for (double v : r.sink.column(name)) {
      EXPECT_GE(v, 0.0) << name;
      EXPECT_LE(v, 1.0) << name;
    }
  for (double v : r.sink.column("total")) EXPECT_NEAR(v, 1.0, 1e-9);
}

// Without the constraint the run does not drift either: the classic failure comes from
// Newton accepting corrections made with a stale Jacobian, and the direct solvers here
// re-evaluate it at every setup (framework/engine/cvode_integrator.cpp). The species stay
// within the tolerance of [0, 1].
TEST(Robertson, WithoutTheConstraintLooseAtolStaysWithinTheTolerance) {
  const LoadedDiagram d = robertson(1e-6, false);
  const ChemistryRun r = run(d, d.solver);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  for (const char* name : {"y1", "y2", "y3"})
    for (double v : r.sink.column(name)) {
      EXPECT_GE(v, -1e-6) << name;
      EXPECT_LE(v, 1.0 + 1e-6) << name;
    }
  for (double v : r.sink.column("total")) EXPECT_NEAR(v, 1.0, 1e-9);
}

TEST(Robertson, RunJsonRecordsTheBlocksTolerancesAndConstraints) {
  const LoadedDiagram d = robertson(1e-12, true);
  ASSERT_EQ(d.system.blocks().size(), 7u);
  const SystemBlock& y = d.system.blocks()[0];
  EXPECT_EQ(y.name, "y");
  EXPECT_EQ(y.state_options.absolute_tolerance, std::vector<double>{1e-12});
  EXPECT_TRUE(y.state_options.nonnegative);
}

LoadedDiagram oregonator() {
  return load_diagram(test::source_dir() + "/diagrams/examples/oregonator.json");
}

// The IVP test set's reference solution at t = 360 (Hairer and Wanner, problem OREGO).
constexpr double kOregoAt360[] = {1.000814870318523, 1228.178521549917, 132.0554942846706};

TEST(Oregonator, TightToleranceMatchesTheTestSetsReference) {
  const LoadedDiagram d = oregonator();
  SolverSettings s = d.solver;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-10;
  const ChemistryRun r = run(d, s);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  EXPECT_NEAR(value_at(r, "y1", 360.0), kOregoAt360[0], 1e-5 * kOregoAt360[0]);
  EXPECT_NEAR(value_at(r, "y2", 360.0), kOregoAt360[1], 1e-5 * kOregoAt360[1]);
  EXPECT_NEAR(value_at(r, "y3", 360.0), kOregoAt360[2], 1e-5 * kOregoAt360[2]);
}

// rtol = atol = 1e-4 with every linear solver: the run completes, and y1's relaxation
// spikes (to ~1e5, period about 303) come when they do in the tight solution (t = 20.4 and
// 323.2), to 0.5 s.
class OregonatorLoose : public ::testing::TestWithParam<LinearSolver> {};

std::vector<double> spike_times(const ChemistryRun& r) {
  const std::vector<double> y1 = r.sink.column("y1");
  std::vector<double> times;
  for (std::size_t i = 1; i < y1.size(); ++i)
    if (y1[i - 1] < 1e4 && y1[i] >= 1e4) times.push_back(r.sink.times()[i]);
  return times;
}

TEST_P(OregonatorLoose, CompletesWithTheSpikesOfTheTightSolution) {
  const LoadedDiagram d = oregonator();
  SolverSettings loose = d.solver;
  loose.linear_solver = GetParam();
  loose.output_interval = 0.01;  // the spikes last a fraction of a second
  const ChemistryRun r = run(d, loose);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  ASSERT_DOUBLE_EQ(r.sink.times().back(), 360.0);
  SolverSettings tight = loose;
  tight.relative_tolerance = 1e-10;
  tight.absolute_tolerance = 1e-10;
  const ChemistryRun reference = run(d, tight);
  ASSERT_EQ(reference.result.status, RunResult::Status::kCompleted);
  const std::vector<double> expected = spike_times(reference);
  const std::vector<double> got = spike_times(r);
  ASSERT_EQ(expected.size(), 2u);
  EXPECT_NEAR(expected[0], 20.4, 0.05);
  EXPECT_NEAR(expected[1], 323.2, 0.1);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], expected[k], 0.5);
}

INSTANTIATE_TEST_SUITE_P(LinearSolvers, OregonatorLoose,
                         ::testing::Values(LinearSolver::kDense, LinearSolver::kSparse,
                                           LinearSolver::kKrylov),
                         [](const auto& info) { return to_string(info.param); });

}  // namespace
}  // namespace flotilla::stiff_chemistry_test

// The Jacobian's sparsity pattern from the diagram's structure, its column groups, and
// the sparse (KLU) solver that uses them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "blocks/generic/first_order_filter.hpp"
#include "blocks/generic/gain.hpp"
#include "blocks/generic/integrator.hpp"
#include "blocks/generic/state_space.hpp"
#include "blocks/generic/zero_order_hold.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/jacobian_pattern.hpp"
#include "framework/engine/linear_solver_choice.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::jacobian_pattern_test {
namespace {

using Entries = std::set<std::pair<int, int>>;  // (row, column)

Entries entries(const SparsityPattern& p) {
  Entries e;
  for (int j = 0; j < p.size; ++j)
    for (int k = p.column_starts[j]; k < p.column_starts[j + 1]; ++k) e.insert({p.rows[k], j});
  return e;
}

// x1' = x2, x2' = x3, x3' = -x1 (integrators: no self-coupling), a first-order filter
// f' = (x1 - f) / T (diagonal), a two-state StateSpace s' = A s + B x2 (dense in s), and
// an integrator h' = zoh(x1) whose input is held between sample hits (reads no state).
System structured_system() {
  DiagramBuilder b;
  b.add("x1", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Constant(1, 1.0)));
  b.add("x2", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(1)));
  b.add("x3", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(1)));
  b.add("minus", std::make_unique<blocks::Gain>(-1.0, 1));
  b.add("f", std::make_unique<blocks::FirstOrderFilter>(0.5, 1, false));
  Eigen::MatrixXd A(2, 2);
  A << -1.0, 0.5, -0.5, -2.0;
  b.add("s", std::make_unique<blocks::StateSpace>(
                 A, Eigen::MatrixXd::Ones(2, 1), Eigen::MatrixXd::Identity(2, 2),
                 Eigen::MatrixXd::Zero(2, 1), Eigen::VectorXd::Zero(2)));
  b.add("zoh", std::make_unique<blocks::ZeroOrderHold>(SampleTime{0.1, 0.0}, 1));
  b.add("h", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(1)));
  b.connect("x2.y", "x1.u");
  b.connect("x3.y", "x2.u");
  b.connect("x1.y", "minus.u");
  b.connect("minus.y", "x3.u");
  b.connect("x1.y", "f.u");
  b.connect("x2.y", "s.u");
  b.connect("x1.y", "zoh.u");
  b.connect("zoh.y", "h.u");
  return std::move(b).build();
}

int offset(const System& s, const std::string& block) {
  return s.blocks()[s.find_block(block)].state_offset;
}

TEST(JacobianPattern, FollowsTheWiringAndEachBlocksStateCoupling) {
  const System sys = structured_system();
  const SparsityPattern p = jacobian_pattern(sys);
  ASSERT_EQ(p.size, 7);
  const int x1 = offset(sys, "x1"), x2 = offset(sys, "x2"), x3 = offset(sys, "x3");
  const int f = offset(sys, "f"), s = offset(sys, "s"), h = offset(sys, "h");
  Entries expected = {
      {x1, x1},   {x1, x2},                     // x1' = x2 (+ the diagonal, always held)
      {x2, x2},   {x2, x3},                     // x2' = x3
      {x3, x3},   {x3, x1},                     // x3' = -x1 through the gain
      {f, f},     {f, x1},                      // f' = (x1 - f) / T
      {s, s},     {s, s + 1},     {s, x2},      // s' = A s + B x2, A dense
      {s + 1, s}, {s + 1, s + 1}, {s + 1, x2},  //
      {h, h},                                   // h' = held sample of x1: no state
  };
  EXPECT_EQ(entries(p), expected);
  EXPECT_EQ(p.nonzeros(), 15);
  EXPECT_TRUE(p.contains(x1, x2));
  EXPECT_FALSE(p.contains(x2, x1));
}

// Every column in exactly one group, no two columns of a group sharing a row.
void expect_valid_groups(const SparsityPattern& p, const ColumnGroups& g) {
  std::vector<int> seen(p.size, 0);
  for (int c = 0; c < g.count; ++c) {
    std::set<int> rows;
    for (int k = g.group_starts[c]; k < g.group_starts[c + 1]; ++k) {
      const int j = g.columns[k];
      ++seen[j];
      for (int e = p.column_starts[j]; e < p.column_starts[j + 1]; ++e)
        EXPECT_TRUE(rows.insert(p.rows[e]).second)
            << "row " << p.rows[e] << " twice in group " << c;
    }
  }
  for (int j = 0; j < p.size; ++j) EXPECT_EQ(seen[j], 1) << "column " << j;
}

TEST(ColumnGroups, OfTheStructuredSystemAreValidAndFew) {
  const SparsityPattern p = jacobian_pattern(structured_system());
  const ColumnGroups g = group_columns(p);
  expect_valid_groups(p, g);
  // The densest rows hold 3 entries (the StateSpace's), so 3 groups are the least possible.
  EXPECT_EQ(g.count, 3);
}

// The densest row's entry count: a lower bound on the number of groups.
int densest_row(const SparsityPattern& p) {
  std::vector<int> count(p.size, 0);
  for (int r : p.rows) ++count[r];
  return *std::max_element(count.begin(), count.end());
}

struct FormationCase {
  const char* name;
  const char* variant;
  const char* choice;
};

class FormationPattern : public ::testing::TestWithParam<FormationCase> {};

// The pattern holds every entry of the formation's true Jacobian (by central differences
// of the diagram's right-hand side at a state 3 s into the run), and is not much larger.
TEST_P(FormationPattern, ContainsEveryNonzeroOfTheJacobian) {
  LoadOptions options;
  options.variants[GetParam().variant] = GetParam().choice;
  const LoadedDiagram d =
      load_diagram(test::source_dir() + "/diagrams/paper/formation.json", options);
  SolverSettings s = d.solver;
  s.final_time = 3.0;
  Simulator sim(d.system, s);
  MemorySink sink;
  ASSERT_EQ(sim.run({}, sink).status, RunResult::Status::kCompleted);
  const SparsityPattern& p = *sim.jacobian_pattern();
  const int n = d.system.state_size();
  ASSERT_EQ(p.size, n);

  std::vector<double> x = sim.state(), plus(n), minus(n);
  long true_nonzeros = 0;
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::fabs(x[j]));
    const double xj = x[j];
    x[j] = xj + h;
    ASSERT_EQ(sim.evaluate_rhs(s.final_time, x.data(), plus.data()), 0);
    x[j] = xj - h;
    ASSERT_EQ(sim.evaluate_rhs(s.final_time, x.data(), minus.data()), 0);
    x[j] = xj;
    for (int i = 0; i < n; ++i) {
      const double derivative = (plus[i] - minus[i]) / (2.0 * h);
      // Round-off of the differences is below 1e-6 relative to |f| / h; anything
      // larger is a true dependence.
      const double noise = 1e-6 * (std::fabs(plus[i]) + std::fabs(minus[i]) + 1.0) / h;
      if (std::fabs(derivative) <= noise) continue;
      ++true_nonzeros;
      EXPECT_TRUE(p.contains(i, j))
          << "d xdot[" << i << "] / d x[" << j << "] = " << derivative << " is outside the pattern";
    }
  }
  // Port-level structure over-approximates (an output reads every state its inputs
  // carry: a weight's derivative reads one element of e and of phi, the pattern all of
  // them): measured, about a quarter of the entries are nonzero, and the pattern holds
  // under 3 % of the n^2 entries of a dense Jacobian.
  EXPECT_GT(true_nonzeros, p.nonzeros() / 5);
  EXPECT_LT(p.nonzeros(), static_cast<long>(n) * n / 20);
  const ColumnGroups g = group_columns(p);
  expect_valid_groups(p, g);
  // One vessel's weights (3 x 28) share the rows of its velocity: at least 84 groups; the
  // greedy grouping needs only a few more, and far fewer than the n of a dense Jacobian.
  EXPECT_GE(g.count, densest_row(p));
  EXPECT_LE(g.count, densest_row(p) + 12);
  EXPECT_GE(g.count, 84);
}

INSTANTIATE_TEST_SUITE_P(Variants, FormationPattern,
                         ::testing::Values(FormationCase{"pndsc", "adaptation", "pndsc"},
                                           FormationCase{"ndsc", "adaptation", "ndsc"},
                                           FormationCase{"position", "information", "position"}),
                         [](const auto& info) { return std::string(info.param.name); });

// The sparse direct solver integrates the formation like the matrix-free one: the same
// trajectory to the tolerance (rtol 1e-6 on states of order 1-10 over 10 s: a few 1e-5).
TEST(SparseSolver, FormationMatchesTheKrylovSolution) {
  const LoadedDiagram d = load_diagram(test::source_dir() + "/diagrams/paper/formation.json");
  SolverSettings s = d.solver;
  s.final_time = 10.0;
  const auto columns = resolve_log(d.system, d.log);
  auto run = [&](LinearSolver ls) {
    SolverSettings settings = s;
    settings.linear_solver = ls;
    Simulator sim(d.system, settings);
    MemorySink sink;
    const RunResult r = sim.run(columns, sink);
    EXPECT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
    return std::make_pair(r, std::move(sink));
  };
  const auto [klu, klu_log] = run(LinearSolver::kSparse);
  const auto [krylov, krylov_log] = run(LinearSolver::kKrylov);
  EXPECT_EQ(klu.stats.linear_solver, "klu");
  EXPECT_GT(klu.stats.jacobian_evaluations, 0);
  EXPECT_EQ(klu.stats.jacobian_vector_products, 0);
  // Each Jacobian costs one right-hand side per column group.
  EXPECT_EQ(klu.stats.linear_rhs_evaluations,
            klu.stats.jacobian_evaluations * klu.stats.jacobian_column_groups);
  for (const char* column : {"x1", "y1", "psi5", "u3", "r4", "tau2_u", "wdot_L2_1"}) {
    const auto a = klu_log.column(column);
    const auto b = krylov_log.column(column);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst = std::max(worst, std::fabs(a[i] - b[i]));
      scale = std::max(scale, std::fabs(b[i]));
    }
    EXPECT_LT(worst, 1e-4 * std::max(1.0, scale)) << column;
  }
}

// The zoh's 100 sample hits re-initialise CVODE 100 times; KLU orders the pattern once
// and refactors on that analysis. x1''' = -x1 with x1(0) = 1, x1'(0) = x1''(0) = 0 has
// x1 = e^-t / 3 + (2/3) e^(t/2) cos(sqrt(3) t / 2); h' = x1(kT) held over [kT, (k+1)T),
// so h(nT) = T sum_{k<n} x1(kT).
TEST(SparseSolver, KeepsItsSymbolicAnalysisAcrossSampleHits) {
  const System sys = structured_system();
  SolverSettings s;
  s.linear_solver = LinearSolver::kSparse;
  s.relative_tolerance = 1e-9;
  s.absolute_tolerance = 1e-11;
  s.final_time = 10.0;
  s.output_interval = 0.1;
  Simulator sim(sys, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(sys, {{"x1", "x1.y"}, {"h", "h.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  EXPECT_EQ(r.stats.linear_solver, "klu");
  EXPECT_GE(r.stats.reinitializations, 99);
  EXPECT_GT(r.stats.linear_setups, r.stats.reinitializations);
  EXPECT_EQ(r.stats.symbolic_analyses, 1);

  auto x1 = [](double t) {
    return std::exp(-t) / 3.0 + 2.0 / 3.0 * std::exp(t / 2.0) * std::cos(std::sqrt(3.0) * t / 2.0);
  };
  const auto& times = sink.times();
  const auto x = sink.column("x1");
  const auto h = sink.column("h");
  ASSERT_EQ(times.size(), 101u);
  double held_sum = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = 0.1 * static_cast<double>(i);
    EXPECT_NEAR(times[i], t, 1e-12);
    // rtol 1e-9 per step over some hundred steps, on the oscillation's envelope e^(t/2).
    EXPECT_NEAR(x[i], x1(t), 1e-6 * (1.0 + std::exp(t / 2.0))) << "t = " << t;
    EXPECT_NEAR(h[i], 0.1 * held_sum, 1e-6 * std::max(1.0, std::fabs(held_sum))) << "t = " << t;
    held_sum += x1(t);
  }
}

TEST(LinearSolverChoice, AutomaticIsDenseForSmallSystemsKluForLargeOnesKrylovForHuge) {
  SolverSettings s;
  const SparsityPattern p = jacobian_pattern(structured_system());
  EXPECT_EQ(resolve_linear_solver(s, 7, &p), LinearSolver::kDense);
  EXPECT_EQ(resolve_linear_solver(s, 515, &p), LinearSolver::kSparse);
  EXPECT_EQ(resolve_linear_solver(s, 515, nullptr), LinearSolver::kDense);
  EXPECT_EQ(resolve_linear_solver(s, 40000, &p), LinearSolver::kSparse);
  EXPECT_EQ(resolve_linear_solver(s, 40001, nullptr), LinearSolver::kKrylov);
  s.method = Method::kAdams;
  EXPECT_EQ(resolve_linear_solver(s, 515, &p), LinearSolver::kNone);
  s.method = Method::kBdf;
  s.linear_solver = LinearSolver::kKrylov;
  EXPECT_EQ(resolve_linear_solver(s, 7, &p), LinearSolver::kKrylov);
}

}  // namespace
}  // namespace flotilla::jacobian_pattern_test

// A block's "nonnegative" and "atol" reach CVODE: a decay into zero at loose tolerance
// dips below zero without the constraint and never with it; a per-block atol changes the
// error control of that block's states only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "blocks/generic/gain.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::state_constraints_test {
namespace {

using blocks::Gain;
using blocks::Integrator;

// x1' = -k x1, x2' = k x1 - k x2 from (1, 1): x2 = (1 + k t) e^{-k t}, both decay into 0.
System decay_chain(double k, StateOptions options) {
  DiagramBuilder b;
  b.add("x", std::make_unique<Integrator>(Eigen::VectorXd::Ones(2)), {}, "Integrator",
        std::move(options));
  Eigen::MatrixXd gain(2, 2);
  gain << -k, 0.0, k, -k;
  b.add("k", std::make_unique<Gain>(gain));
  b.connect("x.y", "k.u");
  b.connect("k.y", "x.u");
  return std::move(b).build();
}

SolverSettings loose() {
  SolverSettings s;
  s.relative_tolerance = 1e-4;
  s.absolute_tolerance = 1e-4;
  s.linear_solver = LinearSolver::kDense;
  s.final_time = 100.0;
  s.output_interval = 0.01;
  return s;
}

double lowest(const MemorySink& sink) {
  double low = 0.0;
  for (const auto& row : sink.rows()) low = std::min({low, row[0], row[1]});
  return low;
}

TEST(StateConstraints, DecayDipsBelowZeroWithoutTheConstraintAndNeverWithIt) {
  const System free = decay_chain(1.0, {});
  Simulator unconstrained(free, loose());
  MemorySink a;
  ASSERT_EQ(unconstrained.run(resolve_log(free, {{"x", "x.y"}}), a).status,
            RunResult::Status::kCompleted);
  EXPECT_LT(lowest(a), -1e-6) << "BDF's decay at atol 1e-4 crosses zero";

  const System kept = decay_chain(1.0, StateOptions{{}, true});
  Simulator constrained(kept, loose());
  MemorySink b;
  ASSERT_EQ(constrained.run(resolve_log(kept, {{"x", "x.y"}}), b).status,
            RunResult::Status::kCompleted);
  EXPECT_GE(lowest(b), 0.0);
  // Still the solution, to the tolerance, where it is not near zero.
  for (std::size_t i = 0; i < b.times().size(); i += 100) {
    const double t = b.times()[i];
    EXPECT_NEAR(b.rows()[i][1], (1.0 + t) * std::exp(-t), 2e-3) << "t = " << t;
  }
}

// A block's atol of 1e-14 over the solver's 1e-4 makes its error control see the tail:
// x1 = e^{-t} is followed to 1e-5 relative down to e^{-20} = 2e-9, where the solver's
// atol alone leaves it wrong by more than 1 %.
TEST(StateConstraints, PerBlockAtolTightensThatBlocksStates) {
  SolverSettings s = loose();
  s.relative_tolerance = 1e-8;
  s.final_time = 20.0;
  const System coarse = decay_chain(1.0, {});
  const System fine = decay_chain(1.0, StateOptions{{1e-14}, false});
  MemorySink a, b;
  Simulator(coarse, s).run(resolve_log(coarse, {{"x", "x.y"}}), a);
  Simulator(fine, s).run(resolve_log(fine, {{"x", "x.y"}}), b);
  const double exact = std::exp(-20.0);
  EXPECT_GT(std::fabs(a.rows().back()[0] - exact), 1e-2 * exact);
  EXPECT_NEAR(b.rows().back()[0], exact, 1e-5 * exact);
}

}  // namespace
}  // namespace flotilla::state_constraints_test

// Fixed-step RK4: fourth-order convergence, checked by halving the step.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/gain.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::rk4_test {
namespace {

// x_ddot = -x, x(0) = 1, x_dot(0) = 0: x(t) = cos t.
double rk4_error_at_final_time(double step) {
  DiagramBuilder b;
  b.add("pos", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Constant(1, 1.0)));
  b.add("vel", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(1)));
  b.add("k", std::make_unique<blocks::Gain>(-1.0, 1));
  b.connect("vel.y", "pos.u");
  b.connect("pos.y", "k.u");
  b.connect("k.y", "vel.u");
  System system = std::move(b).build();
  SolverSettings s;
  s.method = Method::kRk4;
  s.rk4_step = step;
  s.final_time = 4.0;
  s.output_interval = 0.5;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "pos.y"}}), sink);
  EXPECT_EQ(r.status, RunResult::Status::kCompleted);
  EXPECT_EQ(r.stats.steps, std::lround(4.0 / step));
  EXPECT_EQ(r.stats.rhs_evaluations, 4 * r.stats.steps);
  return std::fabs(sink.column("x").back() - std::cos(4.0));
}

TEST(Rk4, GlobalErrorShrinks16FoldWhenTheStepHalves) {
  const double e1 = rk4_error_at_final_time(0.1);
  const double e2 = rk4_error_at_final_time(0.05);
  const double e3 = rk4_error_at_final_time(0.025);
  // Global error C h^4 (1 + O(h)): ratios within 10 % of 16 at these steps.
  EXPECT_NEAR(e1 / e2, 16.0, 1.6) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 1.6) << e2 << " " << e3;
  EXPECT_LT(e3, 1e-7);
}

}  // namespace
}  // namespace flotilla::rk4_test

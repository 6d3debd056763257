// The simulator against analytic solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/gain.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::simulator_analytic_test {
namespace {

using blocks::Gain;
using blocks::Integrator;

// x_dot = -a x, x(0) = 2: x(t) = 2 exp(-a t).
System decay_system(double a) {
  DiagramBuilder b;
  b.add("x", std::make_unique<Integrator>(Eigen::VectorXd::Constant(1, 2.0)));
  b.add("k", std::make_unique<Gain>(-a, 1));
  b.connect("x.y", "k.u");
  b.connect("k.y", "x.u");
  return std::move(b).build();
}

// x_ddot = -w^2 x, x(0) = 1, x_dot(0) = 0: x(t) = cos(w t), x_dot = -w sin(w t).
System oscillator_system(double w) {
  DiagramBuilder b;
  b.add("pos", std::make_unique<Integrator>(Eigen::VectorXd::Constant(1, 1.0)));
  b.add("vel", std::make_unique<Integrator>(Eigen::VectorXd::Zero(1)));
  b.add("k", std::make_unique<Gain>(-w * w, 1));
  b.connect("vel.y", "pos.u");
  b.connect("pos.y", "k.u");
  b.connect("k.y", "vel.u");
  return std::move(b).build();
}

SolverSettings tight(Method method) {
  SolverSettings s;
  s.method = method;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-12;
  s.final_time = 5.0;
  s.output_interval = 0.05;
  return s;
}

double max_relative_error(const std::vector<double>& t, const std::vector<double>& got,
                          const std::function<double(double)>& exact, double floor) {
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    worst =
        std::max(worst, std::fabs(got[i] - exact(t[i])) / std::max(floor, std::fabs(exact(t[i]))));
  return worst;
}

class AnalyticTest : public ::testing::TestWithParam<Method> {};

TEST_P(AnalyticTest, ExponentialDecayTo1e6Relative) {
  const double a = 1.3;
  System system = decay_system(a);
  Simulator sim(system, tight(GetParam()));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "x.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  ASSERT_EQ(sink.times().size(), 101u);
  EXPECT_DOUBLE_EQ(sink.times().back(), 5.0);
  const double err = max_relative_error(
      sink.times(), sink.column("x"), [&](double t) { return 2.0 * std::exp(-a * t); }, 0.0);
  EXPECT_LT(err, 1e-6);
}

TEST_P(AnalyticTest, HarmonicOscillatorTo1e6Relative) {
  const double w = 2.0;
  System system = oscillator_system(w);
  Simulator sim(system, tight(GetParam()));
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"x", "pos.y"}, {"v", "vel.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  // Relative to the amplitude (1 for x, w for v): the zero crossings have no relative scale.
  EXPECT_LT(max_relative_error(
                sink.times(), sink.column("x"), [&](double t) { return std::cos(w * t); }, 1.0),
            1e-6);
  EXPECT_LT(max_relative_error(
                sink.times(), sink.column("v"), [&](double t) { return -w * std::sin(w * t); }, w),
            1e-6);
}

INSTANTIATE_TEST_SUITE_P(Cvode, AnalyticTest, ::testing::Values(Method::kBdf, Method::kAdams),
                         [](const auto& info) { return to_string(info.param); });

}  // namespace
}  // namespace flotilla::simulator_analytic_test

// The discrete linear blocks in whole diagrams run by the Simulator with CVODE: a
// DiscretePID (PI with output saturation and back-calculation) closing the loop around a
// continuous first-order plant, against the exact zero-order-hold recurrence (between hits
// the plant sees a held input: x(t_k + s) = e^(-s/tau) x_k + (1 - e^(-s/tau)) u_k), and a
// Delay with an offset sample time sampling the Clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::discrete_linear_simulation_test {
namespace {

using testing::make_block;

constexpr double kT = 0.1, kTau = 0.4, kP = 3.0, kI = 6.0, kKb = 2.0, kUpper = 1.6;

System loop() {
  DiagramBuilder b;
  b.add("ref", make_block("Constant", {{"value", 1.0}}));
  b.add("err", make_block("Sum", {{"signs", "+-"}}));
  b.add("pid", make_block("DiscretePID", {{"sample_time", kT},
                                          {"P", kP},
                                          {"I", kI},
                                          {"upper_saturation_limit", kUpper},
                                          {"lower_saturation_limit", -kUpper},
                                          {"anti_windup_method", "back_calculation"},
                                          {"Kb", kKb}}));
  b.add("plant", make_block("FirstOrderFilter", {{"time_constant", kTau}}));
  b.add("clock", make_block("Clock", Json::object()));
  b.add("delay", make_block("Delay", {{"sample_time", {0.2, 0.05}},
                                      {"delay_length", 3},
                                      {"initial_condition", -1.0}}));
  b.connect("ref.y", "err.u1");
  b.connect("plant.y", "err.u2");
  b.connect("err.y", "pid.u");
  b.connect("pid.y", "plant.u");
  b.connect("clock.y", "delay.u");
  return std::move(b).build();
}

TEST(DiscreteLinearSimulation, DiscretePidOnAContinuousPlantMatchesTheHoldRecurrence) {
  const System system = loop();
  SolverSettings s;
  s.relative_tolerance = 1e-12;
  s.absolute_tolerance = 1e-14;
  s.final_time = 4.0;
  s.output_interval = kT / 2;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r =
      sim.run(resolve_log(system, {{"x", "plant.y"}, {"u", "pid.y"}, {"d", "delay.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  const std::vector<double> x = sink.column("x"), u = sink.column("u"), d = sink.column("d");
  const std::vector<double>& t = sink.times();
  ASSERT_EQ(t.size(), 81u);

  // The loop, hit by hit: e_k = 1 - x_k, u_k = P e_k + xi_k, y_k = sat(u_k),
  // xi_{k+1} = xi_k + T (I e_k + Kb (y_k - u_k)); the plant holds y_k over [t_k, t_k+1).
  const double phi = std::exp(-kT / kTau), half = std::exp(-kT / (2 * kTau));
  double xk = 0.0, xi = 0.0, worst = 0.0;
  bool saturated = false;
  for (int k = 0; k < 40; ++k) {
    const double e = 1.0 - xk, uk = kP * e + xi, yk = std::clamp(uk, -kUpper, kUpper);
    saturated = saturated || uk > kUpper;
    worst = std::max(worst, std::fabs(x[2 * k] - xk));
    worst = std::max(worst, std::fabs(x[2 * k + 1] - (half * xk + (1 - half) * yk)));
    EXPECT_NEAR(u[2 * k + 1], yk, 1e-9) << "the held output between t_" << k << " and t_" << k + 1;
    xi += kT * (kI * e + kKb * (yk - uk));
    xk = phi * xk + (1 - phi) * yk;
  }
  EXPECT_TRUE(saturated);  // the first hits are limited: the anti-windup is exercised
  EXPECT_LT(worst, 1e-9) << "largest |x - x_recurrence| = " << worst;
  EXPECT_NEAR(x.back(), 1.0, 1e-3);
  std::printf("DiscretePID loop: largest |x - recurrence| over 81 log points = %.3g\n", worst);

  // The Delay: hits at t_k = 0.05 + 0.2 k; y(t) = t_{k-3} on [t_k, t_{k+1}), -1 before t_3.
  for (std::size_t j = 2; j < t.size(); j += 2) {  // t = 0.1, 0.2, ...: never a hit
    const int k = static_cast<int>(std::floor((t[j] - 0.05) / 0.2));
    const double expected = k < 3 ? -1.0 : 0.05 + 0.2 * (k - 3);
    EXPECT_NEAR(d[j], expected, 1e-12) << "t = " << t[j];
  }
}

}  // namespace
}  // namespace flotilla::discrete_linear_simulation_test

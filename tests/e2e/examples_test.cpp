// The example diagrams against closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/closed_forms.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::examples_test {
namespace {

using test::example_diagram;

struct Outcome {
  MemorySink sink;
  RunResult result;
};

Outcome run(const LoadedDiagram& d, SolverSettings settings) {
  Outcome r;
  Simulator sim(d.system, settings);
  r.result = sim.run(resolve_log(d.system, d.log), r.sink);
  return r;
}

using test::step_response;  // tests/support/closed_forms.hpp

class MassSpringDamper : public ::testing::TestWithParam<std::string> {};

// BDF dense, BDF Krylov, BDF KLU and Adams all reproduce the step response to 1e-6 of its scale.
TEST_P(MassSpringDamper, StepResponseMatchesTheClosedForm) {
  LoadedDiagram d = load_diagram(example_diagram("mass_spring_damper"));
  SolverSettings s = d.solver;
  const std::string which = GetParam();
  if (which == "adams") s.method = Method::kAdams;
  if (which == "krylov") s.linear_solver = LinearSolver::kKrylov;
  if (which == "klu") s.linear_solver = LinearSolver::kSparse;
  const Outcome r = run(d, s);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const auto x = r.sink.column("x");
  ASSERT_EQ(x.size(), 2001u);
  const double scale = 1.0 / 4.0;  // F / k, the static deflection
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::fabs(x[i] - step_response(r.sink.times()[i], 1.0, 0.4, 4.0, 1.0)));
  EXPECT_LT(worst / scale, 1e-6);
  if (which == "krylov") {
    EXPECT_GT(r.result.stats.jacobian_vector_products, 0);
    EXPECT_EQ(r.result.stats.jacobian_evaluations, 0);
  }
  if (which == "bdf" || which == "klu") {
    EXPECT_GT(r.result.stats.jacobian_evaluations, 0);
  }
  EXPECT_EQ(r.result.stats.linear_solver, which == "bdf"     ? "dense"
                                          : which == "adams" ? "none"
                                                             : which);
}

INSTANTIATE_TEST_SUITE_P(Solvers, MassSpringDamper,
                         ::testing::Values("bdf", "krylov", "klu", "adams"));

TEST(MassSpringDamperVariant, SineForceChangesTheResultWithoutEditingTheFile) {
  LoadedDiagram step = load_diagram(example_diagram("mass_spring_damper"));
  LoadOptions o;
  o.variants["force"] = "sine";
  LoadedDiagram sine = load_diagram(example_diagram("mass_spring_damper"), o);
  ASSERT_EQ(sine.variants.size(), 1u);
  EXPECT_EQ(sine.variants[0].choice, "sine");
  EXPECT_EQ(step.variants[0].choice, "step");
  const Outcome a = run(step, step.solver);
  const Outcome b = run(sine, sine.solver);
  // The force column is the sine itself; x differs from the step response.
  const auto f = b.sink.column("F");
  for (std::size_t i = 0; i < f.size(); i += 97)
    EXPECT_NEAR(f[i], std::sin(1.5 * b.sink.times()[i]), 1e-12);
  EXPECT_GT(std::fabs(a.sink.column("x").back() - b.sink.column("x").back()), 1e-3);
  // Steady state of the sine response: amplitude F / sqrt((k - m w^2)^2 + (c w)^2).
  const double w = 1.5;
  const double amplitude = 1.0 / std::hypot(4.0 - w * w, 0.4 * w);
  LoadOptions longer = o;
  LoadedDiagram sine_long = load_diagram(example_diagram("mass_spring_damper"), longer);
  SolverSettings s = sine_long.solver;
  s.final_time = 120.0;
  const Outcome c = run(sine_long, s);
  double peak = 0.0;
  const auto x = c.sink.column("x");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (c.sink.times()[i] > 100.0) peak = std::max(peak, std::fabs(x[i]));
  EXPECT_NEAR(peak, amplitude, 1e-4 * amplitude);  // the 0.01 s grid samples the crest to 1e-4
}

TEST(SampledDataLoop, MatchesItsClosedFormDiscreteSolution) {
  LoadedDiagram d = load_diagram(example_diagram("sampled_data_loop"));
  const Outcome r = run(d, d.solver);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  // Plant x' = a x + b u with u held on [kT, (k+1)T): x[k+1] = Phi x[k] + Gamma u[k],
  // Phi = e^{aT}, Gamma = (e^{aT} - 1) b / a; the PI law u[k] = Ki s[k] + Kp (r - x[k]),
  // s[k+1] = s[k] + T (r - x[k]).
  const double a = -0.5, b = 1.0, T = 0.1, Kp = 1.5, Ki = 1.0, ref = 1.0;
  const double phi = std::exp(a * T), gamma = (phi - 1.0) / a * b;
  std::vector<double> xk, uk;
  double x = 0.0, s = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double e = ref - x;
    const double u = Ki * s + Kp * e;
    xk.push_back(x);
    uk.push_back(u);
    x = phi * x + gamma * u;
    s += T * e;
  }
  const auto& times = r.sink.times();
  const auto y = r.sink.column("y");
  const auto u = r.sink.column("u");
  const auto ys = r.sink.column("y_sampled");
  int checked = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    const int k = static_cast<int>(std::floor(t / T + 1e-9));
    // Between hits u is held at u[k] and x follows the exact plant response; the
    // tolerance 1e-8 is the integration error at rtol 1e-10 (plus Kp times it in u).
    EXPECT_NEAR(u[i], uk[k], 1e-8) << "t = " << t;
    EXPECT_NEAR(ys[i], xk[k], 1e-8) << "t = " << t;
    const double tau = t - k * T;
    const double exact = std::exp(a * tau) * xk[k] + (std::exp(a * tau) - 1.0) / a * b * uk[k];
    EXPECT_NEAR(y[i], exact, 1e-8) << "t = " << t;
    ++checked;
  }
  EXPECT_EQ(checked, 201);
  EXPECT_EQ(r.result.stats.discrete_hits, 101);
  // The loop settles at the reference (integral action).
  EXPECT_NEAR(y.back(), 1.0, 1e-2);
}

TEST(VanDerPolStiff, RelaxationPeriodMatchesTheAsymptoticFormulaAndBdfBeatsAdams) {
  LoadedDiagram d = load_diagram(example_diagram("van_der_pol_stiff"));
  const Outcome r = run(d, d.solver);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  // Downward zero crossings of x, linearly interpolated on the 0.5 s grid.
  const auto x = r.sink.column("x");
  const auto& t = r.sink.times();
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] > 0.0 && x[i] <= 0.0)
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]));
  ASSERT_GE(crossings.size(), 2u);
  // Period of relaxation oscillations: (3 - 2 ln 2) mu + 7.014 mu^(-1/3) + O(ln mu / mu)
  // (Dorodnitsyn's asymptotics), 1614.4 for mu = 1000.
  const double mu = 1000.0;
  const double period = (3.0 - 2.0 * std::log(2.0)) * mu + 7.014 * std::cbrt(1.0 / mu);
  EXPECT_NEAR(crossings[1] - crossings[0], period, 0.005 * period);
  // Stiffness: BDF's step count stays small; Adams (non-stiff) needs far more steps
  // for the first 100 s alone.
  EXPECT_LT(r.result.stats.steps, 5000);
  SolverSettings adams = d.solver;
  adams.method = Method::kAdams;
  adams.final_time = 100.0;
  SolverSettings bdf = d.solver;
  bdf.final_time = 100.0;
  const Outcome ra = run(d, adams);
  const Outcome rb = run(d, bdf);
  ASSERT_EQ(ra.result.status, RunResult::Status::kCompleted) << ra.result.message;
  EXPECT_GT(ra.result.stats.steps, 10 * rb.result.stats.steps)
      << "adams " << ra.result.stats.steps << " bdf " << rb.result.stats.steps;
}

}  // namespace
}  // namespace flotilla::examples_test

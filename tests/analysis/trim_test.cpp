// `flotilla trim` (framework/studies/trim.hpp, docs/trim.md) against analytic steady states:
// the damped pendulum m l^2 theta'' = -m g l sin(theta) - b theta' + tau of
// diagrams/examples/pendulum_torque.json (m = l = 1, g = 9.81, b = 0.5, tau = 4.905 =
// m g l / 2: theta* = pi/6) and the tank V' = q - V / tau of diagrams/examples/tank_inflow.json
// (q = 2 at t0 = 0, tau = 5: V* = q tau = 10).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "framework/engine/error.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/studies/trim.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::trim_test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMgl = 9.81;  // m g l
constexpr double kTau = 4.905;
constexpr double kDamping = 0.5;

using test::example_diagram;

TrimResult trim_example(const std::string& name, const TrimRequest& request = {}) {
  const LoadedDiagram d = load_diagram(example_diagram(name));
  return trim(d, d.solver, request);
}

double state(const TrimResult& r, const std::string& name) {
  for (const TrimState& s : r.states)
    if (s.name == name) return s.value;
  ADD_FAILURE() << "no state " << name;
  return NAN;
}

std::string exact(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// The 2-norm condition number of the pendulum's Jacobian d(omega, omega')/d(theta, omega) =
// [[0, 1], [-m g l cos(theta) / (m l^2), -b / (m l^2)]] (the order of the unknowns does not
// change it).
double pendulum_condition(double theta) {
  Eigen::Matrix2d j;
  j << 0.0, 1.0, -kMgl * std::cos(theta), -kDamping;
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(j);
  return svd.singularValues()(0) / svd.singularValues()(1);
}

// No equilibrium: x' = 1.
const char* const kRamp = R"({
  "name": "ramp",
  "blocks": [
    {"name": "one", "type": "Constant", "params": {"value": 1.0}},
    {"name": "x", "type": "Integrator", "params": {"initial_condition": 0.0}}
  ],
  "connections": [{"from": "one.y", "to": "x.u"}],
  "solver": {"t_final": 1.0}
})";

template <class E>
std::string error_of(const LoadedDiagram& d, const TrimRequest& request) {
  try {
    trim(d, d.solver, request);
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "trim did not throw the expected error";
  return "";
}

// From rest at theta = 0: theta* = asin(tau / (m g l)) = pi/6, omega* = 0, to 1e-9 (measured:
// exact to the last bit or two), in a few Newton iterations; the condition number that of
// the analytic Jacobian to 1e-6 (central differences).
TEST(Trim, PendulumEquilibriumIsPiOverSix) {
  const TrimResult r = trim_example("pendulum_torque");
  EXPECT_NEAR(state(r, "theta[0]"), kPi / 6, 1e-9);
  EXPECT_NEAR(state(r, "omega[0]"), 0.0, 1e-9);
  EXPECT_LE(r.residual_norm, 1e-10);
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.iterations, 20);
  EXPECT_EQ(r.free_states, 2);
  EXPECT_NEAR(r.condition_number, pendulum_condition(kPi / 6), 1e-6 * r.condition_number);
  std::printf("pendulum: theta - pi/6 = %.3g in %ld iterations, residual %.3g, cond %.6g\n",
              state(r, "theta[0]") - kPi / 6, r.iterations, r.residual_norm, r.condition_number);
}

// Started near the upper equilibrium (--guess theta[0]=2.5), Newton finds it: 5 pi/6.
TEST(Trim, GuessLeadsToTheUpperEquilibrium) {
  TrimRequest request;
  request.guesses = {"theta[0]=2.5"};
  const TrimResult r = trim_example("pendulum_torque", request);
  EXPECT_NEAR(state(r, "theta[0]"), 5 * kPi / 6, 1e-9);
  EXPECT_NEAR(state(r, "omega[0]"), 0.0, 1e-9);
  EXPECT_NEAR(r.condition_number, pendulum_condition(5 * kPi / 6), 1e-6 * r.condition_number);
}

// The tank's level where inflow = outflow: V* = q(t0) tau = 2 * 5 = 10, to 1e-9.
TEST(Trim, TankLevelIsInflowTimesTimeConstant) {
  const TrimResult r = trim_example("tank_inflow");
  ASSERT_EQ(r.states.size(), 1u);
  EXPECT_EQ(r.states[0].name, "tank[0]");
  EXPECT_NEAR(r.states[0].value, 10.0, 1e-9);
  EXPECT_LE(r.residual_norm, 1e-10);
  EXPECT_NEAR(r.condition_number, 1.0, 1e-12);  // a 1 x 1 Jacobian
}

// theta held at pi/4 (--fix) with the torque solved for (--inputs torque.y): the readers
// must see tau = m g l sin(pi/4) (to 1e-8), the perturbation that minus the Constant's 4.905.
TEST(Trim, FixedStateFindsTheHoldingTorque) {
  TrimRequest request;
  request.fixes = {"theta[0]=" + exact(kPi / 4)};
  request.inputs = {"torque.y"};
  const TrimResult r = trim_example("pendulum_torque", request);
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_EQ(r.inputs[0].name, "torque.y");
  EXPECT_NEAR(r.inputs[0].value, kMgl * std::sin(kPi / 4), 1e-8);
  EXPECT_NEAR(r.inputs[0].perturbation, kMgl * std::sin(kPi / 4) - kTau, 1e-8);
  EXPECT_EQ(state(r, "theta[0]"), kPi / 4);  // held exactly
  EXPECT_NEAR(state(r, "omega[0]"), 0.0, 1e-9);
  EXPECT_EQ(r.free_states, 1);
  for (const TrimState& s : r.states) EXPECT_EQ(s.fixed, s.name == "theta[0]") << s.name;
}

// A guess of the input's perturbation (--guess torque.y=2, near the 2.0317 needed) leads to
// the same torque, to 1e-8.
TEST(Trim, GuessOfAnInputPerturbation) {
  TrimRequest request;
  request.fixes = {"theta[0]=" + exact(kPi / 4)};
  request.inputs = {"torque.y"};
  request.guesses = {"torque.y=2"};
  const TrimResult r = trim_example("pendulum_torque", request);
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_NEAR(r.inputs[0].value, kMgl * std::sin(kPi / 4), 1e-8);
}

// One Newton iteration is not enough from rest: KIN_MAXITER_REACHED, a SolverError.
TEST(Trim, IterationLimitIsASolverError) {
  const LoadedDiagram d = load_diagram(example_diagram("pendulum_torque"));
  TrimRequest request;
  request.max_iterations = 1;
  const std::string message = error_of<SolverError>(d, request);
  EXPECT_NE(message.find("did not converge after 1 iteration (KINSOL KIN_MAXITER_REACHED"),
            std::string::npos)
      << message;
}

// An output fixed instead (sin(theta) = 0.5, at the Trigonometry block's output) with the
// torque solved for: theta = pi/6 and tau = m g l / 2 = 4.905 (perturbation 0), to 1e-8.
TEST(Trim, FixedOutputFindsStateAndInput) {
  TrimRequest request;
  request.fixes = {"sin_theta.y=0.5"};
  request.inputs = {"net_torque.u1"};  // the Sum's input port (a leaf block's input)
  const TrimResult r = trim_example("pendulum_torque", request);
  EXPECT_NEAR(state(r, "theta[0]"), kPi / 6, 1e-9);
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_NEAR(r.inputs[0].value, kTau, 1e-8);
  EXPECT_NEAR(r.inputs[0].perturbation, 0.0, 1e-8);
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_EQ(r.outputs[0].name, "sin_theta.y");
  EXPECT_NEAR(r.outputs[0].value, 0.5, 1e-10);
}

// A state fixed without an input: 1 unknown for 2 equations.
TEST(Trim, NonSquareRequestIsRefused) {
  const LoadedDiagram d = load_diagram(example_diagram("pendulum_torque"));
  TrimRequest request;
  request.fixes = {"theta[0]=0.5"};
  const std::string message = error_of<DiagramError>(d, request);
  EXPECT_NE(message.find("not square: 1 unknown (1 free state, 0 inputs) for 2 equations "
                         "(2 state derivatives, 0 fixed outputs)"),
            std::string::npos)
      << message;
  request.fixes.clear();
  request.inputs = {"torque.y"};  // 3 unknowns for 2 equations
  EXPECT_NE(error_of<DiagramError>(d, request).find("3 unknowns (2 free states, 1 input)"),
            std::string::npos);
}

// x' = 1 has no equilibrium: KINSOL fails, a SolverError naming the diagram and the reason.
TEST(Trim, NoEquilibriumIsASolverError) {
  const LoadedDiagram d = load_diagram_text(kRamp, "ramp.json");
  const std::string message = error_of<SolverError>(d, {});
  EXPECT_NE(message.find("trim of ramp.json did not converge"), std::string::npos) << message;
  EXPECT_NE(message.find("KINSOL KIN_"), std::string::npos) << message;
  EXPECT_NE(message.find("residual reached max |F| = 1"), std::string::npos) << message;
}

// Bad --fix and --guess values name the option and what was expected.
TEST(Trim, BadFixesAndGuessesAreRefused) {
  const LoadedDiagram d = load_diagram(example_diagram("pendulum_torque"));
  const auto fix_error = [&d](const std::string& fix) {
    TrimRequest request;
    request.fixes = {fix};
    return error_of<DiagramError>(d, request);
  };
  EXPECT_NE(fix_error("nosuch[0]=1").find("--fix 'nosuch[0]=1': 'nosuch[0]' names no state"),
            std::string::npos);
  EXPECT_NE(fix_error("theta[0]").find("--fix 'theta[0]': expected NAME=VALUE"), std::string::npos);
  EXPECT_NE(fix_error("=1").find("expected NAME=VALUE"), std::string::npos);
  EXPECT_NE(fix_error("theta[0]=abc").find("'abc' is not a finite number"), std::string::npos);
  EXPECT_NE(fix_error("theta[0]=1e400").find("not a finite number"), std::string::npos);
  EXPECT_NE(fix_error("theta[2]=1").find("names no state"), std::string::npos);
  TrimRequest twice;
  twice.fixes = {"theta[0]=1", "theta[0]=2"};
  twice.inputs = {"torque.y"};
  EXPECT_NE(error_of<DiagramError>(d, twice).find("fixed twice"), std::string::npos);
  TrimRequest guess;
  guess.guesses = {"nosuch=1"};
  EXPECT_NE(error_of<DiagramError>(d, guess).find("--guess 'nosuch=1': 'nosuch' is neither"),
            std::string::npos);
}

// A vector signal needs an index.
TEST(Trim, VectorOutputNeedsAnIndex) {
  const LoadedDiagram d = load_diagram_text(R"({
    "name": "pair",
    "blocks": [
      {"name": "c", "type": "Constant", "params": {"value": [1.0, 2.0]}},
      {"name": "x", "type": "Integrator", "params": {"initial_condition": [0.0, 0.0]}},
      {"name": "leak", "type": "Sum", "params": {"signs": "+-", "width": 2}}
    ],
    "connections": [
      {"from": "c.y", "to": "leak.u1"}, {"from": "x.y", "to": "leak.u2"},
      {"from": "leak.y", "to": "x.u"}
    ],
    "solver": {"t_final": 1.0}
  })",
                                            "pair.json");
  TrimRequest request;
  request.fixes = {"c.y=1"};
  EXPECT_NE(error_of<DiagramError>(d, request)
                .find("the signal 'c.y' has 2 elements; fix one, as 'c.y[0]' to 'c.y[1]'"),
            std::string::npos);
  // Without fixes: x* = c, to 1e-9. The system is linear, but the central differences' J is
  // exact to about 1e-11 only, so one Newton step leaves about that (measured: 1e-11),
  // below ftol = 1e-10, where KINSOL stops.
  const TrimResult r = trim(d, d.solver, {});
  EXPECT_NEAR(state(r, "x[0]"), 1.0, 1e-9);
  EXPECT_NEAR(state(r, "x[1]"), 2.0, 1e-9);
  EXPECT_LE(r.residual_norm, 1e-10);
}

// The command line: trim.json's numbers, the summary, and exit code 2 without writing
// trim.json when it fails (a previous complete one kept).
TEST(TrimCli, WritesTrimJson) {
  const std::string out = test::temp_dir("trim_cli");
  const test::CommandResult r = test::run_flotilla(
      "trim diagrams/examples/pendulum_torque.json --fix theta[0]=" + exact(kPi / 4) +
      " --inputs torque.y --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("flotilla: trimmed in "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Jacobian condition number"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("theta[0] = 0.7853981633974483 (fixed)"), std::string::npos) << r.out;
  const Json j = Json::parse(test::read_file(out + "/trim.json"));
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["diagram"], "diagrams/examples/pendulum_torque.json");
  EXPECT_GT(j["iterations"].get<int>(), 0);
  EXPECT_LE(j["residual_norm"].get<double>(), 1e-10);
  EXPECT_GT(j["condition_number"].get<double>(), 1.0);
  ASSERT_EQ(j["inputs"].size(), 1u);
  EXPECT_EQ(j["inputs"][0]["name"], "torque.y");
  EXPECT_NEAR(j["inputs"][0]["value"].get<double>(), kMgl * std::sin(kPi / 4), 1e-8);
  ASSERT_EQ(j["states"].size(), 2u);
  for (const Json& s : j["states"]) {
    if (s["name"] == "theta[0]") {
      EXPECT_EQ(s["value"].get<double>(), kPi / 4);
      EXPECT_EQ(s["fixed"], true);
    } else {
      EXPECT_EQ(s["name"], "omega[0]");
      EXPECT_NEAR(s["value"].get<double>(), 0.0, 1e-9);
      EXPECT_EQ(s["fixed"], false);
    }
  }
  EXPECT_TRUE(j["outputs"].empty());
}

TEST(TrimCli, FailureExitsWithTwoAndKeepsThePreviousOutput) {
  const std::string out = test::temp_dir("trim_cli_fail");
  ASSERT_EQ(test::run_flotilla("trim diagrams/examples/tank_inflow.json --out " + out).exit_code,
            0);
  const std::string before = test::read_file(out + "/trim.json");
  EXPECT_NE(before.find("\"tank[0]\""), std::string::npos);
  const std::string ramp = out + "/ramp.json";
  {
    FILE* f = std::fopen(ramp.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(kRamp, f);
    std::fclose(f);
  }
  const test::CommandResult r = test::run_flotilla("trim " + ramp + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("flotilla: error: trim of " + ramp + " did not converge"), std::string::npos)
      << r.err;
  EXPECT_EQ(test::read_file(out + "/trim.json"), before);  // not replaced, not removed
  EXPECT_FALSE(std::filesystem::exists(out + "/trim.json.partial"));

  const test::CommandResult bad = test::run_flotilla(
      "trim diagrams/examples/pendulum_torque.json --fix theta[0]=x --out " + out);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("flotilla: error: diagrams/examples/pendulum_torque.json: --fix "
                         "'theta[0]=x': 'x' is not a finite "
                         "number"),
            std::string::npos)
      << bad.err;
  const test::CommandResult square = test::run_flotilla(
      "trim diagrams/examples/pendulum_torque.json --fix omega[0]=0 --out " + out);
  EXPECT_EQ(square.exit_code, 2);
  EXPECT_NE(square.err.find("not square"), std::string::npos) << square.err;
  EXPECT_EQ(test::read_file(out + "/trim.json"), before);
}

}  // namespace
}  // namespace flotilla::trim_test

// diagrams/examples/van_der_pol_fcn.json: the stiff Van der Pol oscillator with its
// right-hand side in one Fcn block, against diagrams/examples/van_der_pol_stiff.json (the
// same equation from Product, Sum, Gain and Constant blocks). The Fcn expression
// mu*((1 - u1^2)*u2) - u1 does the primitive chain's double operations in its order (u1^2
// is u1*u1), so the two diagrams are the same system to the last bit: the same steps and
// values. The test asks for identical step and evaluation counts and values within 1e-12
// (relative) at every logged time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::van_der_pol_fcn_example_test {
namespace {

struct Outcome {
  MemorySink sink;
  RunResult result;
};

Outcome run(const std::string& name) {
  const LoadedDiagram d = load_diagram(test::source_dir() + "/diagrams/examples/" + name + ".json");
  Outcome r;
  Simulator sim(d.system, d.solver);
  r.result = sim.run(resolve_log(d.system, d.log), r.sink);
  return r;
}

TEST(VanDerPolFcnExample, SameStepsAndValuesAsThePrimitiveBlocks) {
  const Outcome fcn = run("van_der_pol_fcn");
  const Outcome primitive = run("van_der_pol_stiff");
  ASSERT_EQ(fcn.result.status, RunResult::Status::kCompleted) << fcn.result.message;
  ASSERT_EQ(primitive.result.status, RunResult::Status::kCompleted) << primitive.result.message;
  EXPECT_EQ(fcn.result.stats.steps, primitive.result.stats.steps);
  EXPECT_EQ(fcn.result.stats.rhs_evaluations, primitive.result.stats.rhs_evaluations);
  EXPECT_EQ(fcn.result.stats.jacobian_evaluations, primitive.result.stats.jacobian_evaluations);
  EXPECT_EQ(fcn.result.stats.error_test_failures, primitive.result.stats.error_test_failures);
  EXPECT_GT(fcn.result.stats.steps, 100);  // a real stiff run, not a trivial one
  ASSERT_EQ(fcn.sink.columns(), primitive.sink.columns());
  ASSERT_EQ(fcn.sink.times(), primitive.sink.times());
  ASSERT_EQ(fcn.sink.times().size(), 6001u);  // 0 to 3000 s every 0.5 s
  double worst = 0.0;
  for (const std::string column : {"x", "xdot"}) {
    const auto a = fcn.sink.column(column);
    const auto b = primitive.sink.column(column);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double scale = std::max(1.0, std::fabs(b[i]));
      const double relative = std::fabs(a[i] - b[i]) / scale;
      worst = std::max(worst, relative);
      EXPECT_LE(relative, 1e-12) << column << " at t = " << fcn.sink.times()[i];
    }
  }
  // The order of operations matches, so the values are in fact identical.
  EXPECT_EQ(worst, 0.0);
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// An Fcn reads the parameters of the file that declares it: inside a subsystem instance,
// the instance's bound values (not the top level's of the same name); at top level, a
// value given on the command line. Run by CVODE: x' = -a x, x(0) = 1, so x(1) = e^-a.
TEST(FcnParameters, AnFcnReadsTheParametersOfItsOwnFile) {
  const std::string dir = test::temp_dir("fcn_scope");
  write(dir + "/decay.json", R"({
    "parameters": {"a": 1.0, "k": [0.0, -1.0]},
    "blocks": [{"name": "out", "type": "Outport"},
               {"name": "x", "type": "Integrator", "params": {"initial_condition": 1.0}},
               {"name": "rate", "type": "Fcn", "params": {"expression": "k[1] * a * u"}}],
    "connections": [{"from": "x.y", "to": ["rate.u1", "out"]}, {"from": "rate.y", "to": "x.u"}]
  })");
  write(dir + "/top.json", R"({
    "parameters": {"a": 100.0, "b": 2.0},
    "blocks": [{"name": "inner", "subsystem": "decay.json", "params": {"a": "=b"}},
               {"name": "scaled", "type": "Fcn", "params": {"expression": "a * u"}}],
    "connections": [{"from": "inner.out", "to": "scaled.u1"}],
    "log": {"x": "inner.out", "ax": "scaled.y"},
    "solver": {"method": "bdf", "rtol": 1e-10, "atol": 1e-12, "t_final": 1.0,
               "output_interval": 0.5}
  })");
  LoadOptions options;
  options.parameters["b"] = 3.0;  // --param b=3: the instance binds a = b = 3
  const LoadedDiagram d = load_diagram(dir + "/top.json", options);
  MemorySink sink;
  Simulator sim(d.system, d.solver);
  const RunResult result = sim.run(resolve_log(d.system, d.log), sink);
  ASSERT_EQ(result.status, RunResult::Status::kCompleted) << result.message;
  const auto x = sink.column("x");
  const auto ax = sink.column("ax");
  EXPECT_NEAR(x.back(), std::exp(-3.0), 1e-8);
  EXPECT_EQ(ax.back(), 100.0 * x.back());  // the top level's a
}

}  // namespace
}  // namespace flotilla::van_der_pol_fcn_example_test

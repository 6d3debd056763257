// The initialisation pass: a block may take its initial state from its input at t0.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/first_order_filter.hpp"
#include "blocks/generic/gain.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::initialization_test {
namespace {

// x' = -x, x(0) = 2; alpha = 3 x; T nu' = alpha - nu with nu(0) = alpha(0) = 6.
// Then nu(t) = 6 e^{-t} + (6 T / (1 - T)) (e^{-t/T} - e^{-t}) ... for nu(0) = alpha(0)
// the solution of T nu' = 6 e^{-t} - nu is nu = c e^{-t/T} + 6 e^{-t} / (1 - T), with
// c = 6 - 6 / (1 - T).
TEST(Initialization, FilterStartsAtItsInputAtT0) {
  const double T = 0.2;
  DiagramBuilder b;
  b.add("x", std::make_unique<blocks::Integrator>(Eigen::VectorXd::Constant(1, 2.0)));
  b.add("minus", std::make_unique<blocks::Gain>(-1.0, 1));
  // The filter is declared before its input's producers: the initialisation order,
  // not the declaration order, must put them first.
  b.add("filter", std::make_unique<blocks::FirstOrderFilter>(T, 1, true));
  b.add("alpha", std::make_unique<blocks::Gain>(3.0, 1));
  b.connect("x.y", "minus.u");
  b.connect("minus.y", "x.u");
  b.connect("x.y", "alpha.u");
  b.connect("alpha.y", "filter.u");
  System system = std::move(b).build();
  SolverSettings s;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-12;
  s.final_time = 2.0;
  s.output_interval = 0.1;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r =
      sim.run(resolve_log(system, {{"nu", "filter.y"}, {"alpha", "alpha.y"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  EXPECT_EQ(sink.column("nu")[0], 6.0);
  EXPECT_EQ(sink.column("alpha")[0], 6.0);
  const double c = 6.0 - 6.0 / (1.0 - T);
  for (std::size_t i = 0; i < sink.times().size(); ++i) {
    const double t = sink.times()[i];
    EXPECT_NEAR(sink.column("nu")[i], c * std::exp(-t / T) + 6.0 * std::exp(-t) / (1.0 - T), 1e-8);
  }
}

TEST(Initialization, AFilterStartingAtItsOwnOutputIsAnInitialisationLoop) {
  DiagramBuilder b;
  b.add("filter", std::make_unique<blocks::FirstOrderFilter>(0.1, 1, true));
  b.add("g", std::make_unique<blocks::Gain>(0.5, 1));
  b.connect("filter.y", "g.u");
  b.connect("g.y", "filter.u");
  try {
    std::move(b).build();
    FAIL() << "expected an initialisation loop";
  } catch (const DiagramError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("initialisation loop"), std::string::npos) << what;
    EXPECT_NE(what.find("filter.y -> g.u"), std::string::npos) << what;
    EXPECT_NE(what.find("g.y -> filter.u"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace flotilla::initialization_test

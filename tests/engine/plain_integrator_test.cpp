// Plain integrators (Block::is_plain_integrator): an Integrator without limits says it is
// y = x, xdot = u, and the simulator's loops copy its state and its input without calling
// it; a linearization's perturbed inputs reach the copy; a block that claims it without the
// ports for it is refused; a sweep may not turn a block into another kind.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "blocks/generic/constant.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/studies/linearize_diagram.hpp"

namespace flotilla::plain_integrator_test {
namespace {

TEST(PlainIntegrator, AnIntegratorIsOneWithoutLimits) {
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2);
  EXPECT_TRUE(blocks::Integrator(x0).is_plain_integrator());
  blocks::IntegratorOptions reset;
  reset.reset = CrossingDirection::kRising;
  EXPECT_TRUE(blocks::Integrator(x0, reset).is_plain_integrator());  // y = x, xdot = u still
  blocks::IntegratorOptions limited;
  limited.upper_limit = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_FALSE(blocks::Integrator(x0, limited).is_plain_integrator());
}

// Says it is a plain integrator of x(0) = 1, but its outputs() and derivatives() write
// NaN: the run's y = 1 + 2 t for u = 2 is the loops' copies (a call of either would fail
// the run on a non-finite value).
class SaysPlain final : public Block {
 public:
  SaysPlain() {
    declare_input("u", 1);
    declare_output("y", 1, false);
    declare_continuous_state(1);
  }
  void outputs(const Context& ctx) const override {
    ctx.output(0)[0] = std::numeric_limits<double>::quiet_NaN();
  }
  void derivatives(const Context&, VectorMap xdot) const override {
    xdot[0] = std::numeric_limits<double>::quiet_NaN();
  }
  void initial_conditions(const Context&, VectorMap x0, VectorMap) const override { x0[0] = 1.0; }
  bool is_plain_integrator() const override { return true; }
};

System constant_into(std::unique_ptr<Block> block, int width) {
  DiagramBuilder b;
  b.add("u", std::make_unique<blocks::Constant>(Eigen::VectorXd::Constant(width, 2.0)));
  b.add("f", std::move(block));
  b.connect("u.y", "f.u");
  return std::move(b).build();
}

TEST(PlainIntegrator, TheSimulatorCopiesWithoutCallingTheBlock) {
  const System sys = constant_into(std::make_unique<SaysPlain>(), 1);
  SolverSettings s;
  s.final_time = 1.0;
  s.output_interval = 0.25;
  Simulator sim(sys, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(sys, {{"y", "f.y"}}), sink);
  ASSERT_TRUE(ran_to_end(r.status)) << r.message;
  const auto& t = sink.times();
  const std::vector<double> y = sink.column("y");
  ASSERT_EQ(y.size(), 5u);
  // A constant derivative: BDF's polynomial holds it to rounding.
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(y[i], 1.0 + 2.0 * t[i], 1e-12) << t[i];
}

// Claims to be a plain integrator of two states with an output of one: refused by name.
class ClaimsWithoutThePorts final : public Block {
 public:
  ClaimsWithoutThePorts() {
    declare_input("u", 2);
    declare_output("y", 1, false);
    declare_continuous_state(2);
  }
  void outputs(const Context& ctx) const override { ctx.output(0)[0] = ctx.state()[0]; }
  void derivatives(const Context& ctx, VectorMap xdot) const override { xdot = ctx.input(0); }
  bool is_plain_integrator() const override { return true; }
};

TEST(PlainIntegrator, OneWhosePortsDoNotFitIsRefused) {
  const System sys = constant_into(std::make_unique<ClaimsWithoutThePorts>(), 2);
  try {
    Simulator sim(sys, SolverSettings{});
    FAIL() << "made a simulator";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("block 'f'"), std::string::npos) << e.what();
  }
}

// x1' = u - 3 x1 (the integrator's input a Sum) and x2' = u (its input the perturbed
// input itself): A = diag(-3, 0), B = [1; 1], C = I, D = 0.
TEST(PlainIntegrator, ALinearizationsPerturbedInputReachesTheCopy) {
  const std::string text = R"({
    "blocks": [
      {"name": "u", "type": "Constant", "params": {"value": 0.5}},
      {"name": "x1", "type": "Integrator", "params": {"initial_condition": 0.2}},
      {"name": "x2", "type": "Integrator"},
      {"name": "g", "type": "Gain", "params": {"gain": 3}},
      {"name": "s", "type": "Sum", "params": {"signs": "+-"}}
    ],
    "connections": [
      {"from": "u.y", "to": ["s.u1", "x2.u"]},
      {"from": "x1.y", "to": "g.u"},
      {"from": "g.y", "to": "s.u2"},
      {"from": "s.y", "to": "x1.u"}
    ],
    "solver": {"t_final": 1}
  })";
  const LoadedDiagram d = load_diagram_text(text, "mem/plain_integrator.json");
  LinearizeRequest request;
  request.inputs = {"u.y"};
  request.outputs = {"x1.y", "x2.y"};
  const auto report = linearize_diagram(d, d.solver, request);
  ASSERT_EQ(report.points.size(), 1u);
  const Linearization& lin = report.points[0].linearization;
  const Eigen::MatrixXd a = Eigen::MatrixXd(lin.a);
  const Eigen::MatrixXd b = Eigen::MatrixXd(lin.b);
  const Eigen::MatrixXd c = Eigen::MatrixXd(lin.c);
  ASSERT_EQ(a.rows(), 2);
  ASSERT_EQ(b.cols(), 1);
  EXPECT_NEAR(a(0, 0), -3.0, 1e-8);
  EXPECT_NEAR(a(0, 1), 0.0, 1e-8);
  EXPECT_NEAR(a(1, 0), 0.0, 1e-8);
  EXPECT_NEAR(a(1, 1), 0.0, 1e-8);
  EXPECT_NEAR(b(0, 0), 1.0, 1e-8);
  EXPECT_NEAR(b(1, 0), 1.0, 1e-8);
  EXPECT_TRUE(c.isApprox(Eigen::MatrixXd::Identity(2, 2), 1e-8)) << c;
}

// A reset Integrator is plain, and so is the one whose output its reset surface reads
// (the root function's calls copy it too): clock = t (x(0) = 0, u = 1), x = t reset to 0
// when clock - 0.5 rises through zero, so x(1) = 0.5; y = the integral of x, 0.125 +
// (t - 0.5)^2 / 2 after the reset; one event at t = 0.5.
TEST(PlainIntegrator, AResetThroughASurfaceThatReadsACopiedIntegrator) {
  const std::string text = R"({
    "blocks": [
      {"name": "one", "type": "Constant", "params": {"value": 1}},
      {"name": "half", "type": "Constant", "params": {"value": 0.5}},
      {"name": "zero", "type": "Constant", "params": {"value": 0}},
      {"name": "clock", "type": "Integrator"},
      {"name": "since", "type": "Sum", "params": {"signs": "+-"}},
      {"name": "x", "type": "Integrator", "params": {"reset": "rising"}},
      {"name": "y", "type": "Integrator"}
    ],
    "connections": [
      {"from": "one.y", "to": ["clock.u", "x.u"]},
      {"from": "clock.y", "to": "since.u1"},
      {"from": "half.y", "to": "since.u2"},
      {"from": "since.y", "to": "x.reset"},
      {"from": "zero.y", "to": "x.value"},
      {"from": "x.y", "to": "y.u"}
    ],
    "solver": {"t_final": 1, "output_interval": 0.25, "rtol": 1e-10, "atol": 1e-12}
  })";
  const LoadedDiagram d = load_diagram_text(text, "mem/plain_reset.json");
  EXPECT_TRUE(d.system.blocks()[static_cast<std::size_t>(d.system.find_block("x"))]
                  .block->is_plain_integrator());
  Simulator sim(d.system, d.solver);
  MemorySink sink;
  MemoryEventSink events;
  RunOptions options;
  options.events = &events;
  const RunResult r = sim.run(resolve_log(d.system, {{"x", "x.y"}, {"y", "y.y"}}), sink, options);
  ASSERT_TRUE(ran_to_end(r.status)) << r.message;
  ASSERT_EQ(events.events().size(), 1u);
  EXPECT_NEAR(events.events()[0].time, 0.5, 1e-9);
  const auto& t = sink.times();
  const std::vector<double> x = sink.column("x");
  const std::vector<double> y = sink.column("y");
  ASSERT_EQ(x.size(), 5u);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double after = t[i] - 0.5;
    EXPECT_NEAR(x[i], t[i] < 0.5 ? t[i] : after, 1e-8) << t[i];
    EXPECT_NEAR(y[i], t[i] < 0.5 ? t[i] * t[i] / 2 : 0.125 + after * after / 2, 1e-8) << t[i];
  }
}

// A sweep's case whose parameters make a Gain of a number (a signed sum) a Gain of a 1 x 1
// matrix (called), of the same ports: refused with the block's name, as any change of
// structure, rather than computed as the old kind.
TEST(PlainIntegrator, ASweepMayNotChangeWhatTheLoopsCompute) {
  auto with_gain = [](const std::string& gain) {
    return load_diagram_text(R"({
      "parameters": {"K": )" + gain +
                                 R"(},
      "blocks": [
        {"name": "u", "type": "Constant", "params": {"value": 1}},
        {"name": "k", "type": "Gain", "params": {"gain": "=K"}},
        {"name": "x", "type": "Integrator"}
      ],
      "connections": [{"from": "u.y", "to": "k.u"}, {"from": "k.y", "to": "x.u"}]
    })",
                             "mem/sweep_kind.json");
  };
  LoadedDiagram kept = with_gain("2");
  LoadedDiagram same_kind = with_gain("3");
  EXPECT_NO_THROW(kept.system.take_blocks_from(std::move(same_kind.system)));
  LoadedDiagram other_kind = with_gain("[[3]]");
  try {
    kept.system.take_blocks_from(std::move(other_kind.system));
    FAIL() << "took a matrix Gain for a scalar one";
  } catch (const DiagramError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block 'k'"), std::string::npos) << what;
    EXPECT_NE(what.find("differs in kind"), std::string::npos) << what;
  }
}

// The same for a block that is a plain integrator in one build and not in the other.
class PlainIf final : public Block {
 public:
  explicit PlainIf(bool plain) : plain_(plain) {
    declare_input("u", 1);
    declare_output("y", 1, false);
    declare_continuous_state(1);
  }
  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.state(); }
  void derivatives(const Context& ctx, VectorMap xdot) const override { xdot = ctx.input(0); }
  bool is_plain_integrator() const override { return plain_; }

 private:
  bool plain_;
};

TEST(PlainIntegrator, ASweepMayNotMakeABlockPlainOrNot) {
  System kept = constant_into(std::make_unique<PlainIf>(true), 1);
  System same = constant_into(std::make_unique<PlainIf>(true), 1);
  EXPECT_NO_THROW(kept.take_blocks_from(std::move(same)));
  System other = constant_into(std::make_unique<PlainIf>(false), 1);
  try {
    kept.take_blocks_from(std::move(other));
    FAIL() << "took a block that is not a plain integrator for one that is";
  } catch (const DiagramError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block 'f'"), std::string::npos) << what;
    EXPECT_NE(what.find("differs in kind"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace flotilla::plain_integrator_test

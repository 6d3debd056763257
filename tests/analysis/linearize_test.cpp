// flotilla linearize (framework/studies/linearization.hpp): A, B, C, D against analytic
// matrices (the mass-spring-damper, a StateSpace block, a TransferFunction's poles and
// transfer), the formation's A against dense central differences of the integrator's own
// right-hand side, the spectrum's blocks, and bad references.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "framework/engine/error.hpp"
#include "framework/engine/jacobian_pattern.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/studies/linearize_diagram.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::linearize_test {
namespace {

Eigen::MatrixXd dense(const SparseMatrix& m) {
  return Eigen::MatrixXd(m);
}

void expect_matrix(const SparseMatrix& got, const Eigen::MatrixXd& want, double tolerance,
                   const std::string& what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  const Eigen::MatrixXd g = dense(got);
  for (Eigen::Index r = 0; r < want.rows(); ++r)
    for (Eigen::Index c = 0; c < want.cols(); ++c)
      EXPECT_NEAR(g(r, c), want(r, c), tolerance) << what << "(" << r << ", " << c << ")";
}

LinearizationReport linearize_file(const std::string& relative, LinearizeRequest request) {
  const LoadedDiagram d = load_diagram(test::source_dir() + "/" + relative, {});
  return linearize_diagram(d, d.solver, request);
}

LinearizationReport linearize_text(const std::string& text, LinearizeRequest request) {
  const LoadedDiagram d = load_diagram_text(text, "mem/linearize.json");
  return linearize_diagram(d, d.solver, request);
}

// m x'' + c x' + k x = F with m = 1, c = 0.4, k = 4: A = [0 1; -k/m -c/m], B = [0; 1/m],
// C = I for (position, velocity), D = 0; poles -c/2m +- i sqrt(k/m - (c/2m)^2), damping
// c / (2 sqrt(k m)) = 0.1.
TEST(Linearize, MassSpringDamperGivesItsAnalyticMatrices) {
  LinearizeRequest request;
  request.inputs = {"plant.force"};
  request.outputs = {"plant.position", "plant.velocity"};
  const auto report = linearize_file("diagrams/examples/mass_spring_damper.json", request);
  ASSERT_EQ(report.points.size(), 1u);
  const Linearization& lin = report.points[0].linearization;
  Eigen::MatrixXd a(2, 2), b(2, 1), c = Eigen::MatrixXd::Identity(2, 2),
                                    d = Eigen::MatrixXd::Zero(2, 1);
  a << 0, 1, -4, -0.4;
  b << 0, 1;
  expect_matrix(lin.a, a, 1e-8, "A");
  expect_matrix(lin.b, b, 1e-8, "B");
  expect_matrix(lin.c, c, 1e-8, "C");
  expect_matrix(lin.d, d, 1e-8, "D");
  EXPECT_EQ(report.inputs, std::vector<std::string>{"plant.force"});
  EXPECT_EQ(report.outputs, (std::vector<std::string>{"plant.position", "plant.velocity"}));
  EXPECT_EQ(report.states, (std::vector<std::string>{"plant/dynamics[0]", "plant/dynamics[1]"}));
  const Spectrum& s = report.points[0].spectrum;
  ASSERT_EQ(s.modes.size(), 2u);
  for (const Mode& mode : s.modes) {
    EXPECT_NEAR(mode.value.real(), -0.2, 1e-8);
    EXPECT_NEAR(std::abs(mode.value.imag()), std::sqrt(4.0 - 0.04), 1e-8);
    EXPECT_NEAR(mode.damping, 0.1, 1e-8);
    EXPECT_NEAR(mode.natural_frequency, 2.0, 1e-8);
  }
  EXPECT_GT(s.modes[0].value.imag(), 0.0);  // the conjugate with +i first
  EXPECT_TRUE(s.complete());
}

// The operating point of --at T is the run's state at T: the step response of the same
// oscillator, x(t) = (1/k) (1 - e^(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t)),
// v(t) = (wn / (k sqrt(1 - zeta^2))) e^(-zeta wn t) sin wd t; a linear system's matrices do not
// depend on the point.
TEST(Linearize, AtATimeTakesTheStateTheRunReaches) {
  LinearizeRequest request;
  request.times = {0.0, 3.0, 7.5};
  const auto report = linearize_file("diagrams/examples/mass_spring_damper.json", request);
  ASSERT_EQ(report.points.size(), 3u);
  const double k = 4.0, wn = 2.0, zeta = 0.1, wd = wn * std::sqrt(1 - zeta * zeta);
  for (const auto& point : report.points) {
    const Linearization& lin = point.linearization;
    const double t = lin.time;
    const double e = std::exp(-zeta * wn * t);
    const double x =
        (1 - e * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t))) / k;
    const double v = wn / (k * std::sqrt(1 - zeta * zeta)) * e * std::sin(wd * t);
    EXPECT_NEAR(lin.state[0], x, 1e-7) << "t = " << t;
    EXPECT_NEAR(lin.state[1], v, 1e-7) << "t = " << t;
    EXPECT_NEAR(dense(lin.a)(1, 0), -4.0, 1e-8);
    EXPECT_EQ(lin.b.cols(), 0);  // no inputs asked
  }
  EXPECT_EQ(report.points[1].linearization.time, 3.0);
}

// One StateSpace block returns its own matrices, at a state away from the origin.
TEST(Linearize, AStateSpaceBlockReturnsItsOwnMatrices) {
  const std::string text = R"({
    "blocks": [
      {"name": "u", "type": "Constant", "params": {"value": [0.5, -2]}},
      {"name": "sys", "type": "StateSpace", "params": {
        "A": [[-1, 2, 0], [0, -3, 1], [4, 0, -5]],
        "B": [[1, 0], [0, 2], [-1, 3]],
        "C": [[1, 1, 0], [0, -2, 7]],
        "D": [[0.5, 0], [0, -1.5]],
        "initial_condition": [1, -2, 3]}}],
    "connections": [{"from": "u.y", "to": "sys.u"}],
    "log": {"y": "sys.y"},
    "solver": {"t_final": 1, "rtol": 1e-9, "atol": 1e-12}})";
  LinearizeRequest request;
  request.inputs = {"sys.u"};  // the block's input port
  request.outputs = {"sys.y"};
  request.times = {0.25};
  const auto report = linearize_text(text, request);
  const Linearization& lin = report.points[0].linearization;
  Eigen::MatrixXd a(3, 3), b(3, 2), c(2, 3), d(2, 2);
  a << -1, 2, 0, 0, -3, 1, 4, 0, -5;
  b << 1, 0, 0, 2, -1, 3;
  c << 1, 1, 0, 0, -2, 7;
  d << 0.5, 0, 0, -1.5;
  expect_matrix(lin.a, a, 1e-8, "A");
  expect_matrix(lin.b, b, 1e-8, "B");
  expect_matrix(lin.c, c, 1e-8, "C");
  expect_matrix(lin.d, d, 1e-8, "D");
  EXPECT_EQ(report.inputs, (std::vector<std::string>{"sys.u[0]", "sys.u[1]"}));
  EXPECT_EQ(lin.a.nonZeros(), 6);  // the exact zeros within the pattern are not kept
  EXPECT_EQ(lin.pattern_nonzeros, 9);
}

// A TransferFunction (s + 3) / ((s + 1)(s + 2)(s + 3)): its realization's poles are -1, -2,
// -3 (the common root is not cancelled), and C (sI - A)^-1 B + D equals num(s) / den(s).
TEST(Linearize, ATransferFunctionGivesItsPolesAndItsTransfer) {
  const std::string text = R"({
    "blocks": [
      {"name": "u", "type": "Constant", "params": {"value": 1}},
      {"name": "g", "type": "TransferFunction", "params": {
        "numerator": [1, 3], "denominator": [1, 6, 11, 6]}}],
    "connections": [{"from": "u.y", "to": "g.u"}],
    "log": {"y": "g.y"}, "solver": {"t_final": 1}})";
  LinearizeRequest request;
  request.inputs = {"u.y"};  // the signal: every reader sees the perturbation
  request.outputs = {"g.y"};
  const auto report = linearize_text(text, request);
  const auto& modes = report.points[0].spectrum.modes;
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_NEAR(modes[0].value.real(), -1.0, 1e-7);
  EXPECT_NEAR(modes[1].value.real(), -2.0, 1e-7);
  EXPECT_NEAR(modes[2].value.real(), -3.0, 1e-7);
  for (const Mode& m : modes) EXPECT_EQ(m.value.imag(), 0.0);
  const Linearization& lin = report.points[0].linearization;
  for (const double s : {0.0, 2.0, -0.5}) {
    const Eigen::MatrixXd shifted = s * Eigen::MatrixXd::Identity(3, 3) - dense(lin.a);
    const double g = (dense(lin.c) * shifted.inverse() * dense(lin.b))(0, 0) + dense(lin.d)(0, 0);
    EXPECT_NEAR(g, (s + 3) / (((s + 6) * s + 11) * s + 6), 1e-8) << "s = " << s;
  }
}

// The formation (480 states): every entry of A against a dense central difference of the
// right-hand side the integrator calls (Simulator::evaluate_rhs), column by column with the
// same increments; entries outside the derived pattern are exactly zero there.
TEST(Linearize, TheFormationsAMatchesDenseDifferencesWithinItsPattern) {
  const LoadedDiagram d = load_diagram(test::source_dir() + "/diagrams/paper/formation.json", {});
  const auto report = linearize_diagram(d, d.solver, {});
  const Linearization& lin = report.points[0].linearization;
  const int n = d.system.state_size();
  ASSERT_GT(n, 400);
  Simulator simulator(d.system, d.solver);
  simulator.initialize_at_start();
  const SparsityPattern pattern = jacobian_pattern(d.system);
  const Eigen::MatrixXd a = dense(lin.a);
  std::vector<double> x = lin.state, plus(n), minus(n);
  long compared = 0, outside = 0;
  for (int j = 0; j < n; ++j) {
    const double h = lin.state_increments.empty() ? 0 : lin.state_increments[j];
    const double step =
        h > 0 ? h : std::cbrt(2.220446049250313e-16) * std::max(1.0, std::fabs(x[j]));
    x[j] = lin.state[j] + step;
    ASSERT_EQ(simulator.evaluate_rhs(0.0, x.data(), plus.data()), 0);
    x[j] = lin.state[j] - step;
    ASSERT_EQ(simulator.evaluate_rhs(0.0, x.data(), minus.data()), 0);
    x[j] = lin.state[j];
    for (int i = 0; i < n; ++i) {
      const double want = (plus[i] - minus[i]) / (2 * step);
      if (!pattern.contains(i, j)) {
        ASSERT_EQ(want, 0.0) << "row " << i << ", column " << j << " outside the pattern";
        ASSERT_EQ(a(i, j), 0.0);
        ++outside;
        continue;
      }
      EXPECT_NEAR(a(i, j), want, 1e-6 * std::max(1.0, std::fabs(want))) << i << ", " << j;
      ++compared;
    }
  }
  EXPECT_EQ(compared, lin.pattern_nonzeros);
  EXPECT_GT(outside, compared);  // the pattern is sparse
  EXPECT_LT(lin.column_groups, n / 2);
  // Five vessels on a tree: the spectrum splits into blocks, none of all 480 states.
  const Spectrum& s = report.points[0].spectrum;
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(static_cast<int>(s.modes.size()), n);
  EXPECT_GT(s.blocks, 5);
  EXPECT_LT(s.largest_block, n / 5 + 1);
}

// A block triangular A: the eigenvalues of its diagonal blocks, each with its own states.
TEST(Linearize, TheSpectrumOfABlockTriangularMatrixIsItsBlocks) {
  Eigen::MatrixXd a(4, 4);
  a << -1, 3, 0, 0,  //
      -3, -1, 0, 0,  //
      5, 7, -2, 0,   //
      0, 0, 1, -4;
  const Spectrum s = spectrum(SparseMatrix(a.sparseView()));
  EXPECT_EQ(s.blocks, 3);
  EXPECT_EQ(s.largest_block, 2);
  ASSERT_EQ(s.modes.size(), 4u);
  EXPECT_NEAR(s.modes[0].value.real(), -1, 1e-12);
  EXPECT_NEAR(s.modes[0].value.imag(), 3, 1e-12);
  EXPECT_NEAR(s.modes[1].value.imag(), -3, 1e-12);
  EXPECT_NEAR(s.modes[2].value.real(), -2, 1e-12);
  EXPECT_EQ(s.modes[2].states[0].state, 2);
  EXPECT_EQ(s.modes[2].states[0].factor, 1.0);
  EXPECT_NEAR(s.modes[3].value.real(), -4, 1e-12);
  EXPECT_EQ(s.modes[3].states[0].state, 3);
  EXPECT_NEAR(s.modes[0].states[0].factor, 0.5, 1e-12);  // the rotation shares x0, x1 evenly
  const Spectrum capped = spectrum(SparseMatrix(a.sparseView()), 1);
  EXPECT_EQ(capped.skipped_states, 2);
  EXPECT_EQ(capped.modes.size(), 2u);
  EXPECT_FALSE(capped.complete());
}

std::string message_of(const std::string& text, LinearizeRequest request) {
  try {
    linearize_text(text, request);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kTwoBlocks = R"({
  "blocks": [
    {"name": "c", "type": "Constant", "params": {"value": 2}},
    {"name": "unread", "type": "Constant", "params": {"value": 1}},
    {"name": "i", "type": "Integrator", "params": {}}],
  "connections": [{"from": "c.y", "to": "i.u"}],
  "log": {"x": "i.y", "k": "unread.y"}, "solver": {"t_final": 1}})";

TEST(Linearize, BadReferencesAndTimesAreRefusedByName) {
  LinearizeRequest r;
  r.inputs = {"nope.y"};
  EXPECT_NE(message_of(kTwoBlocks, r).find("--inputs nope.y: signal 'nope.y': no block 'nope'"),
            std::string::npos)
      << message_of(kTwoBlocks, r);
  r.inputs = {"unread.y"};
  EXPECT_NE(message_of(kTwoBlocks, r).find("--inputs unread.y: no block input reads this signal"),
            std::string::npos);
  r.inputs = {};
  r.outputs = {"i.nope"};
  EXPECT_NE(message_of(kTwoBlocks, r)
                .find("--outputs i.nope: signal 'i.nope': block 'i' has no "
                      "output 'nope'"),
            std::string::npos)
      << message_of(kTwoBlocks, r);
  r.outputs = {};
  r.times = {-1};
  EXPECT_NE(message_of(kTwoBlocks, r).find("--at -1: expected a time from the start time 0 on"),
            std::string::npos);
  r.times = {std::nan("")};
  EXPECT_NE(message_of(kTwoBlocks, r).find("--at nan"), std::string::npos);
  // A pure integrator of a constant: A = 0, B = 1 at the Constant's signal.
  r.times = {0.5};
  r.inputs = {"c.y"};
  r.outputs = {"i.y"};
  const auto report = linearize_text(kTwoBlocks, r);
  const Linearization& lin = report.points[0].linearization;
  EXPECT_EQ(lin.a.nonZeros(), 0);
  EXPECT_NEAR(dense(lin.b)(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(dense(lin.c)(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(lin.state[0], 1.0, 1e-9);  // 2 * 0.5
  EXPECT_EQ(report.points[0].spectrum.modes[0].value, std::complex<double>(0.0, 0.0));
}

// The tank of tank_stop.json stops at t = 2 ln 5 (a Stop block): a point after it is refused,
// naming the file and where the run ended; so is a request of more than 1000 points.
TEST(Linearize, ARunThatEndsBeforeThePointAndTooManyPointsAreRefused) {
  const std::string file = test::source_dir() + "/diagrams/examples/tank_stop.json";
  const LoadedDiagram d = load_diagram(file, {});
  LinearizeRequest r;
  r.times = {1000};
  try {
    linearize_diagram(d, d.solver, r);
    ADD_FAILURE() << "no error";
  } catch (const DiagramError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file + ": the run to the operating point t = 1000 ended at t = 3.21887582"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("stopped by block 'stop'"), std::string::npos) << m;
  }
  r.times = {3.0};  // before the stop: linearized
  const auto report = linearize_diagram(d, d.solver, r);
  EXPECT_NEAR(dense(report.points[0].linearization.a)(0, 0), -0.5, 1e-8);  // h' = q - h / 2
  r.times.assign(1001, 1.0);
  EXPECT_THROW(
      {
        try {
          linearize_diagram(d, d.solver, r);
        } catch (const DiagramError& e) {
          EXPECT_NE(std::string(e.what()).find("--at 1001 times: at most 1000 operating points"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      DiagramError);
}

// A diagram without continuous states: empty matrices and spectrum, no error.
TEST(Linearize, ADiagramWithoutStatesGivesEmptyMatrices) {
  const std::string text = R"({
    "blocks": [{"name": "c", "type": "Constant", "params": {"value": 1}},
               {"name": "g", "type": "Gain", "params": {"gain": 3}}],
    "connections": [{"from": "c.y", "to": "g.u"}], "log": {"y": "g.y"}})";
  LinearizeRequest r;
  r.inputs = {"c.y"};
  r.outputs = {"g.y"};
  const auto report = linearize_text(text, r);
  const Linearization& lin = report.points[0].linearization;
  EXPECT_EQ(lin.a.rows(), 0);
  EXPECT_EQ(lin.b.rows(), 0);
  EXPECT_NEAR(dense(lin.d)(0, 0), 3.0, 1e-9);  // y = 3 u
  EXPECT_TRUE(report.points[0].spectrum.modes.empty());
}

TEST(Linearize, ANonFiniteRightHandSideAtThePointIsASolverError) {
  const std::string text = R"json({
    "blocks": [
      {"name": "zero", "type": "Constant", "params": {"value": 0}},
      {"name": "i", "type": "Integrator", "params": {"initial_condition": -1}},
      {"name": "root", "type": "Fcn", "params": {"expression": "sqrt(u)"}},
      {"name": "j", "type": "Integrator", "params": {}}],
    "connections": [{"from": "zero.y", "to": "i.u"}, {"from": "i.y", "to": "root.u1"}, {"from": "root.y", "to": "j.u"}],
    "log": {"x": "j.y"}, "solver": {"t_final": 1}})json";
  EXPECT_NE(message_of(text, {}).find("the right-hand side is not finite at the operating point"),
            std::string::npos)
      << message_of(text, {});
}

}  // namespace
}  // namespace flotilla::linearize_test

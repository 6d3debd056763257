// The math blocks of the standard library: Product's ops, MathFunction, Trigonometry,
// DotProduct, MatrixMultiply, Bias and Terminator, each function against std:: computed
// here, their parameter errors, and diagrams of them run by the Simulator with CVODE.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "blocks/generic/math_function.hpp"
#include "blocks/generic/product.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/diagram_run_util.hpp"

namespace flotilla::math_functions_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kInf = std::numeric_limits<double>::infinity();

// --- Product with ops --------------------------------------------------------------------

TEST(ProductOps, DividesWhereOpsHasASlash) {
  auto block = make_block("Product", {{"ops", "*/"}, {"width", 3}});
  ASSERT_EQ(block->input_ports().size(), 2u);
  EXPECT_EQ(block->input_ports()[1].name, "u2");
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  const Eigen::VectorXd a = vec({1.0, -6.0, 0.3}), b = vec({4.0, 0.7, -0.1});
  h.set_input(0, a);
  h.set_input(1, b);
  const Eigen::VectorXd y = h.output(0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(y[k], a[k] / b[k]) << k;  // one rounding, as u1 / u2

  auto three = make_block("Product", {{"ops", "**/"}});
  BlockHarness h3(*three);
  h3.set_input(0, vec({3.0}));
  h3.set_input(1, vec({5.0}));
  h3.set_input(2, vec({2.0}));
  EXPECT_EQ(h3.output(0)[0], 7.5);

  auto reciprocal = make_block("Product", {{"ops", "/"}, {"width", 2}});
  BlockHarness hr(*reciprocal);
  hr.set_input(0, vec({4.0, -0.5}));
  EXPECT_EQ(hr.output(0), vec({0.25, -2.0}));

  auto divide_first = make_block("Product", {{"ops", "/*"}});  // (1 / u1) * u2
  BlockHarness hd(*divide_first);
  hd.set_input(0, vec({8.0}));
  hd.set_input(1, vec({3.0}));
  EXPECT_EQ(hd.output(0)[0], (1.0 / 8.0) * 3.0);
}

// IEEE 754: x / 0 = +-inf, 0 / 0 = NaN (Simulink's double Product does the same).
TEST(ProductOps, DivisionByZeroIsIeee) {
  auto block = make_block("Product", {{"ops", "*/"}, {"width", 3}});
  BlockHarness h(*block);
  h.set_input(0, vec({1.0, -1.0, 0.0}));
  h.set_input(1, vec({0.0, 0.0, 0.0}));
  const Eigen::VectorXd y = h.output(0);
  EXPECT_EQ(y[0], kInf);
  EXPECT_EQ(y[1], -kInf);
  EXPECT_TRUE(std::isnan(y[2]));
}

// The product through `inputs` is the one it always was; the same through "***" too.
TEST(ProductOps, InputsAndAllStarsAgreeBitForBit) {
  auto by_count = make_block("Product", {{"inputs", 3}, {"width", 2}});
  auto by_ops = make_block("Product", {{"ops", "***"}, {"width", 2}});
  auto both = make_block("Product", {{"ops", "***"}, {"inputs", 3}, {"width", 2}});
  const std::vector<Eigen::VectorXd> u = {vec({0.1, 1e300}), vec({0.7, 1e10}), vec({0.3, -3.3})};
  for (auto* block : {by_count.get(), by_ops.get(), both.get()}) {
    BlockHarness h(*block);
    for (int i = 0; i < 3; ++i) h.set_input(i, u[static_cast<std::size_t>(i)]);
    const Eigen::VectorXd y = h.output(0);
    EXPECT_EQ(y[0], (0.1 * 0.7) * 0.3);
    EXPECT_EQ(y[1], (1e300 * 1e10) * -3.3);  // -inf: the same overflow, in the same order
  }
}

TEST(ProductOps, Errors) {
  EXPECT_DIAGRAM_ERROR(make_block("Product", {{"ops", ""}}),
                       "test.json: /blocks/0/params/ops: ops must have one '*' or '/' per input");
  EXPECT_DIAGRAM_ERROR(make_block("Product", {{"ops", "*+"}}),
                       "/params/ops: ops must contain only '*' and '/'");
  EXPECT_DIAGRAM_ERROR(make_block("Product", {{"ops", "x"}}), "got \"x\"");
  EXPECT_DIAGRAM_ERROR(make_block("Product", {{"ops", "*/"}, {"inputs", 3}}),
                       "/params/ops: has 2 inputs but inputs is 3; give ops alone");
  EXPECT_DIAGRAM_ERROR(make_block("Product", {{"ops", 2}}), "/params/ops: expected a string");
  EXPECT_DIAGRAM_ERROR(make_block("Product", {{"ops", std::string(1025, '*')}}),
                       "/params/ops: expected at most 1024 inputs, got 1025");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Product", Json({{"ops", "*/"}}));
}

// --- MathFunction and Trigonometry ------------------------------------------------------

// y of a one-element block of `type` computing `function` at u = a (or u1 = a, u2 = b).
double evaluate(const std::string& type, const std::string& function, double a, double b) {
  auto block = make_block(type, {{"function", function}});
  BlockHarness h(*block);
  h.set_input(0, vec({a}));
  if (block->input_ports().size() == 2) h.set_input(1, vec({b}));
  return h.output(0)[0];
}

double math(const std::string& f, double a, double b = 0.0) {
  return evaluate("MathFunction", f, a, b);
}

double trig(const std::string& f, double a, double b = 0.0) {
  return evaluate("Trigonometry", f, a, b);
}

TEST(MathFunction, EachFunctionAgainstTheStandardLibrary) {
  for (double u : {0.3, 1.0, 2.5, 17.0, 1e-8}) {
    SCOPED_TRACE(u);
    EXPECT_EQ(math("exp", u), std::exp(u));
    EXPECT_EQ(math("exp", -u), std::exp(-u));
    EXPECT_EQ(math("log", u), std::log(u));
    EXPECT_EQ(math("log10", u), std::log10(u));
    EXPECT_EQ(math("sqrt", u), std::sqrt(u));
    EXPECT_EQ(math("square", -u), u * u);
    EXPECT_EQ(math("reciprocal", u), 1.0 / u);
    EXPECT_EQ(math("pow", u, 1.7), std::pow(u, 1.7));
    EXPECT_EQ(math("pow", -u, 3.0), std::pow(-u, 3.0));
    EXPECT_EQ(math("hypot", u, -2.0 * u), std::hypot(u, 2.0 * u));
  }
  EXPECT_EQ(math("log10", 1000.0), 3.0);
  EXPECT_EQ(math("hypot", 3.0, 4.0), 5.0);
  EXPECT_EQ(math("hypot", 1e200, 1e200), std::hypot(1e200, 1e200));  // no overflow
  // Outside the domains: IEEE's values, no error.
  EXPECT_EQ(math("log", 0.0), -kInf);
  EXPECT_TRUE(std::isnan(math("log", -1.0)));
  EXPECT_TRUE(std::isnan(math("sqrt", -1.0)));
  EXPECT_EQ(math("reciprocal", 0.0), kInf);
  EXPECT_EQ(math("reciprocal", -0.0), -kInf);
  EXPECT_TRUE(std::isnan(math("pow", -8.0, 1.0 / 3.0)));
}

// mod takes the divisor's sign and mod(x, 0) = x; rem the dividend's and rem(x, 0) = NaN
// (MATLAB's and Simulink's conventions): mod(x, y) = x - floor(x / y) y, rem = x - fix(x / y) y.
TEST(MathFunction, ModAndRemSignConventions) {
  EXPECT_EQ(math("mod", 5.0, 3.0), 2.0);
  EXPECT_EQ(math("mod", -5.0, 3.0), 1.0);
  EXPECT_EQ(math("mod", 5.0, -3.0), -1.0);
  EXPECT_EQ(math("mod", -5.0, -3.0), -2.0);
  EXPECT_EQ(math("mod", 6.0, 3.0), 0.0);
  EXPECT_EQ(math("mod", 2.5, 0.0), 2.5);
  EXPECT_EQ(math("mod", -2.5, 0.0), -2.5);
  EXPECT_EQ(math("rem", 5.0, 3.0), 2.0);
  EXPECT_EQ(math("rem", -5.0, 3.0), -2.0);
  EXPECT_EQ(math("rem", 5.0, -3.0), 2.0);
  EXPECT_EQ(math("rem", -5.0, -3.0), -2.0);
  EXPECT_TRUE(std::isnan(math("rem", 2.5, 0.0)));
  // Non-integers against the definitions (exact here: the quotients are far from integers).
  for (double x : {7.3, -7.3, 0.45, -123.456})
    for (double y : {2.1, -2.1, 0.25, -10.0}) {
      SCOPED_TRACE(std::to_string(x) + " " + std::to_string(y));
      EXPECT_NEAR(math("mod", x, y), x - std::floor(x / y) * y, 1e-12);
      EXPECT_NEAR(math("rem", x, y), x - std::trunc(x / y) * y, 1e-12);
      EXPECT_TRUE(math("mod", x, y) == 0.0 || (math("mod", x, y) > 0.0) == (y > 0.0));
      EXPECT_TRUE(math("rem", x, y) == 0.0 || (math("rem", x, y) > 0.0) == (x > 0.0));
    }
  EXPECT_EQ(blocks::simulink_mod(-1.0, 2.0), 1.0);
  EXPECT_EQ(blocks::simulink_rem(-1.0, 2.0), -1.0);
}

TEST(Trigonometry, EachFunctionAgainstTheStandardLibrary) {
  for (double u : {-0.9, -0.3, 0.0, 0.2, 0.75}) {
    SCOPED_TRACE(u);
    EXPECT_EQ(trig("sin", u), std::sin(u));
    EXPECT_EQ(trig("cos", u), std::cos(u));
    EXPECT_EQ(trig("tan", u), std::tan(u));
    EXPECT_EQ(trig("asin", u), std::asin(u));
    EXPECT_EQ(trig("acos", u), std::acos(u));
    EXPECT_EQ(trig("atan", 10.0 * u), std::atan(10.0 * u));
    EXPECT_EQ(trig("sinh", 3.0 * u), std::sinh(3.0 * u));
    EXPECT_EQ(trig("cosh", 3.0 * u), std::cosh(3.0 * u));
    EXPECT_EQ(trig("tanh", 3.0 * u), std::tanh(3.0 * u));
    EXPECT_EQ(trig("asinh", 3.0 * u), std::asinh(3.0 * u));
    EXPECT_EQ(trig("acosh", 1.0 + u * u), std::acosh(1.0 + u * u));
    EXPECT_EQ(trig("atanh", u), std::atanh(u));
  }
  // atan2(u1, u2): the angle of the point (u2, u1), in all four quadrants.
  const double pi = std::numbers::pi;
  EXPECT_EQ(trig("atan2", 1.0, 1.0), pi / 4);
  EXPECT_EQ(trig("atan2", 1.0, -1.0), 3 * pi / 4);
  EXPECT_EQ(trig("atan2", -1.0, -1.0), -3 * pi / 4);
  EXPECT_EQ(trig("atan2", -1.0, 1.0), -pi / 4);
  EXPECT_EQ(trig("atan2", 0.3, -2.0), std::atan2(0.3, -2.0));
  EXPECT_TRUE(std::isnan(trig("asin", 2.0)));
  EXPECT_EQ(trig("atanh", 1.0), kInf);
}

TEST(MathFunction, PortsWidthsAndErrors) {
  auto unary = make_block("MathFunction", {{"function", "sqrt"}, {"width", 3}});
  ASSERT_EQ(unary->input_ports().size(), 1u);
  EXPECT_EQ(unary->input_ports()[0].name, "u");
  EXPECT_EQ(unary->input_ports()[0].width, 3);
  EXPECT_EQ(unary->output_ports()[0].width, 3);
  EXPECT_TRUE(testing::has_feedthrough(unary->output_ports()[0]));
  BlockHarness hu(*unary);
  hu.set_input(0, vec({4.0, 9.0, 2.0}));
  EXPECT_EQ(hu.output(0), vec({2.0, 3.0, std::sqrt(2.0)}));

  for (const char* f : {"pow", "hypot", "mod", "rem"}) {
    auto binary = make_block("MathFunction", {{"function", f}, {"width", 2}});
    ASSERT_EQ(binary->input_ports().size(), 2u) << f;
    EXPECT_EQ(binary->input_ports()[0].name, "u1");
    EXPECT_EQ(binary->input_ports()[1].name, "u2");
    EXPECT_EQ(binary->input_ports()[1].width, 2);
  }
  auto mod = make_block("MathFunction", {{"function", "mod"}, {"width", 2}});
  BlockHarness hm(*mod);
  hm.set_input(0, vec({7.0, -7.0}));
  hm.set_input(1, vec({4.0, 4.0}));
  EXPECT_EQ(hm.output(0), vec({3.0, 1.0}));

  EXPECT_EQ(make_block("MathFunction", Json::object())->input_ports()[0].name, "u");  // exp
  EXPECT_DIAGRAM_ERROR(make_block("MathFunction", {{"function", "cbrt"}}),
                       "/params/function: expected \"exp\", \"log\", \"log10\", \"sqrt\", "
                       "\"square\", \"pow\", \"reciprocal\", \"hypot\", \"mod\" or \"rem\", got "
                       "\"cbrt\"");
  EXPECT_DIAGRAM_ERROR(make_block("MathFunction", {{"function", "sin"}}), "got \"sin\"");
  EXPECT_DIAGRAM_ERROR(make_block("MathFunction", {{"function", 1}}), "expected a string");
  EXPECT_DIAGRAM_ERROR(make_block("MathFunction", {{"width", 0}}),
                       "/params/width: expected a width");
  EXPECT_DIAGRAM_ERROR(make_block("MathFunction", {{"width", 1e9}}), "is too large");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("MathFunction", Json({{"function", "exp"}}));
}

TEST(Trigonometry, PortsAndErrors) {
  auto atan2 = make_block("Trigonometry", {{"function", "atan2"}, {"width", 2}});
  ASSERT_EQ(atan2->input_ports().size(), 2u);
  EXPECT_EQ(atan2->input_ports()[0].name, "u1");
  EXPECT_EQ(atan2->output_ports()[0].width, 2);
  auto sine = make_block("Trigonometry", Json::object());  // sin
  ASSERT_EQ(sine->input_ports().size(), 1u);
  BlockHarness h(*sine);
  h.set_input(0, vec({0.5}));
  EXPECT_EQ(h.output(0)[0], std::sin(0.5));
  EXPECT_DIAGRAM_ERROR(make_block("Trigonometry", {{"function", "sec"}}),
                       "/params/function: expected \"sin\", \"cos\", \"tan\", \"asin\", \"acos\", "
                       "\"atan\", \"atan2\", \"sinh\", \"cosh\", \"tanh\", \"asinh\", \"acosh\" "
                       "or \"atanh\", got \"sec\"");
  EXPECT_DIAGRAM_ERROR(make_block("Trigonometry", {{"function", "exp"}}), "got \"exp\"");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Trigonometry", Json({{"function", "cos"}}));
}

// --- DotProduct, MatrixMultiply, Bias, Terminator ---------------------------------------

TEST(DotProduct, InnerProduct) {
  auto block = make_block("DotProduct", {{"width", 3}});
  EXPECT_EQ(block->input_ports()[1].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 1);
  BlockHarness h(*block);
  h.set_input(0, vec({1.0, -2.0, 0.5}));
  h.set_input(1, vec({4.0, 0.25, -6.0}));
  EXPECT_EQ(h.output(0)[0], 4.0 - 0.5 - 3.0);
  EXPECT_DIAGRAM_ERROR(make_block("DotProduct", {{"width", -1}}), "expected a width >= 1");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("DotProduct", Json::object());
}

TEST(MatrixMultiply, RowMajorProductAgainstEigen) {
  auto block = make_block("MatrixMultiply", {{"rows", 2}, {"inner", 3}, {"columns", 4}});
  EXPECT_EQ(block->input_ports()[0].width, 6);
  EXPECT_EQ(block->input_ports()[1].width, 12);
  EXPECT_EQ(block->output_ports()[0].width, 8);
  Eigen::MatrixXd a(2, 3), b(3, 4);
  a << 1, 2, 3, -1, 0.5, 4;
  b << 1, 0, 2, -1, 0.25, 3, 1, 1, -2, 1, 0, 5;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajor ar = a, br = b, yr = a * b;
  BlockHarness h(*block);
  h.set_input(0, Eigen::Map<const Eigen::VectorXd>(ar.data(), 6));
  h.set_input(1, Eigen::Map<const Eigen::VectorXd>(br.data(), 12));
  testing::expect_near(h.output(0), Eigen::Map<const Eigen::VectorXd>(yr.data(), 8), 1e-14);
  EXPECT_EQ(h.output(0)[1], 1 * 0 + 2 * 3 + 3 * 1);  // Y(0, 1)

  auto matvec = make_block("MatrixMultiply", {{"rows", 2}, {"inner", 2}});  // columns 1
  BlockHarness hv(*matvec);
  hv.set_input(0, vec({0.0, 1.0, -4.0, -0.4}));
  hv.set_input(1, vec({2.0, 3.0}));
  EXPECT_EQ(hv.output(0), vec({3.0, -8.0 - 1.2}));

  EXPECT_DIAGRAM_ERROR(make_block("MatrixMultiply", {{"rows", 2}}), "missing parameter 'inner'");
  EXPECT_DIAGRAM_ERROR(make_block("MatrixMultiply", {{"rows", 0}, {"inner", 2}}),
                       "/params/rows: expected a width >= 1");
  EXPECT_DIAGRAM_ERROR(make_block("MatrixMultiply", {{"rows", 10000}, {"inner", 10000}}),
                       "/params/inner: u1 (rows x inner) has 100000000 elements, more than a "
                       "port may (10000000)");
  EXPECT_DIAGRAM_ERROR(
      make_block("MatrixMultiply", {{"rows", 1}, {"inner", 5000}, {"columns", 5000}}),
      "/params/columns: u2 (inner x columns) has 25000000 elements");
  EXPECT_DIAGRAM_ERROR(
      make_block("MatrixMultiply", {{"rows", 5000}, {"inner", 1}, {"columns", 5000}}),
      "/params/columns: y (rows x columns) has 25000000 elements");
  EXPECT_DIAGRAM_ERROR(make_block("MatrixMultiply", {{"rows", 2}, {"inner", 1.5}}),
                       "/params/inner: expected an integer");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("MatrixMultiply", Json({{"rows", 1}, {"inner", 1}}));
}

TEST(Bias, AddsTheBiasWithBroadcasting) {
  auto vector_bias = make_block("Bias", {{"bias", {1.0, -2.0, 0.5}}});
  EXPECT_EQ(vector_bias->input_ports()[0].width, 3);
  BlockHarness h(*vector_bias);
  h.set_input(0, vec({0.25, 0.25, 0.25}));
  EXPECT_EQ(h.output(0), vec({1.25, -1.75, 0.75}));

  auto scalar_bias = make_block("Bias", {{"bias", 3.0}, {"width", 2}});
  BlockHarness hs(*scalar_bias);
  hs.set_input(0, vec({1.0, -1.0}));
  EXPECT_EQ(hs.output(0), vec({4.0, 2.0}));

  auto zero = make_block("Bias", Json::object());
  EXPECT_EQ(zero->input_ports()[0].width, 1);
  BlockHarness hz(*zero);
  hz.set_input(0, vec({-7.5}));
  EXPECT_EQ(hz.output(0)[0], -7.5);

  EXPECT_DIAGRAM_ERROR(make_block("Bias", {{"bias", {1.0, 2.0}}, {"width", 3}}),
                       "/params/bias: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("Bias", {{"bias", Json::array()}}),
                       "/params/bias: expected a non-empty array of numbers");
  EXPECT_DIAGRAM_ERROR(make_block("Bias", {{"bias", "1"}}), "/params/bias: expected");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Bias", Json({{"bias", 1.0}}));
}

TEST(Terminator, OneInputNoOutputs) {
  auto block = make_block("Terminator", {{"width", 4}});
  ASSERT_EQ(block->input_ports().size(), 1u);
  EXPECT_EQ(block->input_ports()[0].name, "u");
  EXPECT_EQ(block->input_ports()[0].width, 4);
  EXPECT_TRUE(block->output_ports().empty());
  EXPECT_EQ(block->continuous_state_size(), 0);
  EXPECT_DIAGRAM_ERROR(make_block("Terminator", {{"width", 0}}), "expected a width >= 1");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Terminator", Json::object());
}

// --- Through the Simulator --------------------------------------------------------------

// At rtol 1e-11 the global errors below reach 1.1e-9 (measured): 1e-8 leaves a margin of 9.
constexpr double kTol = 1e-8;

// x1' = cos t (Trigonometry of a Clock): x1 = sin t; x2' = sin^2 + cos^2 (MathFunction square of
// x1 and of cos t): x2 = t; x3' = x1 / (cos t + 2) (Bias, Product "*/"): x3 = ln 3 - ln(cos t + 2);
// x4' = exp(-t) (MathFunction exp of a Gain): x4 = 1 - e^(-t).
TEST(MathBlocksInADiagram, IntegralsOfFunctionsAgainstTheirClosedForms) {
  DiagramBuilder b;
  b.add("clock", make_block("Clock", Json::object()));
  b.add("cos", make_block("Trigonometry", {{"function", "cos"}}));
  b.add("x1", make_block("Integrator", Json::object()));
  b.add("sq1", make_block("MathFunction", {{"function", "square"}}));
  b.add("sq2", make_block("MathFunction", {{"function", "square"}}));
  b.add("sum", make_block("Sum", {{"signs", "++"}}));
  b.add("x2", make_block("Integrator", Json::object()));
  b.add("bias", make_block("Bias", {{"bias", 2.0}}));
  b.add("ratio", make_block("Product", {{"ops", "*/"}}));
  b.add("x3", make_block("Integrator", Json::object()));
  b.add("minus", make_block("Gain", {{"gain", -1.0}}));
  b.add("exp", make_block("MathFunction", {{"function", "exp"}}));
  b.add("x4", make_block("Integrator", Json::object()));
  testing::connect_all(b, {{"clock.y", "cos.u"},
                           {"cos.y", "x1.u"},
                           {"x1.y", "sq1.u"},
                           {"cos.y", "sq2.u"},
                           {"sq1.y", "sum.u1"},
                           {"sq2.y", "sum.u2"},
                           {"sum.y", "x2.u"},
                           {"cos.y", "bias.u"},
                           {"x1.y", "ratio.u1"},
                           {"bias.y", "ratio.u2"},
                           {"ratio.y", "x3.u"},
                           {"clock.y", "minus.u"},
                           {"minus.y", "exp.u"},
                           {"exp.y", "x4.u"}});
  const testing::DiagramRun run = testing::run_tight(
      std::move(b), 6.0, {{"x1", "x1.y"}, {"x2", "x2.y"}, {"x3", "x3.y"}, {"x4", "x4.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const MemorySink& sink = run.sink;
  const auto x1 = sink.column("x1"), x2 = sink.column("x2"), x3 = sink.column("x3"),
             x4 = sink.column("x4");
  ASSERT_EQ(sink.times().size(), 121u);
  for (std::size_t k = 0; k < sink.times().size(); ++k) {
    const double t = sink.times()[k];
    EXPECT_NEAR(x1[k], std::sin(t), kTol) << t;
    EXPECT_NEAR(x2[k], t, kTol) << t;
    EXPECT_NEAR(x3[k], std::log(3.0) - std::log(std::cos(t) + 2.0), kTol) << t;
    EXPECT_NEAR(x4[k], 1.0 - std::exp(-t), kTol) << t;
  }
}

// x' = A x through MatrixMultiply (A a Constant, row-major), A = [0 1; -1 0], x(0) = [1, 0]:
// x = [cos t, -sin t]; x . x (DotProduct) stays 1; atan2(x2, x1) (Trigonometry) = -t while
// t < pi. The dot product also feeds a Terminator.
TEST(MathBlocksInADiagram, RotationThroughMatrixMultiply) {
  DiagramBuilder b;
  b.add("A", make_block("Constant", {{"value", {0.0, 1.0, -1.0, 0.0}}}));
  b.add("Ax", make_block("MatrixMultiply", {{"rows", 2}, {"inner", 2}}));
  b.add("x", make_block("Integrator", {{"width", 2}, {"initial_condition", {1.0, 0.0}}}));
  b.add("split", make_block("Demux", {{"widths", {1, 1}}}));
  b.add("angle", make_block("Trigonometry", {{"function", "atan2"}}));
  b.add("dot", make_block("DotProduct", {{"width", 2}}));
  b.add("end", make_block("Terminator", Json::object()));
  testing::connect_all(b, {{"A.y", "Ax.u1"},
                           {"x.y", "Ax.u2"},
                           {"Ax.y", "x.u"},
                           {"x.y", "split.u"},
                           {"split.y2", "angle.u1"},
                           {"split.y1", "angle.u2"},
                           {"x.y", "dot.u1"},
                           {"x.y", "dot.u2"},
                           {"dot.y", "end.u"}});
  const testing::DiagramRun run =
      testing::run_tight(std::move(b), 3.0, {{"x", "x.y"}, {"angle", "angle.y"}, {"dot", "dot.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const MemorySink& sink = run.sink;
  const auto x0 = sink.column("x[0]"), x1 = sink.column("x[1]"), angle = sink.column("angle"),
             dot = sink.column("dot");
  for (std::size_t k = 0; k < sink.times().size(); ++k) {
    const double t = sink.times()[k];
    EXPECT_NEAR(x0[k], std::cos(t), kTol) << t;
    EXPECT_NEAR(x1[k], -std::sin(t), kTol) << t;
    EXPECT_NEAR(dot[k], 1.0, kTol) << t;
    EXPECT_NEAR(angle[k], -t, kTol) << t;
  }
}

// A division by zero reaching a state: x' = 1 / (1 - t) (Product "/" of 1 - t) is inf at t = 1;
// the run fails there with the solver's report, not silently.
TEST(MathBlocksInADiagram, ADivisionByZeroFailsTheRunWhereItHappens) {
  DiagramBuilder b;
  b.add("clock", make_block("Clock", Json::object()));
  b.add("one_minus", make_block("Bias", {{"bias", 1.0}}));
  b.add("neg", make_block("Gain", {{"gain", -1.0}}));
  b.add("inv", make_block("Product", {{"ops", "/"}}));
  b.add("x", make_block("Integrator", Json::object()));
  testing::connect_all(b, {{"clock.y", "neg.u"},
                           {"neg.y", "one_minus.u"},
                           {"one_minus.y", "inv.u1"},
                           {"inv.y", "x.u"}});
  const testing::DiagramRun run = testing::run_tight(std::move(b), 2.0, {{"x", "x.y"}});
  const RunResult& r = run.result;
  EXPECT_EQ(r.status, RunResult::Status::kFailed) << r.message;
  EXPECT_LT(r.end_time, 1.0 + 1e-6);
  EXPECT_GT(r.end_time, 0.99);
}

}  // namespace
}  // namespace flotilla::math_functions_test

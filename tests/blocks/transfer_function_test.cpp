// TransferFunction, ZeroPole and Derivative (continuous linear blocks) against closed forms:
// the realization's C (sI - A)^-1 B + D against num / den at complex s, the step response of
// a second-order system and its steady-state response to a sine against |G(jw)| and
// arg G(jw) in runs of the Simulator (bdf, rtol 1e-10), the feedthrough, ZeroPole against
// the expanded polynomials, the filtered derivative of a ramp and a sine, and the
// parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "blocks/generic/derivative.hpp"
#include "blocks/generic/linear_realization.hpp"
#include "blocks/generic/transfer_function.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/linear_test_util.hpp"

namespace flotilla::transfer_function_test {
namespace {

using blocks::TransferFunction;
using blocks::detail::rational_value;
using blocks::detail::realize;
using testing::make_block;
using testing::vec;

const TransferFunction& as_tf(const Block& b) {
  return dynamic_cast<const TransferFunction&>(b);
}

// The realization against num / den at points of the complex plane, relative 1e-12.
void expect_realizes(const Eigen::VectorXd& num, const Eigen::VectorXd& den) {
  const auto r = realize(num, den);
  EXPECT_EQ(r.order(), den.size() - 1);
  for (std::complex<double> s :
       {std::complex<double>(0.3, 0.0), {0.0, 1.0}, {-0.7, 2.5}, {4.0, -3.0}, {0.0, 10.0}}) {
    const std::complex<double> expected = rational_value(num, den, s);
    const std::complex<double> actual = r.evaluate(s);
    EXPECT_LE(std::abs(actual - expected), 1e-12 * std::abs(expected)) << "s = " << s;
  }
}

TEST(TransferFunction, RealizationEqualsNumOverDen) {
  expect_realizes(vec({1.0}), vec({1.0, 2.0}));
  expect_realizes(vec({4.0}), vec({1.0, 1.2, 4.0}));
  expect_realizes(vec({3.0, -1.0, 2.0}), vec({2.0, 1.0, 5.0, 0.5}));      // den not monic
  expect_realizes(vec({2.0, 3.0, 1.0, 7.0}), vec({4.0, 1.0, 5.0, 0.5}));  // equal degrees
  expect_realizes(vec({0.0, 0.0, 1.0, 1.0}), vec({1.0, 3.0, 3.0, 1.0}));  // leading zeros
}

TEST(TransferFunction, CanonicalFormMatrices) {
  // (3 s + 2) / (2 s^2 + 4 s + 8) = (1.5 s + 1) / (s^2 + 2 s + 4): A = [-2 -4; 1 0].
  const auto r = realize(vec({3.0, 2.0}), vec({2.0, 4.0, 8.0}));
  Eigen::MatrixXd A(2, 2);
  A << -2.0, -4.0, 1.0, 0.0;
  EXPECT_EQ(r.A(), A);
  EXPECT_EQ(r.B(), vec({1.0, 0.0}));
  EXPECT_EQ(r.c, vec({1.5, 1.0}));
  EXPECT_EQ(r.d, 0.0);
  // Equal degrees: (s + 3) / (s + 1) = 1 + 2 / (s + 1).
  const auto e = realize(vec({1.0, 3.0}), vec({1.0, 1.0}));
  EXPECT_EQ(e.d, 1.0);
  EXPECT_EQ(e.c, vec({2.0}));
}

TEST(TransferFunction, FeedthroughOnlyWithEqualDegrees) {
  const auto strictly =
      make_block("TransferFunction", {{"numerator", {1.0}}, {"denominator", {1.0, 1.0}}});
  EXPECT_FALSE(strictly->output_ports()[0].direct_feedthrough());
  EXPECT_EQ(strictly->continuous_state_size(), 1);
  EXPECT_EQ(strictly->state_coupling(), StateCoupling::kDiagonal);
  testing::BlockHarness h(*strictly);
  h.set_input(0, testing::nan_vector(1));  // must not be read
  h.set_state(vec({2.0}));
  EXPECT_EQ(h.output(0)[0], 2.0);
  const auto leading_zero =
      make_block("TransferFunction", {{"numerator", {0.0, 1.0}}, {"denominator", {1.0, 1.0}}});
  EXPECT_FALSE(leading_zero->output_ports()[0].direct_feedthrough());
  const auto biproper =
      make_block("TransferFunction", {{"numerator", {1.0, 3.0}}, {"denominator", {1.0, 1.0}}});
  EXPECT_TRUE(biproper->output_ports()[0].direct_feedthrough());
  const auto second =
      make_block("TransferFunction", {{"numerator", {1.0}}, {"denominator", {1.0, 1.0, 1.0}}});
  EXPECT_EQ(second->state_coupling(), StateCoupling::kDense);
  // A static gain: no states, y = (num / den) u.
  const auto gain = make_block("TransferFunction", {{"numerator", 6.0}, {"denominator", 2.0}});
  EXPECT_EQ(gain->continuous_state_size(), 0);
  EXPECT_TRUE(gain->output_ports()[0].direct_feedthrough());
  testing::BlockHarness g(*gain);
  g.set_input(0, vec({1.5}));
  EXPECT_EQ(g.output(0)[0], 4.5);
}

TEST(TransferFunction, DerivativesAndInitialCondition) {
  const auto b = make_block("TransferFunction", {{"numerator", {1.5, 1.0}},
                                                 {"denominator", {1.0, 2.0, 4.0}},
                                                 {"initial_condition", {0.5, -1.0}}});
  testing::BlockHarness h(*b);
  EXPECT_EQ(h.initial_conditions().first, vec({0.5, -1.0}));
  h.set_state(vec({0.5, -1.0}));
  h.set_input(0, vec({3.0}));
  // x_dot = [u - 2 x0 - 4 x1, x0] = [3 - 1 + 4, 0.5]; y = 1.5 x0 + x1 = -0.25.
  EXPECT_EQ(h.derivatives(), vec({6.0, 0.5}));
  EXPECT_EQ(h.output(0)[0], -0.25);
}

// wn^2 / (s^2 + 2 zeta wn s + wn^2) driven by a unit step from rest:
// y = 1 - e^(-zeta wn t) (cos(wd t) + zeta / sqrt(1 - zeta^2) sin(wd t)), wd = wn sqrt(1 - zeta^2).
TEST(TransferFunction, SecondOrderStepResponseInASimulation) {
  const double wn = 2.0, zeta = 0.3, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const auto r = testing::run_diagram(
      [&](DiagramBuilder& b) {
        b.add("one", make_block("Constant", {{"value", 1.0}}));
        b.add("g",
              make_block("TransferFunction", {{"numerator", {wn * wn}},
                                              {"denominator", {1.0, 2 * zeta * wn, wn * wn}}}));
        b.connect("one.y", "g.u");
      },
      {{"y", "g.y"}}, testing::tight_settings(10.0, 0.05));
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const auto y = r.column("y");
  const auto& t = r.sink.times();
  ASSERT_EQ(t.size(), 201u);
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double exact =
        1.0 - std::exp(-zeta * wn * t[k]) *
                  (std::cos(wd * t[k]) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t[k]));
    worst = std::max(worst, std::abs(y[k] - exact));
  }
  EXPECT_LT(worst, 1e-8);
}

// G(s) = (s + 3) / (s^3 + 2 s^2 + 3 s + 1) driven by sin(w t): after the transient
// (slowest pole -0.43: e^(-0.43 * 60) ~ 6e-12) y = |G(jw)| sin(w t + arg G(jw)).
TEST(TransferFunction, SteadyStateSineResponseIsTheFrequencyResponse) {
  const Eigen::VectorXd num = vec({1.0, 3.0}), den = vec({1.0, 2.0, 3.0, 1.0});
  for (double w : {0.5, 1.7, 6.0}) {
    SCOPED_TRACE("w = " + std::to_string(w));
    const auto r = testing::run_diagram(
        [&](DiagramBuilder& b) {
          b.add("sine", make_block("Sine", {{"frequency", w}}));
          b.add("g", make_block("TransferFunction", {{"numerator", {1.0, 3.0}},
                                                     {"denominator", {1.0, 2.0, 3.0, 1.0}}}));
          b.connect("sine.y", "g.u");
        },
        {{"y", "g.y"}}, testing::tight_settings(80.0, 0.1));
    ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
    const std::complex<double> G = rational_value(num, den, {0.0, w});
    const auto y = r.column("y");
    const auto& t = r.sink.times();
    double worst = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= 60.0)
        worst = std::max(worst, std::abs(y[k] - std::abs(G) * std::sin(w * t[k] + std::arg(G))));
    EXPECT_LT(worst, 1e-8);
  }
}

TEST(TransferFunction, RejectsBadPolynomials) {
  const char* type = "TransferFunction";
  EXPECT_DIAGRAM_ERROR(
      make_block(type, {{"numerator", {1.0, 0.0, 0.0}}, {"denominator", {1.0, 1.0}}}),
      "improper transfer function: numerator has degree 2, more than "
      "denominator's 1");
  EXPECT_DIAGRAM_ERROR(make_block(type, {{"numerator", {1.0}}, {"denominator", {0.0, 1.0, 1.0}}}),
                       "denominator's leading coefficient (of s^2) must be nonzero");
  EXPECT_DIAGRAM_ERROR(make_block(type, {{"numerator", {1.0}}, {"denominator", {0.0}}}),
                       "leading coefficient (of s^0) must be nonzero");
  EXPECT_DIAGRAM_ERROR(
      make_block(type, {{"numerator", Json::array()}, {"denominator", {1.0, 1.0}}}),
      "test.json: /blocks/0/params/numerator");
  EXPECT_DIAGRAM_ERROR(make_block(type, {{"numerator", {1.0}}, {"denominator", Json::array()}}),
                       "test.json: /blocks/0/params/denominator");
  EXPECT_DIAGRAM_ERROR(make_block(type, {{"numerator", {1.0}},
                                         {"denominator", {1.0, 1.0}},
                                         {"initial_condition", {1.0, 2.0}}}),
                       "initial_condition");
  EXPECT_DIAGRAM_ERROR(
      make_block(type, {{"numerator", 1.0}, {"denominator", 2.0}, {"initial_condition", 0.0}}),
      "initial_condition: not allowed: deg denominator = 0");
  EXPECT_DIAGRAM_ERROR(make_block(type, {{"numerator", "x"}, {"denominator", {1.0}}}), "numerator");
  Json huge = Json::array();
  for (int k = 0; k < 1002; ++k) huge.push_back(1.0);
  EXPECT_DIAGRAM_ERROR(make_block(type, {{"numerator", {1.0}}, {"denominator", huge}}),
                       "denominator has degree 1001, at most 1000 allowed");
  const double nan = std::nan("");
  EXPECT_DIAGRAM_ERROR(realize(vec({1.0, nan}), vec({1.0, 1.0})),
                       "numerator[1] must be a finite number");
  EXPECT_DIAGRAM_ERROR(realize(vec({1.0}), vec({1.0, INFINITY})),
                       "denominator[1] must be a finite number");
  EXPECT_DIAGRAM_ERROR(realize(Eigen::VectorXd(), vec({1.0})),
                       "numerator must have at least one coefficient");
  EXPECT_DIAGRAM_ERROR(realize(vec({1.0}), Eigen::VectorXd()),
                       "denominator must have at least one coefficient");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("TransferFunction",
                                   Json({{"numerator", 1.0}, {"denominator", 1.0}}));
}

// 2 (s + 1)(s^2 + 4 s + 13) / (s (s + 3)(s^2 + 2 s + 5)) = 2 (s^3 + 5 s^2 + 17 s + 13) /
// (s^4 + 5 s^3 + 11 s^2 + 15 s).
TEST(ZeroPole, EqualsTheExpandedTransferFunction) {
  const auto zp =
      make_block("ZeroPole", {{"zeros", Json::array({-1.0, {-2.0, 3.0}, {-2.0, -3.0}})},
                              {"poles", Json::array({0.0, {-1.0, 2.0}, -3.0, {-1.0, -2.0}})},
                              {"gain", 2.0}});
  const auto tf = make_block("TransferFunction", {{"numerator", {2.0, 10.0, 34.0, 26.0}},
                                                  {"denominator", {1.0, 5.0, 11.0, 15.0, 0.0}}});
  const auto& a = as_tf(*zp).realization();
  const auto& b = as_tf(*tf).realization();
  testing::expect_near(a.a, b.a, 1e-13);
  testing::expect_near(a.c, b.c, 1e-13);
  EXPECT_EQ(a.d, b.d);
  EXPECT_FALSE(zp->output_ports()[0].direct_feedthrough());
  // As many zeros as poles: feedthrough K; no poles: a static gain.
  const auto biproper =
      make_block("ZeroPole", {{"zeros", {-2.0}}, {"poles", {-1.0}}, {"gain", 3.0}});
  EXPECT_TRUE(biproper->output_ports()[0].direct_feedthrough());
  EXPECT_EQ(as_tf(*biproper).realization().d, 3.0);
  const auto gain = make_block("ZeroPole", {{"poles", Json::array()}, {"gain", 4.0}});
  EXPECT_EQ(gain->continuous_state_size(), 0);
}

TEST(ZeroPole, RejectsBadRoots) {
  EXPECT_DIAGRAM_ERROR(make_block("ZeroPole", {{"poles", Json::array({{-1.0, 2.0}, -3.0})}}),
                       "poles[0] = -1 + 2i has no complex conjugate in poles");
  EXPECT_DIAGRAM_ERROR(make_block("ZeroPole", {{"zeros", {-1.0, -2.0}}, {"poles", {-1.0}}}),
                       "/zeros: improper: 2 zeros, more than the 1 poles");
  EXPECT_DIAGRAM_ERROR(make_block("ZeroPole", {{"poles", Json::array({{-1.0, 2.0, 3.0}})}}),
                       "/poles/0: expected a number or [re, im]");
  EXPECT_DIAGRAM_ERROR(make_block("ZeroPole", {{"poles", -1.0}}),
                       "/poles: expected an array of numbers and [re, im] pairs");
  EXPECT_DIAGRAM_ERROR(make_block("ZeroPole", {{"zeros", Json::array()}}),
                       "missing parameter 'poles'");
}

// y = s / (T s + 1) u: of the ramp u = a t, y = a (1 - e^(-t/T)); of u = sin(w t) (u(0) = 0,
// so x(0) = 0), y = |H| (sin(w t + phi) - sin(phi) e^(-t/T)), |H| = w / sqrt(1 + T^2 w^2),
// phi = pi/2 - atan(T w).
TEST(Derivative, OfARampAndASineInASimulation) {
  const double T = 0.05, a = 3.0, w = 4.0;
  const auto r = testing::run_diagram(
      [&](DiagramBuilder& b) {
        b.add("ramp", make_block("Ramp", {{"slope", a}}));
        b.add("sine", make_block("Sine", {{"frequency", w}}));
        b.add("d_ramp", make_block("Derivative", {{"time_constant", T}}));
        b.add("d_sine", make_block("Derivative", {{"time_constant", T}}));
        b.connect("ramp.y", "d_ramp.u");
        b.connect("sine.y", "d_sine.u");
      },
      {{"ramp", "d_ramp.y"}, {"sine", "d_sine.y"}}, testing::tight_settings(3.0, 0.01));
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const double gain = w / std::sqrt(1.0 + T * T * w * w);
  const double phi = std::acos(-1.0) / 2.0 - std::atan(T * w);
  const auto ramp = r.column("ramp");
  const auto sine = r.column("sine");
  const auto& t = r.sink.times();
  double worst_ramp = 0.0, worst_sine = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    worst_ramp = std::max(worst_ramp, std::abs(ramp[k] - a * (1.0 - std::exp(-t[k] / T))));
    const double exact = gain * (std::sin(w * t[k] + phi) - std::sin(phi) * std::exp(-t[k] / T));
    worst_sine = std::max(worst_sine, std::abs(sine[k] - exact));
  }
  EXPECT_EQ(ramp[0], 0.0);
  EXPECT_LT(worst_ramp, 1e-8);
  EXPECT_LT(worst_sine, 1e-7);  // y = (u - x) / T: x's error times 1 / T = 20
}

TEST(Derivative, StartsAtItsInitialOutputWhateverTheInput) {
  const auto b =
      make_block("Derivative", {{"time_constant", 0.5}, {"initial_condition", {1.0, -2.0}}});
  EXPECT_TRUE(b->output_ports()[0].direct_feedthrough());
  EXPECT_TRUE(b->initial_state_from_inputs());
  EXPECT_EQ(b->state_coupling(), StateCoupling::kDiagonal);
  testing::BlockHarness h(*b);
  h.set_input(0, vec({7.0, 3.0}));
  const Eigen::VectorXd x0 = h.initial_conditions().first;
  EXPECT_EQ(x0, vec({6.5, 4.0}));  // u(0) - T y(0)
  h.set_state(x0);
  EXPECT_EQ(h.output(0), vec({1.0, -2.0}));
  EXPECT_EQ(h.derivatives(), vec({1.0, -2.0}));
  const auto zero = make_block("Derivative", {{"time_constant", 0.5}});
  testing::BlockHarness z(*zero);
  z.set_input(0, vec({7.0}));
  z.set_state(z.initial_conditions().first);
  EXPECT_EQ(z.output(0)[0], 0.0);
}

TEST(Derivative, RejectsBadTimeConstants) {
  for (double T : {0.0, -1.0})
    EXPECT_DIAGRAM_ERROR(make_block("Derivative", {{"time_constant", T}}),
                         "time_constant must be a positive number");
  EXPECT_DIAGRAM_ERROR(make_block("Derivative", Json::object()),
                       "missing parameter 'time_constant'");
  EXPECT_DIAGRAM_ERROR(
      make_block("Derivative",
                 {{"time_constant", 1.0}, {"width", 2}, {"initial_condition", {1.0, 2.0, 3.0}}}),
      "initial_condition");
}

}  // namespace
}  // namespace flotilla::transfer_function_test

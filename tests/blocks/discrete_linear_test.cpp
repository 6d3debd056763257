// DiscreteTransferFunction and DiscreteFilter (the transposed direct form II they share):
// impulse, step and frequency responses against closed forms, a second-order filter against
// its recurrence computed here, the two conventions (descending powers of z against
// ascending powers of z^-1), initial states and the parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "blocks/generic/discrete_filter.hpp"
#include "blocks/generic/discrete_transfer_function.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/discrete_run.hpp"

namespace flotilla::discrete_linear_test {
namespace {

using testing::impulse;
using testing::make_block;
using testing::run_scalar;
using testing::unit_step;
using testing::vec;

const SampleTime kT{0.1, 0.0};

// A deterministic, irregular input.
std::vector<double> wiggle(int n) {
  std::vector<double> u;
  for (int k = 0; k < n; ++k) u.push_back(std::sin(0.7 * k) + 0.3 * std::cos(2.3 * k * k));
  return u;
}

TEST(DiscreteFilter, FirstOrderImpulseResponseIsAPowerOfThePole) {
  const double a = 0.8;
  // 1 / (1 - a z^-1): h(k) = a^k.
  const blocks::DiscreteFilter f(vec({1.0}), vec({1.0, -a}), kT);
  EXPECT_EQ(f.order(), 1);
  EXPECT_TRUE(testing::has_feedthrough(f.output_ports()[0]));
  const std::vector<double> h = run_scalar(f, impulse(30));
  for (int k = 0; k < 30; ++k) EXPECT_NEAR(h[k], std::pow(a, k), 1e-14) << "k = " << k;
}

TEST(DiscreteTransferFunction, DescendingPowersOfZ) {
  const double a = 0.8;
  // The same lists read in z: 1 / (z - a) = z^-1 / (1 - a z^-1), one sample later:
  // h(0) = 0, h(k) = a^(k-1), and no feedthrough.
  const blocks::DiscreteTransferFunction delayed(vec({1.0}), vec({1.0, -a}), kT);
  EXPECT_FALSE(testing::has_feedthrough(delayed.output_ports()[0]));
  const std::vector<double> h = run_scalar(delayed, impulse(30));
  EXPECT_EQ(h[0], 0.0);
  for (int k = 1; k < 30; ++k) EXPECT_NEAR(h[k], std::pow(a, k - 1), 1e-14) << "k = " << k;
  // z / (z - a), lists of equal length: the same as the DiscreteFilter [1, 0] / [1, -a].
  const blocks::DiscreteTransferFunction same(vec({1.0, 0.0}), vec({1.0, -a}), kT);
  const blocks::DiscreteFilter filter(vec({1.0, 0.0}), vec({1.0, -a}), kT);
  EXPECT_TRUE(testing::has_feedthrough(same.output_ports()[0]));
  EXPECT_EQ(run_scalar(same, wiggle(40)), run_scalar(filter, wiggle(40)));
  // Leading zeros of the numerator do not count: [0, 0, 1] / [1, -a] is 1 / (z - a).
  const blocks::DiscreteTransferFunction zeros(vec({0.0, 0.0, 1.0}), vec({1.0, -a}), kT);
  EXPECT_EQ(run_scalar(zeros, wiggle(40)), run_scalar(delayed, wiggle(40)));
}

TEST(DiscreteTransferFunction, StepResponseOfAFirstOrderLag) {
  // 0.5 / (z - 0.5): unit DC gain, y(k) = 1 - 0.5^k.
  const blocks::DiscreteTransferFunction g(vec({0.5}), vec({1.0, -0.5}), kT);
  const std::vector<double> y = run_scalar(g, unit_step(40));
  for (int k = 0; k < 40; ++k) EXPECT_NEAR(y[k], 1.0 - std::pow(0.5, k), 1e-15) << "k = " << k;
  // A second-order delay chain 1 / z^2 shifts by two samples exactly.
  const blocks::DiscreteTransferFunction z2(vec({1.0}), vec({1.0, 0.0, 0.0}), kT);
  EXPECT_EQ(z2.order(), 2);
  const std::vector<double> u = wiggle(20);
  const std::vector<double> y2 = run_scalar(z2, u);
  EXPECT_EQ(y2[0], 0.0);
  EXPECT_EQ(y2[1], 0.0);
  for (int k = 2; k < 20; ++k) EXPECT_EQ(y2[k], u[k - 2]);
}

// b and a in powers of z^-1, the recurrence a0 y(k) = sum b_i u(k-i) - sum_{i>0} a_i y(k-i).
std::vector<double> recurrence(const std::vector<double>& b, const std::vector<double>& a,
                               const std::vector<double>& u) {
  std::vector<double> y(u.size(), 0.0);
  for (std::size_t k = 0; k < u.size(); ++k) {
    double acc = 0.0;
    for (std::size_t i = 0; i < b.size() && i <= k; ++i) acc += b[i] * u[k - i];
    for (std::size_t i = 1; i < a.size() && i <= k; ++i) acc -= a[i] * y[k - i];
    y[k] = acc / a[0];
  }
  return y;
}

TEST(DiscreteFilter, SecondOrderAgainstItsRecurrence) {
  const std::vector<double> b = {0.4, -0.2, 0.6}, a = {2.0, -2.2, 0.6};  // poles 0.5, 0.6
  const blocks::DiscreteFilter f(vec({0.4, -0.2, 0.6}), vec({2.0, -2.2, 0.6}), kT);
  EXPECT_EQ(f.order(), 2);
  EXPECT_DOUBLE_EQ(f.coefficients().a[0], 1.0);
  EXPECT_DOUBLE_EQ(f.coefficients().b[2], 0.3);
  const std::vector<double> u = wiggle(200);
  const std::vector<double> y = run_scalar(f, u), expected = recurrence(b, a, u);
  for (std::size_t k = 0; k < u.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-13) << "k = " << k;
  // Numerator and denominator of different lengths: padded with higher powers of z^-1.
  const blocks::DiscreteFilter g(vec({1.0, 0.5, 0.25, 0.125}), vec({1.0, -0.3}), kT);
  EXPECT_EQ(g.order(), 3);
  const std::vector<double> yg = run_scalar(g, u),
                            eg = recurrence({1.0, 0.5, 0.25, 0.125}, {1.0, -0.3}, u);
  for (std::size_t k = 0; k < u.size(); ++k) EXPECT_NEAR(yg[k], eg[k], 1e-13) << "k = " << k;
}

TEST(DiscreteFilter, FirWhenTheDenominatorIsOne) {
  auto fir = make_block("DiscreteFilter", {{"numerator", {1.0, 2.0, 3.0}}, {"sample_time", 0.1}});
  const std::vector<double> u = wiggle(30), y = run_scalar(*fir, u);
  for (int k = 0; k < 30; ++k) {
    const double expected =
        u[k] + (k >= 1 ? 2.0 * u[k - 1] : 0.0) + (k >= 2 ? 3.0 * u[k - 2] : 0.0);
    EXPECT_NEAR(y[k], expected, 1e-14) << "k = " << k;
  }
}

TEST(DiscreteFilter, SinusoidalSteadyStateIsTheFrequencyResponse) {
  // H(e^jw) of the second-order filter above, against its response to sin(w k) once the
  // transient (poles 0.5, 0.6: 0.6^300 ~ 1e-67) has died out.
  const blocks::DiscreteFilter f(vec({0.4, -0.2, 0.6}), vec({2.0, -2.2, 0.6}), kT);
  for (double w : {0.05, 0.7, 2.0, 3.0}) {
    const std::complex<double> z1 = std::polar(1.0, -w);  // z^-1 on the unit circle
    const std::complex<double> H =
        (0.4 - 0.2 * z1 + 0.6 * z1 * z1) / (2.0 - 2.2 * z1 + 0.6 * z1 * z1);
    std::vector<double> u;
    for (int k = 0; k < 400; ++k) u.push_back(std::sin(w * k));
    const std::vector<double> y = run_scalar(f, u);
    for (int k = 300; k < 400; ++k)
      EXPECT_NEAR(y[k], std::abs(H) * std::sin(w * k + std::arg(H)), 1e-12)
          << "w = " << w << ", k = " << k;
  }
}

TEST(DiscreteFilter, InitialStatesAreThoseOfTheTransposedDirectForm) {
  // 1 / (1 - a z^-1) from s1 = 2 with no input: y(k) = 2 a^k (scipy.signal.lfilter's zi).
  auto f = make_block("DiscreteFilter", {{"numerator", 1.0},
                                         {"denominator", {1.0, -0.5}},
                                         {"sample_time", 0.1},
                                         {"initial_states", 2.0}});
  const std::vector<double> y = run_scalar(*f, std::vector<double>(10, 0.0));
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(y[k], 2.0 * std::pow(0.5, k), 1e-15);
  // Second order: y(0) = s1 + b0 u(0), y(1) = s2 + ... from the recurrence with the states.
  auto g = make_block("DiscreteTransferFunction", {{"numerator", {0.0, 1.0}},
                                                   {"denominator", {1.0, -1.0, 0.25}},
                                                   {"sample_time", 0.1},
                                                   {"initial_states", {1.0, -0.5}}});
  const std::vector<double> yg = run_scalar(*g, std::vector<double>(3, 0.0));
  EXPECT_EQ(yg[0], 1.0);               // s1
  EXPECT_EQ(yg[1], 1.0 * 1.0 - 0.5);   // s2 - a1 s1 = -0.5 + 1
  EXPECT_EQ(yg[2], 0.5 - 0.25 * 1.0);  // y(2) = y(1) - 0.25 y(0) (zero input)
}

TEST(DiscreteTransferFunction, Registry) {
  auto block = make_block(
      "DiscreteTransferFunction",
      {{"numerator", {2.0, 1.0}}, {"denominator", {4.0, -2.0, 1.0}}, {"sample_time", {0.2, 0.05}}});
  EXPECT_EQ(block->discrete_state_size(), 2);
  EXPECT_EQ(*block->sample_time(), (SampleTime{0.2, 0.05}));
  EXPECT_FALSE(testing::has_feedthrough(block->output_ports()[0]));
  // (2 z + 1) / (4 z^2 - 2 z + 1) = (0.5 z^-1 + 0.25 z^-2) / (1 - 0.5 z^-1 + 0.25 z^-2).
  const std::vector<double> u = wiggle(50), y = run_scalar(*block, u),
                            e = recurrence({0.0, 0.5, 0.25}, {1.0, -0.5, 0.25}, u);
  for (int k = 0; k < 50; ++k) EXPECT_NEAR(y[k], e[k], 1e-14);
  // A pure gain (order 0).
  auto gain = make_block("DiscreteTransferFunction",
                         {{"numerator", 3.0}, {"denominator", 2.0}, {"sample_time", 0.1}});
  EXPECT_EQ(gain->discrete_state_size(), 0);
  EXPECT_EQ(run_scalar(*gain, {2.0, -4.0}), (std::vector<double>{3.0, -6.0}));
  EXPECT_REJECTS_UNKNOWN_PARAMETER(
      "DiscreteTransferFunction",
      Json({{"numerator", 1.0}, {"denominator", {1.0, 0.5}}, {"sample_time", 0.1}}));
  EXPECT_REJECTS_UNKNOWN_PARAMETER("DiscreteFilter",
                                   Json({{"numerator", 1.0}, {"sample_time", 0.1}}));
}

TEST(DiscreteTransferFunction, RejectsBadCoefficients) {
  const auto tf = [](Json num, Json den) {
    return make_block("DiscreteTransferFunction",
                      {{"numerator", num}, {"denominator", den}, {"sample_time", 0.1}});
  };
  EXPECT_DIAGRAM_ERROR(tf(Json::array(), {1.0, 0.5}),
                       "test.json: /blocks/0/params/numerator: expected a non-empty array");
  EXPECT_DIAGRAM_ERROR(tf(1.0, Json::array()), "/params/denominator: expected a non-empty array");
  EXPECT_DIAGRAM_ERROR(tf(1.0, {0.0, 1.0}),
                       "DiscreteTransferFunction: the leading denominator coefficient (of the "
                       "highest power of z) must be nonzero");
  EXPECT_DIAGRAM_ERROR(tf({1.0, 2.0, 3.0}, {1.0, 0.5}),
                       "improper transfer function: the numerator has degree 2 in z, above the "
                       "denominator's 1");
  EXPECT_DIAGRAM_ERROR(tf({1.0, std::numeric_limits<double>::quiet_NaN()}, {1.0, 0.5}),
                       "/params/numerator/1: expected a finite number");
  EXPECT_DIAGRAM_ERROR(tf("1 / (z - 1)", 1.0), "/params/numerator: expected");
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteTransferFunction", {{"numerator", 1.0},
                                                               {"denominator", {1.0, 0.5}},
                                                               {"sample_time", 0.1},
                                                               {"initial_states", {1.0, 2.0}}}),
                       "/params/initial_states: expected 1 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(
      make_block("DiscreteTransferFunction", {{"numerator", 1.0}, {"denominator", 1.0}}),
      "missing parameter 'sample_time'");
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteTransferFunction",
                                  {{"numerator", 1.0}, {"denominator", 1.0}, {"sample_time", 0}}),
                       "the sample period must be positive");
}

TEST(DiscreteFilter, RejectsBadCoefficients) {
  EXPECT_DIAGRAM_ERROR(
      make_block("DiscreteFilter",
                 {{"numerator", 1.0}, {"denominator", {0.0, 1.0}}, {"sample_time", 0.1}}),
      "DiscreteFilter: the leading denominator coefficient (of z^0 in powers of z^-1) must be "
      "nonzero");
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteFilter", {{"sample_time", 0.1}}),
                       "missing parameter 'numerator'");
  EXPECT_DIAGRAM_ERROR(
      make_block("DiscreteFilter",
                 {{"numerator", {1.0, 1.0, 1.0}}, {"sample_time", 0.1}, {"initial_states", {1.0}}}),
      "/params/initial_states: expected 2 numbers, got 1");
  EXPECT_DIAGRAM_ERROR(blocks::DiscreteFilter f(vec({1.0}), vec({1.0, 0.5}), kT, vec({1.0, 2.0})),
                       "initial_states must have 1 entries (the order of the filter), got 2");
}

}  // namespace
}  // namespace flotilla::discrete_linear_test

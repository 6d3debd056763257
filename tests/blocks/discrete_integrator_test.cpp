// DiscreteIntegrator: the three methods on a ramp against their sums, the gain, the
// limits (state and output), widths and the parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocks/generic/discrete_integrator.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/discrete_run.hpp"

namespace flotilla::discrete_integrator_test {
namespace {

using testing::make_block;
using testing::run_scalar;
using testing::unit_step;

Json integrator(const std::string& method, double K, double ic) {
  return {{"sample_time", 0.1},
          {"integrator_method", method},
          {"gain_value", K},
          {"initial_condition", ic}};
}

TEST(DiscreteIntegrator, ThreeMethodsOnARampAgainstTheirSums) {
  const double T = 0.1, K = 2.0, ic = 0.5;
  std::vector<double> u;  // u(k) = 1 + t_k^2, irregular enough to tell the methods apart
  for (int k = 0; k < 50; ++k) u.push_back(1.0 + (k * T) * (k * T));
  const auto fe = make_block("DiscreteIntegrator", integrator("forward_euler", K, ic));
  const auto be = make_block("DiscreteIntegrator", integrator("backward_euler", K, ic));
  const auto tr = make_block("DiscreteIntegrator", integrator("trapezoidal", K, ic));
  EXPECT_FALSE(testing::has_feedthrough(fe->output_ports()[0]));
  EXPECT_TRUE(testing::has_feedthrough(be->output_ports()[0]));
  EXPECT_TRUE(testing::has_feedthrough(tr->output_ports()[0]));
  const std::vector<double> yf = run_scalar(*fe, u), yb = run_scalar(*be, u),
                            yt = run_scalar(*tr, u);
  double before = 0.0;  // sum_{j<k} u(j)
  for (int k = 0; k < 50; ++k) {
    SCOPED_TRACE("k = " + std::to_string(k));
    EXPECT_NEAR(yf[k], ic + K * T * before, 1e-13);                 // y(k) = x(k)
    EXPECT_NEAR(yb[k], ic + K * T * (before + u[k]), 1e-13);        // x(k) + K T u(k)
    EXPECT_NEAR(yt[k], ic + K * T * (before + 0.5 * u[k]), 1e-13);  // x(k) + K T/2 u(k)
    // Trapezoidal: y(k) - y(k-1) = K T (u(k) + u(k-1)) / 2.
    if (k > 0) {
      EXPECT_NEAR(yt[k] - yt[k - 1], K * T * 0.5 * (u[k] + u[k - 1]), 1e-13);
    }
    before += u[k];
  }
  // The default method is forward Euler, the default gain 1.
  auto plain = make_block("DiscreteIntegrator", {{"sample_time", 0.25}});
  EXPECT_EQ(run_scalar(*plain, unit_step(4)), (std::vector<double>{0.0, 0.25, 0.5, 0.75}));
}

TEST(DiscreteIntegrator, LimitsHoldStateAndOutputWithoutWindup) {
  // K T = 0.2 a hit, upper limit 0.5: forward Euler 0, 0.2, 0.4, 0.5, 0.5; then u = -1
  // leaves the limit at once (the state never went past it).
  Json fe = integrator("forward_euler", 2.0, 0.0);
  fe["upper_saturation_limit"] = 0.5;
  fe["lower_saturation_limit"] = -0.1;
  const std::vector<double> u = {1, 1, 1, 1, 1, 1, -1, -1, -1, -1};
  const std::vector<double> yf = run_scalar(*make_block("DiscreteIntegrator", fe), u);
  const std::vector<double> ef = {0.0, 0.2, 0.4, 0.5, 0.5, 0.5, 0.5, 0.3, 0.1, -0.1};
  for (std::size_t k = 0; k < u.size(); ++k) EXPECT_NEAR(yf[k], ef[k], 1e-15) << "k = " << k;
  Json be = fe;
  be["integrator_method"] = "backward_euler";
  const std::vector<double> yb = run_scalar(*make_block("DiscreteIntegrator", be), u);
  const std::vector<double> eb = {0.2, 0.4, 0.5, 0.5, 0.5, 0.5, 0.3, 0.1, -0.1, -0.1};
  for (std::size_t k = 0; k < u.size(); ++k) EXPECT_NEAR(yb[k], eb[k], 1e-15) << "k = " << k;
  Json tr = fe;
  tr["integrator_method"] = "trapezoidal";
  // y = sat(x + 0.1 u), x+ = sat(y + 0.1 u): 0.1, 0.3, 0.5 (x 0.5), 0.5, ..., then
  // u = -1: y = 0.4, x = 0.3; y = 0.2, x = 0.1; y = 0.0, x = -0.1; y = -0.1 (clamped).
  const std::vector<double> yt = run_scalar(*make_block("DiscreteIntegrator", tr), u);
  const std::vector<double> et = {0.1, 0.3, 0.5, 0.5, 0.5, 0.5, 0.4, 0.2, 0.0, -0.1};
  for (std::size_t k = 0; k < u.size(); ++k) EXPECT_NEAR(yt[k], et[k], 1e-15) << "k = " << k;
  // The initial condition is clamped too.
  Json high = fe;
  high["initial_condition"] = 3.0;
  const auto clamped = make_block("DiscreteIntegrator", high);
  testing::BlockHarness h(*clamped);
  EXPECT_EQ(h.initial_conditions().second[0], 0.5);
}

TEST(DiscreteIntegrator, ElementWiseWithVectorLimits) {
  auto block = make_block("DiscreteIntegrator", {{"sample_time", 0.5},
                                                 {"initial_condition", {0.0, 1.0}},
                                                 {"upper_saturation_limit", {10.0, 1.5}}});
  EXPECT_EQ(block->input_ports()[0].width, 2);
  EXPECT_EQ(block->discrete_state_size(), 2);
  const std::vector<Eigen::VectorXd> y =
      testing::run_hits(*block, std::vector<Eigen::VectorXd>(4, Eigen::Vector2d(1.0, 1.0)));
  EXPECT_EQ(y[3], Eigen::Vector2d(1.5, 1.5));
  EXPECT_EQ(y[1], Eigen::Vector2d(0.5, 1.5));
}

TEST(DiscreteIntegrator, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteIntegrator", integrator("euler", 1.0, 0.0)),
                       "test.json: /blocks/0/params/integrator_method: expected "
                       "\"forward_euler\", \"backward_euler\" or \"trapezoidal\", got \"euler\"");
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteIntegrator", {{"sample_time", 0.1},
                                                         {"lower_saturation_limit", 1.0},
                                                         {"upper_saturation_limit", 0.0}}),
                       "lower_saturation_limit must not exceed upper_saturation_limit, got 1 > 0");
  EXPECT_DIAGRAM_ERROR(
      make_block("DiscreteIntegrator", {{"sample_time", 0.1},
                                        {"initial_condition", {1.0, 2.0}},
                                        {"upper_saturation_limit", {1.0, 2.0, 3.0}}}),
      "/params/initial_condition: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteIntegrator", {{"sample_time", 0.1}, {"width", 0}}),
                       "/params/width");
  EXPECT_DIAGRAM_ERROR(make_block("DiscreteIntegrator", {{"gain_value", 1.0}}),
                       "missing parameter 'sample_time'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("DiscreteIntegrator", Json({{"sample_time", 0.1}}));
}

}  // namespace
}  // namespace flotilla::discrete_integrator_test

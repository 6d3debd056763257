// DiscretePID: the closed loop with a discrete first-order plant against the recurrence
// of the controller written here in another form (sums and the filter's difference
// equation), the three integrator and filter methods, the ideal form, the limits with
// clamping and back-calculation anti-windup, and the parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocks/generic/discrete_pid.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/discrete_run.hpp"

namespace flotilla::discrete_pid_test {
namespace {

using testing::make_block;
using testing::run_scalar;

constexpr double kT = 0.1;

Json pid(double P, double I, double D, double N) {
  return {{"sample_time", kT}, {"P", P}, {"I", I}, {"D", D}, {"N", N}};
}

// The parallel PID with zero initial states as a difference equation in e, for methods
// with current-input shares ci (integrator) and cf (filter) of 0, 1 or 1/2:
//   integral  i(k) = I T (sum_{j<k} e(j) + ci e(k))
//   filter    d = D N (z - 1) / ((1 + N cf T) z - (1 - N (1 - cf) T)) e, from d(-1) = e(-1) = 0.
struct ReferencePid {
  double P, I, D, N, ci, cf;
  double sum = 0.0, d_prev = 0.0, e_prev = 0.0;
  double operator()(double e) {
    const double i = I * kT * (sum + ci * e);
    const double d =
        ((1.0 - N * (1.0 - cf) * kT) * d_prev + D * N * (e - e_prev)) / (1.0 + N * cf * kT);
    sum += e;
    d_prev = d;
    e_prev = e;
    return P * e + i + d;
  }
};

TEST(DiscretePID, ClosedLoopWithADiscretePlantAgainstTheRecurrence) {
  // Plant x(k+1) = 0.9 x(k) + 0.2 y(k), e(k) = 1 - x(k).
  for (const char* method : {"forward_euler", "backward_euler", "trapezoidal"}) {
    SCOPED_TRACE(method);
    Json params = pid(2.0, 1.5, 0.3, 8.0);
    params["integrator_method"] = method;
    params["filter_method"] = method;
    auto block = make_block("DiscretePID", params);
    const double c = std::string(method) == "forward_euler"    ? 0.0
                     : std::string(method) == "backward_euler" ? 1.0
                                                               : 0.5;
    ReferencePid ref{2.0, 1.5, 0.3, 8.0, c, c};
    testing::BlockHarness h(*block);
    Eigen::VectorXd xd = h.initial_conditions().second;
    double x = 0.0, x_ref = 0.0;
    for (int k = 0; k < 300; ++k) {
      h.set_discrete_state(xd);
      h.set_input(0, Eigen::VectorXd::Constant(1, 1.0 - x));
      const double y = h.output(0)[0];
      xd = h.update();
      const double y_ref = ref(1.0 - x_ref);
      ASSERT_NEAR(y, y_ref, 1e-12) << "k = " << k;
      x = 0.9 * x + 0.2 * y;
      x_ref = 0.9 * x_ref + 0.2 * y_ref;
    }
    EXPECT_NEAR(x, 1.0, 1e-9);  // integral action: no steady-state error
  }
}

TEST(DiscretePID, IdealFormIsParallelWithScaledGains) {
  Json ideal = pid(2.0, 0.5, 0.25, 10.0);
  ideal["form"] = "ideal";
  const Json parallel = pid(2.0, 1.0, 0.5, 10.0);
  std::vector<double> u;
  for (int k = 0; k < 100; ++k) u.push_back(std::sin(0.3 * k) + (k > 20 ? 1.0 : 0.0));
  const std::vector<double> a = run_scalar(*make_block("DiscretePID", ideal), u),
                            b = run_scalar(*make_block("DiscretePID", parallel), u);
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(a[k], b[k], 1e-12) << "k = " << k;
  // Initial conditions: the integrator's state adds to u directly (parallel), times P (ideal).
  Json with_ic = ideal;
  with_ic["initial_condition_integrator"] = 1.0;
  with_ic["initial_condition_filter"] = 0.0;
  EXPECT_NEAR(run_scalar(*make_block("DiscretePID", with_ic), {0.0})[0], 2.0, 1e-15);
  Json filter_ic = parallel;
  filter_ic["initial_condition_filter"] = 0.1;  // d(0) = N (D e - xf) = -1
  EXPECT_NEAR(run_scalar(*make_block("DiscretePID", filter_ic), {0.0})[0], -1.0, 1e-15);
}

TEST(DiscretePID, FeedthroughOnlyWhenAnOutputTermReadsTheInput) {
  EXPECT_TRUE(
      testing::has_feedthrough(make_block("DiscretePID", pid(1, 1, 0, 100))->output_ports()[0]));
  EXPECT_TRUE(
      testing::has_feedthrough(make_block("DiscretePID", pid(0, 0, 1, 100))->output_ports()[0]));
  const auto pure_i = make_block("DiscretePID", pid(0, 2, 0, 100));
  EXPECT_FALSE(testing::has_feedthrough(pure_i->output_ports()[0]));
  // run_scalar feeds NaN to an output without feedthrough: y(k) = 2 T sum_{j<k} e(j).
  EXPECT_EQ(run_scalar(*pure_i, {1.0, 1.0, 1.0}), (std::vector<double>{0.0, 0.2, 0.4}));
  Json backward = pid(0, 2, 0, 100);
  backward["integrator_method"] = "backward_euler";
  EXPECT_TRUE(testing::has_feedthrough(make_block("DiscretePID", backward)->output_ports()[0]));
}

// e = 1 for 20 hits, then -1: P = I = 1, T = 0.1, upper limit 1.5. u = e + xi.
std::vector<double> windup_run(const char* anti_windup, double Kb, const char* method) {
  Json p = pid(1.0, 1.0, 0.0, 100.0);
  p["upper_saturation_limit"] = 1.5;
  p["lower_saturation_limit"] = -1.5;
  p["anti_windup_method"] = anti_windup;
  p["Kb"] = Kb;
  p["integrator_method"] = method;
  std::vector<double> e(20, 1.0);
  e.resize(30, -1.0);
  return run_scalar(*make_block("DiscretePID", p), e);
}

TEST(DiscretePID, SaturationWithClampingAndBackCalculation) {
  // No anti-windup: xi(20) = 2, so after the reversal u(20) = -1 + 2 = 1.
  const std::vector<double> none = windup_run("none", 1.0, "forward_euler");
  EXPECT_NEAR(none[10], 1.5, 1e-15);  // u = 2.0 limited
  EXPECT_NEAR(none[20], 1.0, 1e-13);
  // Clamping: the integration stops once u = 1 + xi exceeds 1.5 (xi(6) = 0.6 is the last
  // step taken: at k = 5, u = 1.5 is not beyond); after the reversal u(20) = -1 + 0.6.
  const std::vector<double> clamped = windup_run("clamping", 1.0, "forward_euler");
  EXPECT_NEAR(clamped[10], 1.5, 1e-15);
  EXPECT_NEAR(clamped[20], -0.4, 1e-13);
  EXPECT_NEAR(clamped[21], -0.5, 1e-13);  // integrating again
  // Back-calculation, Kb = 2: xi(k+1) = xi + T (1 + Kb (1.5 - (1 + xi))) while saturated,
  // computed here; its fixed point is 0.5 + 1/Kb = 1.
  const std::vector<double> back = windup_run("back_calculation", 2.0, "forward_euler");
  double xi = 0.0;
  for (int k = 0; k < 20; ++k) {
    const double u = 1.0 + xi, y = std::min(u, 1.5);
    EXPECT_NEAR(back[k], y, 1e-13) << "k = " << k;
    xi += kT * (1.0 + 2.0 * (y - u));
  }
  EXPECT_NEAR(back[20], -1.0 + xi, 1e-13);
  EXPECT_NEAR(xi, 1.0, 0.02);
}

TEST(DiscretePID, BackCalculationWithACurrentInputIntegratorIsSolvedExactly) {
  // Backward Euler: u = e + xi + T v, v = e + Kb (sat(u) - u). At the first hit (xi = 0,
  // e = 20, Kb = 3): u = (20 + 2 + 0.3 * 1.5) / 1.3 beyond 1.5; then v and xi(1) = T v.
  Json p = pid(1.0, 1.0, 0.0, 100.0);
  p["integrator_method"] = "backward_euler";
  p["upper_saturation_limit"] = 1.5;
  p["anti_windup_method"] = "back_calculation";
  p["Kb"] = 3.0;
  const auto block = make_block("DiscretePID", p);
  testing::BlockHarness h(*block);
  h.set_discrete_state(h.initial_conditions().second);
  h.set_input(0, Eigen::VectorXd::Constant(1, 20.0));
  EXPECT_EQ(h.output(0)[0], 1.5);
  const double u = (20.0 + 0.1 * 20.0 + 0.3 * 1.5) / 1.3;
  const double v = 20.0 + 3.0 * (1.5 - u);
  EXPECT_NEAR(u, 20.0 + 0.1 * v, 1e-12);  // u solves its own equation
  EXPECT_NEAR(h.update()[0], 0.1 * v, 1e-13);
}

TEST(DiscretePID, RejectsBadParameters) {
  Json p = pid(1, 1, 0, 100);
  p["form"] = "series";
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", p),
                       "/params/form: expected \"parallel\" or \"ideal\", got \"series\"");
  p = pid(1, 1, 0, 100);
  p["anti_windup_method"] = "clamp";
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", p),
                       "/params/anti_windup_method: expected \"none\", \"clamping\" or "
                       "\"back_calculation\", got \"clamp\"");
  p = pid(1, 1, 0, 100);
  p["filter_method"] = "tustin";
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", p), "/params/filter_method: expected");
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", pid(1, 1, 1, 0)),
                       "/params/N: expected a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", pid(1, 1, 1, -5)), "/params/N");
  p = pid(1, 1, 0, 100);
  p["lower_saturation_limit"] = 2.0;
  p["upper_saturation_limit"] = 1.0;
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", p),
                       "lower_saturation_limit must not exceed upper_saturation_limit");
  p = pid(-100, 1, 0, 100);
  p["form"] = "ideal";
  p["integrator_method"] = "backward_euler";
  p["anti_windup_method"] = "back_calculation";
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", p), "needs 1 + P c T Kb > 0, got -9");
  EXPECT_DIAGRAM_ERROR(make_block("DiscretePID", {{"P", 1.0}}), "missing parameter 'sample_time'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("DiscretePID", Json({{"sample_time", 0.1}}));
}

}  // namespace
}  // namespace flotilla::discrete_pid_test

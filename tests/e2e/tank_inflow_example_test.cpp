// diagrams/examples/tank_inflow.json: a tank V' = q(t) - V / tau filled by a pump schedule
// read from diagrams/examples/data/pump_schedule.csv by FromFile (zero-order hold). On each
// [t_i, t_{i+1}) the rate q_i is constant, so V(t) = q_i tau + (V(t_i) - q_i tau)
// e^(-(t - t_i) / tau), from V(0) = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/example_run.hpp"

namespace flotilla::tank_inflow_example_test {
namespace {

constexpr double kTau = 5.0;
const std::vector<double> kTimes = {0, 3, 5, 8, 10};
const std::vector<double> kRates = {2, 0.5, 3, 0, 1};

// V(t) in closed form, segment by segment.
double closed_form(double t) {
  double v = 0.0;
  for (std::size_t i = 0; i < kTimes.size(); ++i) {
    const double end = i + 1 < kTimes.size() ? std::min(t, kTimes[i + 1]) : t;
    if (end <= kTimes[i]) break;
    v = kRates[i] * kTau + (v - kRates[i] * kTau) * std::exp(-(end - kTimes[i]) / kTau);
  }
  return v;
}

// Every logged V within 1e-9 of the closed form (measured: the largest error is a few 1e-12),
// the logged q the schedule's rate, and one time event per switch of the schedule.
TEST(TankInflowExample, VolumeMatchesTheClosedForm) {
  const test::ExampleRun r =
      test::run_example("tank_inflow", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const auto& times = r.sink.times();
  const auto V = r.sink.column("V");
  const auto q = r.sink.column("q");
  ASSERT_GE(times.size(), 31u);
  EXPECT_EQ(times.back(), 15.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    worst = std::max(worst, std::fabs(V[i] - closed_form(times[i])));
    std::size_t segment = 0;
    while (segment + 1 < kTimes.size() && kTimes[segment + 1] <= times[i]) ++segment;
    EXPECT_EQ(q[i], kRates[segment]) << times[i];
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(r.result.stats.time_events, 4);  // at 3, 5, 8 and 10
  std::printf("tank_inflow: largest |V - closed form| = %.3g\n", worst);
}

}  // namespace
}  // namespace flotilla::tank_inflow_example_test

// diagrams/examples/tank_lookup.json: a tank whose outflow is tabulated (LookupTable1D, linear
// interpolation of q = c sqrt(h)) against the exact piecewise solution: on each segment of the
// table q_out = a + b h, so A h' = q_in - a - b h is linear and
//   h(t) = h* + (h_0 - h*) e^(-b (t - t_0) / A),   h* = (q_in - a) / b,
// until h reaches the segment's end, at t_0 + (A / b) ln((h_0 - h*) / (h_end - h*)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/support/example_run.hpp"

namespace flotilla::tank_lookup_example_test {
namespace {

constexpr double kA = 2.0, kQHigh = 1.2, kQLow = 0.3, kSwitch = 15.0;
const std::vector<double> kLevels = {0.0, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0};

double table(std::size_t k) {
  return std::sqrt(kLevels[k]);
}

// The tank from level h at time t to t_end under the inflow q, crossing breakpoints exactly.
void advance(double& t, double& h, double t_end, double q) {
  while (t < t_end) {
    std::size_t k = 0;  // the segment the level moves in: x[k] <= h < x[k+1] ...
    while (k + 2 < kLevels.size() && h >= kLevels[k + 1]) ++k;
    auto slope = [](std::size_t j) {
      return (table(j + 1) - table(j)) / (kLevels[j + 1] - kLevels[j]);
    };
    const double rising = q - (table(k) + slope(k) * (h - kLevels[k]));
    if (rising < 0 && h == kLevels[k] && k > 0) --k;  // ... or falling from x[k]: the one below
    const double b = slope(k);
    const double a = table(k) - b * kLevels[k];
    const double target = (q - a) / b;  // h*
    const double end = rising > 0 ? kLevels[k + 1] : kLevels[k];
    const bool crosses = rising > 0 ? target > end : target < end;
    if (crosses) {
      const double t_cross = t + kA / b * std::log((h - target) / (end - target));
      if (t_cross < t_end) {
        t = t_cross;
        h = end;
        continue;
      }
    }
    h = target + (h - target) * std::exp(-b * (t_end - t) / kA);
    t = t_end;
  }
}

double exact_level(double t_query) {
  double t = 0.0, h = 0.0;
  advance(t, h, std::min(t_query, kSwitch), kQHigh);
  if (t_query > kSwitch) advance(t, h, t_query, kQLow);
  return h;
}

TEST(TankLookupExample, LevelAgainstThePiecewiseExactSolution) {
  const test::ExampleRun r =
      test::run_example("tank_lookup", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const auto& times = r.sink.times();
  const auto h = r.sink.column("h");
  const auto q_out = r.sink.column("q_out");
  ASSERT_EQ(times.size(), 801u);
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double exact = exact_level(times[i]);
    worst = std::max(worst, std::fabs(h[i] - exact));
    EXPECT_NEAR(h[i], exact, 1e-8) << times[i];
  }
  RecordProperty("max_level_error", std::to_string(worst));
  std::printf("max |h - exact| = %.3g m\n", worst);
  // The level passes every breakpoint up to 1 m both ways: its peak is in (1, 1.5) below
  // h* = 1.445, and at the end it is near 0.15 m (q_out = q_low on the first segment).
  double peak = 0.0;
  for (double x : h) peak = std::max(peak, x);
  EXPECT_GT(peak, 1.4);
  EXPECT_LT(peak, 1.0 + 0.2 / (std::sqrt(1.5) - 1.0) * 0.5);
  EXPECT_NEAR(h.back(), 0.15, 1e-3);
  // q_out is the table's line through the level's segment.
  EXPECT_NEAR(q_out.back(), 2.0 * h.back(), 1e-12);
}

}  // namespace
}  // namespace flotilla::tank_lookup_example_test

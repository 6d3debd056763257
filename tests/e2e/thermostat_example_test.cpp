// diagrams/examples/thermostat.json: a Relay with hysteresis on a first-order room.
// From T0 = 15 with the heater on (T_inf = T_ambient + heating tau = 30) the first
// switch-off at T_hi = 20.5 comes at tau ln((30 - 15) / (30 - 20.5)); then cooling to
// T_lo = 19.5 takes tau ln((T_hi - 10) / (T_lo - 10)) and heating tau ln((30 - T_lo) /
// (30 - T_hi)), alternately.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/example_run.hpp"

namespace flotilla::thermostat_example_test {
namespace {

constexpr double kTau = 10.0, kOn = 30.0, kAmbient = 10.0, kHigh = 20.5, kLow = 19.5;

// The switching times in closed form: off, on, off, ...
std::vector<double> closed_form_switches(int count) {
  const double cooling = kTau * std::log((kHigh - kAmbient) / (kLow - kAmbient));
  const double heating = kTau * std::log((kOn - kLow) / (kOn - kHigh));
  std::vector<double> t = {kTau * std::log((kOn - 15.0) / (kOn - kHigh))};
  while (static_cast<int>(t.size()) < count)
    t.push_back(t.back() + (t.size() % 2 == 1 ? cooling : heating));
  return t;
}

std::vector<double> switches(const test::ExampleRun& r) {
  std::vector<double> out;
  for (const auto& e : r.events.events())
    if (e.block == "thermostat") out.push_back(e.time);
  return out;
}

// Every switch up to t = 30 within 1e-9 s, and every phase's length (at the example's
// rtol 1e-13: at 1e-12 the times drift by 1.3e-10 s per switch, the integration error
// between switches adding up).
TEST(ThermostatExample, SwitchingTimesMatchTheClosedForm) {
  const test::ExampleRun r =
      test::run_example("thermostat", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const std::vector<double> got = switches(r);
  ASSERT_EQ(got.size(), 26u);
  const std::vector<double> exact = closed_form_switches(static_cast<int>(got.size()));
  for (std::size_t k = 0; k < got.size(); ++k)
    EXPECT_NEAR(got[k], exact[k], 1e-9) << "switch " << k;
  for (std::size_t k = 1; k < got.size(); ++k)
    EXPECT_NEAR(got[k] - got[k - 1], exact[k] - exact[k - 1], 1e-9) << "phase " << k;
  EXPECT_EQ(r.events.events()[0].what, "off:falling");
  EXPECT_EQ(r.events.events()[1].what, "on:rising");
  // The temperature stays within the band (to the tolerance) once it has entered it.
  const auto& times = r.sink.times();
  const auto T = r.sink.column("T");
  for (std::size_t i = 0; i < times.size(); ++i)
    if (times[i] > exact[0]) {
      EXPECT_GE(T[i], kLow - 1e-9) << times[i];
      EXPECT_LE(T[i], kHigh + 1e-9) << times[i];
    }
}

// Detection off: each switch is taken at the end of the step that crossed the band's
// edge, so the room overshoots it and the switching times are late.
TEST(ThermostatExample, WithoutDetectionTheSwitchesAreLateAndOvershoot) {
  const test::ExampleRun r = test::run_example("thermostat", ZeroCrossingControl::kDisableAll);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  const std::vector<double> got = switches(r);
  ASSERT_GE(got.size(), 2u);
  const std::vector<double> exact = closed_form_switches(2);
  EXPECT_GT(got[0] - exact[0], 1e-6);
  double highest = 0.0;
  for (double T : r.sink.column("T")) highest = std::max(highest, T);
  EXPECT_GT(highest, kHigh + 1e-6);
}

}  // namespace
}  // namespace flotilla::thermostat_example_test

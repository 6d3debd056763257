// diagrams/examples/tank_stop.json: a Stop block ends the run where the tank's level
// h(t) = q tau (1 - e^(-t / tau)) reaches h_stop, at t = -tau ln(1 - h_stop / (q tau)).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/example_run.hpp"

namespace flotilla::tank_stop_example_test {
namespace {

TEST(TankStopExample, StopsAtTheThresholdCrossingOfTheClosedForm) {
  const double t_stop = -2.0 * std::log(1.0 - 1.6 / 2.0);  // 2 ln 5
  const test::ExampleRun r = test::run_example("tank_stop", ZeroCrossingControl::kUseLocalSettings);
  ASSERT_EQ(r.result.status, RunResult::Status::kStopped) << r.result.message;
  EXPECT_NEAR(r.result.end_time, t_stop, 1e-9);
  EXPECT_NE(r.result.message.find("stopped by block 'stop'"), std::string::npos)
      << r.result.message;
  ASSERT_EQ(r.events.events().size(), 1u);
  EXPECT_EQ(r.events.events()[0].block, "full");
  EXPECT_EQ(r.events.events()[0].what, "rising");
  // The log is complete up to the stop: every output time before it, none after.
  const auto& times = r.sink.times();
  EXPECT_EQ(times.size(), static_cast<std::size_t>(std::floor(t_stop / 0.01)) + 1);
  EXPECT_LT(times.back(), t_stop);
  const auto h = r.sink.column("h");
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_NEAR(h[i], 2.0 * (1.0 - std::exp(-times[i] / 2.0)), 1e-10) << times[i];
}

// Detection off: the relation switches at the end of the step that crossed, so the run
// stops late (the level already past h_stop).
TEST(TankStopExample, WithoutDetectionTheStopIsLate) {
  const double t_stop = 2.0 * std::log(5.0);
  const test::ExampleRun r = test::run_example("tank_stop", ZeroCrossingControl::kDisableAll);
  ASSERT_EQ(r.result.status, RunResult::Status::kStopped) << r.result.message;
  EXPECT_GT(r.result.end_time - t_stop, 1e-6);
}

}  // namespace
}  // namespace flotilla::tank_stop_example_test

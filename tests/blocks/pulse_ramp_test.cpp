// Time-event sources: Pulse and Ramp (Step is in sources_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "blocks/generic/pulse.hpp"
#include "blocks/generic/ramp.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::pulse_ramp_test {
namespace {

using testing::BlockHarness;
using testing::make_block;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Walks a Pulse's time events from t0 and checks each edge against the closed form
// delay + k period (rising) and delay + k period + width period (falling).
TEST(Pulse, EdgesAtTheirClosedFormTimes) {
  blocks::Pulse block(Eigen::Vector2d(2.0, -1.0), 0.3, 25.0, 0.1);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_TRUE(block.has_time_events());
  BlockHarness h(block);
  h.set_time(0.0);
  h.initial_modes();
  EXPECT_EQ(h.output(0), Eigen::Vector2d::Zero().eval());
  for (int k = 0; k < 1000; ++k) {
    const double rise = 0.1 + k * 0.3;
    const double fall = rise + 0.25 * 0.3;
    ASSERT_EQ(h.next_time_event(), rise) << k;
    h.set_time(rise);
    h.time_event();
    ASSERT_EQ(h.output(0), Eigen::Vector2d(2.0, -1.0)) << k;
    ASSERT_EQ(h.next_time_event(), fall) << k;
    h.set_time(fall);
    h.time_event();
    ASSERT_EQ(h.output(0), Eigen::Vector2d::Zero().eval()) << k;
  }
}

TEST(Pulse, InitialModesInsideAndBetweenPulses) {
  blocks::Pulse block(Eigen::VectorXd::Ones(1), 2.0, 50.0, 1.0);
  BlockHarness h(block);
  // On during [1 + 2k, 2 + 2k); t0 in the pulse of k = 3, after it, before the first.
  h.set_time(7.5);
  EXPECT_EQ(h.initial_modes(), Eigen::Vector2d(1.0, 3.0));
  EXPECT_EQ(h.next_time_event(), 8.0);
  h.set_time(8.0);
  EXPECT_EQ(h.initial_modes(), Eigen::Vector2d(0.0, 4.0));
  EXPECT_EQ(h.next_time_event(), 9.0);
  h.set_time(7.0);  // exactly on a rising edge: on
  EXPECT_EQ(h.initial_modes(), Eigen::Vector2d(1.0, 3.0));
  h.set_time(-5.0);
  EXPECT_EQ(h.initial_modes(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(h.next_time_event(), 1.0);
}

TEST(Pulse, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(blocks::Pulse p(Eigen::VectorXd::Ones(1), 0.0, 50.0, 0.0),
                       "period must be a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::Pulse p(Eigen::VectorXd::Ones(1), 1.0, 100.0, 0.0),
                       "pulse_width must be a percentage of the period strictly between 0 and");
  EXPECT_DIAGRAM_ERROR(blocks::Pulse p(Eigen::VectorXd::Ones(1), 1.0, 0.0, 0.0),
                       "strictly between 0 and 100, got 0");
  EXPECT_DIAGRAM_ERROR(blocks::Pulse p(Eigen::VectorXd::Ones(1), 1.0, 50.0, kInf),
                       "phase_delay must be a finite number");
}

TEST(Pulse, Registry) {
  auto block = make_block("Pulse", {{"amplitude", {1.0, 2.0, 3.0}}, {"period", 4.0}});
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  h.set_time(0.0);
  h.initial_modes();  // defaults: width 50 %, no delay: on at t = 0 until t = 2
  EXPECT_EQ(h.output(0), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(h.next_time_event(), 2.0);
  EXPECT_DIAGRAM_ERROR(make_block("Pulse", {{"period", -1.0}}), "period must be a positive");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Pulse", Json({{"period", 1.0}}));
}

TEST(Ramp, FlatThenSlope) {
  blocks::Ramp block(Eigen::Vector2d(2.0, -0.5), 1.5, Eigen::Vector2d(1.0, 3.0));
  EXPECT_TRUE(block.has_time_events());
  BlockHarness h(block);
  h.set_time(0.0);
  EXPECT_EQ(h.initial_modes(), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(h.output(0), Eigen::Vector2d(1.0, 3.0));
  EXPECT_EQ(h.next_time_event(), 1.5);
  h.set_time(2.0);  // before the event the mode holds: still flat
  EXPECT_EQ(h.output(0), Eigen::Vector2d(1.0, 3.0));
  h.set_time(1.5);
  h.time_event();
  EXPECT_EQ(h.next_time_event(), kInf);
  h.set_time(4.0);
  EXPECT_EQ(h.output(0), Eigen::Vector2d(1.0 + 2.0 * 2.5, 3.0 - 0.5 * 2.5));
  h.set_time(3.0);
  EXPECT_EQ(h.initial_modes(), Eigen::VectorXd::Ones(1));
}

TEST(Ramp, RegistryAndErrors) {
  auto block = make_block("Ramp", {{"slope", 3.0}, {"start_time", 1.0}, {"width", 2}});
  BlockHarness h(*block);
  h.set_time(2.0);
  h.initial_modes();
  EXPECT_EQ(h.output(0), Eigen::Vector2d(3.0, 3.0));
  EXPECT_DIAGRAM_ERROR(blocks::Ramp r(Eigen::Vector2d(1, 1), 0.0, Eigen::Vector3d(0, 0, 0)),
                       "slope and initial_output must have the same length, got 2 and 3");
  EXPECT_DIAGRAM_ERROR(blocks::Ramp r(Eigen::VectorXd::Ones(1), NAN, Eigen::VectorXd::Ones(1)),
                       "start_time must be a finite number");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Ramp", Json({{"slope", 1.0}}));
}

}  // namespace
}  // namespace flotilla::pulse_ramp_test

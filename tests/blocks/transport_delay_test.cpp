// TransportDelay and VariableTransportDelay through the harness (major_step() at chosen
// times, as the simulator calls it): the exact shift of polynomials the interpolation
// reproduces, the initial output, the breaking points, the buffer, the variable delay, and
// the parameter errors. The delay-differential equation runs are in delay_dde_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "blocks/generic/transport_delay.hpp"
#include "blocks/generic/variable_transport_delay.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::transport_delay_test {
namespace {

using blocks::DelayOptions;
using blocks::TransportDelay;
using blocks::VariableTransportDelay;
using testing::BlockHarness;
using testing::make_block;

Eigen::VectorXd v1(double x) {
  return Eigen::VectorXd::Constant(1, x);
}

DelayOptions options(int order, double initial = 0.0, int buffer = 1024) {
  DelayOptions o;
  o.initial_output = v1(initial);
  o.order = order;
  o.buffer_size = buffer;
  return o;
}

// Records f at the major steps t0 = 0, then t_k of an uneven grid up to t_end (the first
// one as after the start's event, as the simulator calls it).
// Returns how many.
template <class F>
int record(BlockHarness& h, F f, double t_end, double h0 = 0.013) {
  double t = 0.0;
  bool first = true;
  int k = 0;
  for (; t <= t_end; ++k) {
    h.set_time(t);
    h.set_input("u", v1(f(t)));
    h.major_step(first);
    first = false;
    t += h0 * (1.0 + 0.5 * std::sin(0.7 * k));  // steps of 0.0065 to 0.0195
  }
  return k;
}

TEST(TransportDelay, Declarations) {
  const auto block = make_block("TransportDelay", {{"delay_time", 0.5}, {"width", 3}});
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_FALSE(block->output_ports()[0].direct_feedthrough());  // may close a loop
  EXPECT_TRUE(block->has_time_events());
  EXPECT_TRUE(block->has_major_steps());
  EXPECT_EQ(block->continuous_state_size(), 0);
  EXPECT_FALSE(block->is_discrete());
}

// Linear interpolation is exact for a ramp, cubic for a cubic, quintic for a quintic:
// y(t) = u(t - 0.3) in the interior to rounding, between and at the recorded points.
TEST(TransportDelay, ShiftsPolynomialsExactlyInTheInterior) {
  const auto ramp = [](double t) { return 2.0 * t + 1.0; };
  const auto cubic = [](double t) { return 1.0 - t + 3.0 * t * t - 2.0 * t * t * t; };
  const auto quintic = [](double t) { return std::pow(t - 0.4, 5) - t * t; };
  for (const auto& [order, name] : {std::pair{1, "linear"}, {3, "cubic"}, {5, "quintic"}}) {
    SCOPED_TRACE(name);
    TransportDelay block(0.3, options(order), 6);
    BlockHarness h(block);
    h.initial_modes();
    const auto f = [&](double t) {
      return order == 1 ? ramp(t) : order == 3 ? cubic(t) : quintic(t);
    };
    record(h, f, 1.2);
    for (double t = 0.31; t < 1.2; t += 0.0137) {
      h.set_time(t);
      EXPECT_NEAR(h.output("y")[0], f(t - 0.3), 1e-12) << "t = " << t;
    }
  }
}

// A sine through the cubic and quintic interpolations on steps of at most 0.0195: the
// error of Lagrange interpolation in an inner interval, (9/16) h^4 max|u''''| / 24 with
// h = 0.0195 and |u''''| <= 16 (u = sin 2t), is below 5.4e-8; the quintic's,
// (225/64) h^6 64 / 720, below 2e-11.
TEST(TransportDelay, ShiftsASineToTheInterpolationOrder) {
  for (const auto& [order, bound] : {std::pair{3, 5.4e-8}, {5, 2e-11}}) {
    TransportDelay block(0.25, options(order), 6);
    BlockHarness h(block);
    h.initial_modes();
    record(
        h, [](double t) { return std::sin(2.0 * t); }, 3.0);
    double worst = 0.0;
    for (double t = 0.26; t < 3.0; t += 0.0071) {
      h.set_time(t);
      worst = std::max(worst, std::fabs(h.output("y")[0] - std::sin(2.0 * (t - 0.25))));
    }
    EXPECT_LT(worst, bound) << "order " << order;
    EXPECT_GT(worst, bound / 1000) << "order " << order;  // an interpolation, not the sine
  }
}

// initial_output while t < t0 + delay; at t0 + delay the value before the breaking point
// until its time event, u(t0) after.
TEST(TransportDelay, InitialOutputBeforeTheDelayAndTheStartsBreakingPoint) {
  TransportDelay block(0.5, options(3, 7.0), 6);
  BlockHarness h(block);
  h.initial_modes();
  h.set_time(0.0);
  EXPECT_EQ(h.output("y")[0], 7.0);  // no history yet
  record(
      h, [](double t) { return 1.0 + t; }, 0.6);
  for (double t : {0.0, 0.2, 0.49999}) {
    h.set_time(t);
    EXPECT_EQ(h.output("y")[0], 7.0) << "t = " << t;
  }
  h.set_time(0.0);
  EXPECT_EQ(h.next_time_event(), 0.5);  // the start's discontinuity, delayed
  h.set_time(0.5);
  EXPECT_EQ(h.output("y")[0], 7.0);  // the step that ends at t0 + delay
  h.time_event();
  EXPECT_EQ(h.modes()[0], 0.0);
  EXPECT_NEAR(h.output("y")[0], 1.0, 1e-15);  // u(t0) from the event on
  h.set_time(0.55);
  EXPECT_NEAR(h.output("y")[0], 1.05, 1e-14);
}

// A jump of u at an event (the major steps before and after it at t = 1): two segments,
// never interpolated across (the cubic reads 0 on one side and 1 on the other, exactly),
// and the breaking point 1 + delay queued, generation 0.
TEST(TransportDelay, AJumpIsASegmentAndABreakingPoint) {
  TransportDelay block(0.4, options(3), 6);
  BlockHarness h(block);
  h.initial_modes();
  record(
      h, [](double t) { return t < 1.0 ? 0.0 : 1.0; }, 0.999);
  h.set_time(1.0);
  h.set_input("u", v1(0.0));
  h.major_step(false);  // the end of the step that reached the event
  h.set_input("u", v1(1.0));
  h.major_step(true);  // after the event
  for (double t = 1.01; t < 1.1; t += 0.01) {
    h.set_time(t);
    h.set_input("u", v1(1.0));
    h.major_step(false);
  }
  h.set_time(1.0);
  EXPECT_NEAR(h.next_time_event(), 1.4, 1e-15);
  for (double t : {1.2, 1.35, 1.3999999}) {
    h.set_time(t);
    EXPECT_EQ(h.output("y")[0], 0.0) << "t = " << t;
  }
  h.set_time(1.4);
  EXPECT_EQ(h.output("y")[0], 0.0);  // before the breaking point's event
  h.time_event();
  EXPECT_EQ(h.output("y")[0], 1.0);
  h.set_time(1.4005);
  EXPECT_EQ(h.output("y")[0], 1.0);
  EXPECT_EQ(h.next_time_event(), std::numeric_limits<double>::infinity());
}

// A located zero crossing upstream: the simulator's only major step there is the one after
// the event (EventContext::after_event()), at a time with no entry yet. It starts a segment
// (the value before it was not recorded: the segment before ends at the last step) and a
// breaking point.
TEST(TransportDelay, AZeroCrossingUpstreamIsABreakingPoint) {
  TransportDelay block(0.25, options(1), 6);
  BlockHarness h(block);
  h.initial_modes();
  record(
      h, [](double t) { return t; }, 0.5);  // u = t up to the last step before 0.6
  h.set_time(0.6);
  h.set_input("u", v1(5.0));  // jumped at the crossing
  h.major_step(true);
  h.set_time(0.7);
  h.major_step(false);
  h.set_time(0.6);
  EXPECT_NEAR(h.next_time_event(), 0.85, 1e-15);
  h.set_time(0.849);  // reads 0.599: u = t extrapolated from the segment before
  EXPECT_NEAR(h.output("y")[0], 0.599, 1e-12);
  h.set_time(0.85);
  h.time_event();
  EXPECT_EQ(h.output("y")[0], 5.0);
}

// The breaking point comes back around a loop: at the block's own event u is continuous
// (generation + 1); with breaking_points = 2 the start gives events at t0 + delay and
// t0 + 2 delay only; with 0 none.
TEST(TransportDelay, BreakingPointGenerationsAreBounded) {
  for (int n : {0, 2}) {
    SCOPED_TRACE(n);
    TransportDelay block(1.0, options(3), n);
    BlockHarness h(block);
    h.initial_modes();
    h.set_input("u", v1(0.0));
    int events = 0;
    double t = 0.0;
    h.set_time(t);
    h.major_step(true);
    for (;;) {
      const double next = h.next_time_event();
      if (!(next < 10.0)) break;
      for (double s = t + 0.1; s < next - 1e-9; s += 0.1) {
        h.set_time(s);
        h.major_step(false);
      }
      t = next;
      h.set_time(t);
      h.major_step(false);
      h.time_event();
      h.major_step(true);
      ++events;
      EXPECT_NEAR(t, events, 1e-12);
    }
    EXPECT_EQ(events, n);
  }
}

// buffer_size entries up front: when full, what no query needs any more is dropped (the
// capacity stays); when everything is still needed (a delay longer than the recorded
// span), it doubles. Either way the shift stays exact.
TEST(TransportDelay, BufferDropsWhatIsNoLongerNeededElseGrows) {
  const auto ramp = [](double t) { return 3.0 * t - 1.0; };
  TransportDelay short_delay(0.05, options(1, 0.0, 8), 6);
  BlockHarness h(short_delay);
  h.initial_modes();
  record(h, ramp, 2.0);
  EXPECT_EQ(short_delay.history().capacity(), 8);
  EXPECT_LE(short_delay.history().size(), 8);
  h.set_time(1.98);
  EXPECT_NEAR(h.output("y")[0], ramp(1.93), 1e-12);

  TransportDelay long_delay(5.0, options(1, 0.0, 8), 6);
  BlockHarness g(long_delay);
  g.initial_modes();
  const int recorded = record(g, ramp, 2.0);
  EXPECT_GT(recorded, 100);
  EXPECT_GE(long_delay.history().capacity(), recorded);
  EXPECT_EQ(long_delay.history().size(), recorded);  // every major step kept
  g.set_time(6.5);
  EXPECT_NEAR(g.output("y")[0], ramp(1.5), 1e-12);
}

// A new run (initial_modes) starts from an empty history.
TEST(TransportDelay, ARunStartsWithAnEmptyHistory) {
  TransportDelay block(0.5, options(3, -2.0), 6);
  BlockHarness h(block);
  h.initial_modes();
  record(
      h, [](double t) { return t; }, 1.0);
  EXPECT_GT(block.history().size(), 10);
  h.initial_modes();
  EXPECT_EQ(block.history().size(), 0);
  h.set_time(0.8);
  EXPECT_EQ(h.output("y")[0], -2.0);
}

TEST(TransportDelay, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"delay_time", 0.0}}),
                       "delay_time must be a positive finite number, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"delay_time", -1.0}}),
                       "delay_time must be a positive finite number, got -1");
  EXPECT_DIAGRAM_ERROR(TransportDelay(std::nan(""), options(3), 6), "delay_time");
  EXPECT_DIAGRAM_ERROR(TransportDelay(std::numeric_limits<double>::infinity(), options(3), 6),
                       "delay_time must be a positive finite number, got inf");
  DelayOptions bad = options(3);
  bad.initial_output = v1(std::nan(""));
  EXPECT_DIAGRAM_ERROR(TransportDelay(1.0, bad, 6), "initial_output must be finite");
  EXPECT_DIAGRAM_ERROR(TransportDelay(1.0, options(3, 0.0, -5), 6),
                       "buffer_size must be an integer from 2 to 10000000, got -5");
  EXPECT_DIAGRAM_ERROR(TransportDelay(1.0, options(4), 6),
                       "interpolation order must be 1, 3 or 5, got 4");
  EXPECT_DIAGRAM_ERROR(TransportDelay(1.0, options(3), 1001),
                       "breaking_points must be an integer from 0 to 1000, got 1001");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"buffer_size", 1}}),
                       "/buffer_size: expected an integer from 2 to 10000000, got 1");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"buffer_size", 1e12}}),
                       "/buffer_size: expected an integer from 2 to 10000000");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"buffer_size", 10000000}, {"width", 100}}),
                       "buffer_size times the width must be at most 1e+08 values, got "
                       "10000000 x 100");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"buffer_size", 2.5}}),
                       "/buffer_size: expected an integer, got 2.5");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"interpolation", "spline"}}),
                       "/interpolation: expected \"linear\", \"cubic\" or \"quintic\", got "
                       "\"spline\"");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"breaking_points", -1}}),
                       "/breaking_points: expected an integer from 0 to 1000, got -1");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"initial_output", Json::array()}}),
                       "initial_output");
  EXPECT_DIAGRAM_ERROR(make_block("TransportDelay", {{"delay_time", "1"}}), "delay_time");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("TransportDelay", Json::object());
}

TEST(VariableTransportDelay, FeedsThroughTheDelayOnly) {
  const auto block = make_block("VariableTransportDelay", {{"width", 2}});
  EXPECT_EQ(block->input_ports()[0].width, 2);
  EXPECT_EQ(block->input_ports()[1].width, 1);
  EXPECT_EQ(testing::feedthrough(*block, 0), std::vector<int>{1});
  EXPECT_FALSE(block->has_time_events());
}

// y = u(t - d(t)) for a known d(t) = 0.2 + 0.1 sin t, exact for a ramp with linear
// interpolation; d clamped to [0, maximum_delay]; d = 0 extrapolates the history (exact
// for the ramp); before t0 + d the initial output.
TEST(VariableTransportDelay, ReadsTheInputAtTMinusD) {
  const auto ramp = [](double t) { return 4.0 * t + 0.5; };
  VariableTransportDelay block(0.5, options(1, -3.0));
  BlockHarness h(block);
  h.initial_modes();
  record(h, ramp, 2.0);
  for (double t = 0.4; t < 2.0; t += 0.0173) {
    const double d = 0.2 + 0.1 * std::sin(t);
    h.set_time(t);
    h.set_input("d", v1(d));
    EXPECT_NEAR(h.output("y")[0], ramp(t - d), 1e-12) << "t = " << t;
  }
  h.set_time(1.5);
  h.set_input("d", v1(0.9));  // clamped to 0.5
  EXPECT_NEAR(h.output("y")[0], ramp(1.0), 1e-12);
  h.set_input("d", v1(-1.0));  // clamped to 0: the ramp extrapolated past its last point
  h.set_time(2.01);
  EXPECT_NEAR(h.output("y")[0], ramp(2.01), 1e-11);
  h.set_time(0.1);
  h.set_input("d", v1(0.3));
  EXPECT_EQ(h.output("y")[0], -3.0);
}

TEST(VariableTransportDelay, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(make_block("VariableTransportDelay", {{"maximum_delay", 0.0}}),
                       "maximum_delay must be a positive finite number, got 0");
  EXPECT_DIAGRAM_ERROR(VariableTransportDelay(std::nan(""), options(3)), "maximum_delay");
  EXPECT_DIAGRAM_ERROR(make_block("VariableTransportDelay", {{"buffer_size", -5}}),
                       "/buffer_size: expected an integer from 2 to 10000000, got -5");
  EXPECT_DIAGRAM_ERROR(make_block("VariableTransportDelay", {{"interpolation", ""}}),
                       "/interpolation: expected");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("VariableTransportDelay", Json::object());
}

}  // namespace
}  // namespace flotilla::transport_delay_test

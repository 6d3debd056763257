// PID anti_windup_method clamping, driven by hand through its modes (saturation, clamped):
// parallel P = 2, I = 4 (ki = 4), limits +-1, so v = 2 e + x_i and the integrand is 4 e.
// Clamped (+1 at the upper limit, -1 at the lower) where the output enters saturation with
// the integrand pointing outward, or the integrand turns outward while saturated; released
// where the integrand turns inward, or at a major step inside the limits strictly after the
// last exit from saturation (not at the exit itself). The handlers are also called
// with the values at the end of a step that crossed (detection off). The Simulator run
// against the reference is in pid_test.cpp (Pid.ClampingMatchesTheReference).
#include <gtest/gtest.h>

#include <limits>

#include "framework/testing/block_harness.hpp"
#include "tests/blocks/linear_test_util.hpp"

namespace flotilla::pid_clamping_test {
namespace {

using testing::make_block;
using testing::vec;

constexpr double kNone = std::numeric_limits<double>::lowest();  // no crossing taken yet
constexpr int kUpper = 0, kLower = 1, kIntegrand = 2;
constexpr auto kRising = CrossingDirection::kRising;
constexpr auto kFalling = CrossingDirection::kFalling;

std::unique_ptr<Block> clamping_pid() {
  return make_block("PID", {{"P", 2.0},
                            {"I", 4.0},
                            {"upper_saturation_limit", 1.0},
                            {"lower_saturation_limit", -1.0},
                            {"anti_windup_method", "clamping"}});
}

// Modes: saturation, its last crossing time, clamped, the integrand's last crossing time, the
// last exit from saturation.
Eigen::VectorXd modes(double saturation, double clamped) {
  return vec({saturation, kNone, clamped, kNone, kNone});
}

void set(testing::BlockHarness& h, double e, double x_i) {
  h.set_input(0, vec({e}));
  h.set_state(vec({x_i}));
}

TEST(PidClamping, DeclaresTheIntegrandSurfaceAndReadsNoState) {
  const auto b = clamping_pid();
  EXPECT_EQ(b->zero_crossing_count(), 3);
  EXPECT_EQ(b->state_coupling(), StateCoupling::kNone);
  testing::BlockHarness h(*b);
  set(h, 0.25, 0.25);  // v = 0.75: v - upper, v - lower, 4 e
  testing::expect_near(h.zero_crossings(), vec({-0.25, 1.75, 1.0}), 1e-15);
}

TEST(PidClamping, InitialModeIsClampedIffSaturatedWithTheIntegrandOutward) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  set(h, 0.8, 0.0);  // v = 1.6, 4 e > 0
  EXPECT_EQ(h.initial_modes(), modes(1.0, 1.0));
  EXPECT_EQ(h.derivatives(), vec({0.0}));
  set(h, -0.8, 3.0);  // v = 1.4, 4 e < 0: inward
  EXPECT_EQ(h.initial_modes(), modes(1.0, 0.0));
  EXPECT_EQ(h.derivatives(), vec({-3.2}));
  set(h, -0.8, 0.0);  // v = -1.6 at the lower limit, 4 e < 0: outward
  EXPECT_EQ(h.initial_modes(), modes(-1.0, -1.0));
  set(h, 0.1, 0.0);  // inside the limits
  EXPECT_EQ(h.initial_modes(), modes(0.0, 0.0));
}

TEST(PidClamping, EnteringSaturationClampsOnlyWithTheIntegrandOutward) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  h.set_time(1.0);
  h.set_modes(modes(0.0, 0.0));
  set(h, 0.5, 0.0);  // v = 1 on the surface, 4 e = 2 outward
  h.fire({{kUpper, kRising}});
  EXPECT_EQ(h.modes(), vec({1.0, 1.0, 1.0, kNone, kNone}));
  EXPECT_EQ(h.derivatives(), vec({0.0}));
  EXPECT_EQ(h.output(0)[0], 1.0);
  h.set_modes(modes(0.0, 0.0));
  set(h, -0.1, 1.2);  // v = 1, 4 e = -0.4 inward: integrating
  h.fire({{kUpper, kRising}});
  EXPECT_EQ(h.modes()[0], 1.0);
  EXPECT_EQ(h.modes()[2], 0.0);
  EXPECT_NEAR(h.derivatives()[0], -0.4, 1e-15);
  h.set_modes(modes(0.0, 0.0));
  set(h, -0.3, -0.4);  // v = -1 at the lower limit, 4 e < 0 outward
  h.fire({{kLower, kFalling}});
  EXPECT_EQ(h.modes()[0], -1.0);
  EXPECT_EQ(h.modes()[2], -1.0);
}

TEST(PidClamping, TheIntegrandTurningOutwardWhileSaturatedClampsAndInwardReleases) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  h.set_time(2.0);
  h.set_modes(modes(1.0, 0.0));
  set(h, 0.0, 1.5);  // on the integrand surface, saturated
  h.fire({{kIntegrand, kRising}});
  EXPECT_EQ(h.modes(), vec({1.0, kNone, 1.0, 2.0, kNone}));
  h.set_modes(modes(1.0, 1.0));
  h.fire({{kIntegrand, kFalling}});
  EXPECT_EQ(h.modes()[0], 1.0);  // still saturated, integrating again
  EXPECT_EQ(h.modes()[2], 0.0);
  // At the lower limit the outward sign is negative.
  h.set_modes(modes(-1.0, 0.0));
  set(h, 0.0, -1.5);
  h.fire({{kIntegrand, kRising}});
  EXPECT_EQ(h.modes()[2], 0.0);
  h.fire({{kIntegrand, kFalling}});
  EXPECT_EQ(h.modes()[2], -1.0);
}

// The exit from saturation records its time; the major step at that same time keeps the
// integrator frozen, the next one (a later time, still inside) releases it.
TEST(PidClamping, DesaturationReleasesAtTheNextMajorStepOnly) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  h.set_time(3.0);
  h.set_modes(modes(1.0, 1.0));
  set(h, 0.3, 0.4);  // v = 1, leaving the upper limit
  h.fire({{kUpper, kFalling}});
  EXPECT_EQ(h.modes(), vec({0.0, 3.0, 1.0, kNone, 3.0}));
  EXPECT_EQ(h.derivatives(), vec({0.0}));  // desaturation alone does not release
  h.major_step();                          // the major step at the exit's time: still frozen
  EXPECT_EQ(h.modes(), vec({0.0, 3.0, 1.0, kNone, 3.0}));
  EXPECT_EQ(h.derivatives(), vec({0.0}));
  h.set_time(3.001);
  set(h, 0.29, 0.4);  // v = 0.98 inside, 4 e > 0 still outward: released all the same
  h.major_step();
  EXPECT_EQ(h.modes(), vec({0.0, 3.0, 0.0, kNone, 3.0}));
  EXPECT_NEAR(h.output(0)[0], 0.98, 1e-15);
  EXPECT_NEAR(h.derivatives()[0], 1.16, 1e-15);
  // Back into saturation with 4 e outward: a located crossing clamps again.
  h.set_time(3.002);
  set(h, 0.3, 0.4);
  h.fire({{kUpper, kRising}});
  EXPECT_EQ(h.modes(), vec({1.0, 3.002, 1.0, kNone, 3.0}));
  h.set_time(3.003);
  h.major_step();  // saturated: no release at a later major step
  EXPECT_EQ(h.modes()[2], 1.0);
}

// The saturation mode set from the values at a major step (e jumped inside the limits) is an
// exit too: recorded, and the release waits for the next major step.
TEST(PidClamping, AnExitAtAMajorStepReleasesAtTheNextOne) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  h.set_time(7.0);
  h.set_modes(modes(1.0, 1.0));
  set(h, 0.2, 0.4);  // v = 0.8: e jumped, no crossing
  h.major_step();
  EXPECT_EQ(h.modes(), vec({0.0, kNone, 1.0, kNone, 7.0}));
  h.set_time(7.5);
  h.major_step();
  EXPECT_EQ(h.modes()[2], 0.0);
}

// Released by the integrand turning inward after the exit, before the next major step.
TEST(PidClamping, TheIntegrandTurningInwardAfterTheExitReleases) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  h.set_time(3.0);
  h.set_modes(modes(1.0, 1.0));
  set(h, 0.3, 0.4);
  h.fire({{kUpper, kFalling}});
  h.set_time(4.0);
  set(h, 0.0, 0.4);  // the error changes sign: released
  h.fire({{kIntegrand, kFalling}});
  EXPECT_EQ(h.modes(), vec({0.0, 3.0, 0.0, 4.0, 3.0}));
  h.major_step();  // right after the crossing the direction, not e = 0, holds
  EXPECT_EQ(h.modes()[2], 0.0);
  set(h, -0.1, 0.4);
  EXPECT_NEAR(h.derivatives()[0], -0.4, 1e-15);
}

// Called at the end of a step that crossed: the values there, not only the directions.
TEST(PidClamping, HandlersSetTheModesFromTheValuesAtTheEndOfAStep) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  h.set_time(5.0);
  h.set_modes(modes(0.0, 0.0));
  set(h, 0.6, 0.0);  // v = 1.2 past the limit, 4 e > 0
  h.fire({{kUpper, kRising}});
  EXPECT_EQ(h.modes()[0], 1.0);
  EXPECT_EQ(h.modes()[2], 1.0);
  // Clamped at the lower limit and desaturated; in one step e turned positive and v went
  // past the upper limit: clamped at the upper one (not merely released).
  h.set_modes(modes(0.0, -1.0));
  set(h, 0.7, 0.0);  // v = 1.4
  h.fire({{kUpper, kRising}, {kIntegrand, kRising}});
  EXPECT_EQ(h.modes()[0], 1.0);
  EXPECT_EQ(h.modes()[2], 1.0);
  // Both limits crossed in one step: v (-1.5) sets the saturation, 4 e < 0 clamps there.
  h.set_modes(modes(1.0, 0.0));
  set(h, -0.5, -0.5);
  h.fire({{kUpper, kFalling}, {kLower, kFalling}});
  EXPECT_EQ(h.modes()[0], -1.0);
  EXPECT_EQ(h.modes()[2], -1.0);
  // The integrand crossed inward, still saturated (v = 1.2): released.
  h.set_modes(modes(1.0, 1.0));
  set(h, -0.2, 1.6);
  h.fire({{kIntegrand, kFalling}});
  EXPECT_EQ(h.modes()[0], 1.0);
  EXPECT_EQ(h.modes()[2], 0.0);
  EXPECT_NEAR(h.derivatives()[0], -0.8, 1e-15);
}

// e jumped at another block's event (no crossing): the major step sets the mode from the
// values with the same rule.
TEST(PidClamping, AMajorStepAfterAJumpOfTheErrorAppliesTheRule) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  h.set_time(6.0);
  h.set_modes(modes(1.0, 1.0));
  set(h, -0.5, 3.0);  // v = 2, 4 e < 0: inward
  h.major_step();
  EXPECT_EQ(h.modes()[0], 1.0);
  EXPECT_EQ(h.modes()[2], 0.0);
  set(h, 0.5, 3.0);  // outward again
  h.major_step();
  EXPECT_EQ(h.modes()[2], 1.0);
  set(h, -2.5, 3.0);  // v = -2: the lower limit, 4 e < 0 outward there
  h.major_step();
  EXPECT_EQ(h.modes()[0], -1.0);
  EXPECT_EQ(h.modes()[2], -1.0);
}

TEST(PidClamping, OutputsAndDerivativesReadTheModesOnly) {
  const auto b = clamping_pid();
  testing::BlockHarness h(*b);
  set(h, 0.8, 0.0);  // v = 1.6 above the limit, 4 e = 3.2 outward
  h.set_modes(modes(0.0, 0.0));
  EXPECT_NEAR(h.output(0)[0], 1.6, 1e-15);
  EXPECT_NEAR(h.derivatives()[0], 3.2, 1e-15);
  set(h, -0.1, 0.0);  // inside, inward; clamped by the mode
  h.set_modes(modes(0.0, 1.0));
  EXPECT_EQ(h.derivatives(), vec({0.0}));
}

TEST(PidClamping, RejectsKbAndANeedsLimit) {
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"anti_windup_method", "clamping"}}),
                       "anti_windup_method needs a saturation");
  EXPECT_DIAGRAM_ERROR(make_block("PID", {{"upper_saturation_limit", 1.0},
                                          {"anti_windup_method", "clamping"},
                                          {"Kb", 2.0}}),
                       "/Kb: only with anti_windup_method \"back_calculation\"");
}

}  // namespace
}  // namespace flotilla::pid_clamping_test

// Sources: Constant, Step, Sine, Clock.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "blocks/generic/clock.hpp"
#include "blocks/generic/constant.hpp"
#include "blocks/generic/sine.hpp"
#include "blocks/generic/step.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::sources_test {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(Constant, OutputsItsValue) {
  const Eigen::Vector3d value(1.5, -2.0, 3.25);
  blocks::Constant block{Eigen::VectorXd(value)};
  ASSERT_EQ(block.input_ports().size(), 0u);
  ASSERT_EQ(block.output_ports().size(), 1u);
  EXPECT_EQ(block.output_ports()[0].name, "y");
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 0);
  EXPECT_FALSE(block.is_discrete());
  BlockHarness h(block);
  h.set_time(12.5);
  EXPECT_EQ(h.output(0), Eigen::VectorXd(value));
}

TEST(Constant, RejectsAnEmptyValue) {
  EXPECT_DIAGRAM_ERROR(blocks::Constant c{Eigen::VectorXd()},
                       "output port 'y' must have width >= 1");
}

TEST(Constant, Registry) {
  auto block = make_block("Constant", {{"value", {1.0, 2.0, -3.0}}});
  ASSERT_EQ(block->output_ports().size(), 1u);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  EXPECT_EQ(h.output(0), Eigen::Vector3d(1.0, 2.0, -3.0));

  auto repeated = make_block("Constant", {{"value", 2.5}, {"width", 4}});
  BlockHarness hr(*repeated);
  EXPECT_EQ(hr.output(0), Eigen::VectorXd::Constant(4, 2.5));

  EXPECT_DIAGRAM_ERROR(make_block("Constant", Json::object()),
                       "test.json: /blocks/0/params: missing parameter 'value'");
  EXPECT_DIAGRAM_ERROR(make_block("Constant", {{"value", {1.0, 2.0}}, {"width", 3}}),
                       "test.json: /blocks/0/params/value: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("Constant", {{"value", 1.0}, {"width", 0}}),
                       "test.json: /blocks/0/params/width: expected a width >= 1, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("Constant", {{"value", "high"}}),
                       "/value: expected a non-empty array of numbers");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Constant", Json({{"value", 1.0}}));
}

TEST(Step, JumpsAtTheStepTime) {
  blocks::Step block(0.7, Eigen::Vector2d(1.0, -2.0), Eigen::Vector2d(3.0, 5.5));
  EXPECT_EQ(block.input_ports().size(), 0u);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_TRUE(block.has_time_events());
  BlockHarness h(block);
  h.set_time(0.0);
  EXPECT_EQ(h.initial_modes(), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(h.output(0), Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(h.next_time_event(), 0.7);
  // The mode, not the time, says which value: the step ending at 0.7 sees the initial one.
  h.set_time(0.7);
  EXPECT_EQ(h.output(0), Eigen::Vector2d(1.0, -2.0));
  h.time_event();
  EXPECT_EQ(h.modes(), Eigen::VectorXd::Ones(1));
  EXPECT_EQ(h.output(0), Eigen::Vector2d(3.0, 5.5));
  EXPECT_EQ(h.next_time_event(), std::numeric_limits<double>::infinity());
  // Starting at or after the step time: the final value from the start, no event.
  h.set_time(0.7);
  EXPECT_EQ(h.initial_modes(), Eigen::VectorXd::Ones(1));
  h.set_time(std::nextafter(0.7, 0.0));
  EXPECT_EQ(h.initial_modes(), Eigen::VectorXd::Zero(1));
}

TEST(Step, RejectsMismatchedValues) {
  EXPECT_DIAGRAM_ERROR(blocks::Step s(1.0, Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1)),
                       "initial and final must have the same length, got 2 and 3");
  EXPECT_DIAGRAM_ERROR(blocks::Step s(NAN, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)),
                       "step_time must be a finite number");
}

TEST(Step, Registry) {
  auto block = make_block("Step", {{"step_time", 1.5}, {"final", {2.0, 3.0, 4.0}}});
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  h.set_time(1.0);
  h.initial_modes();
  EXPECT_EQ(h.output(0), Eigen::Vector3d::Zero().eval());  // initial defaults to 0
  h.set_time(1.5);
  h.initial_modes();
  EXPECT_EQ(h.output(0), Eigen::Vector3d(2.0, 3.0, 4.0));

  auto defaults = make_block("Step", {{"step_time", 0.25}});
  BlockHarness hd(*defaults);
  hd.set_time(0.3);
  hd.initial_modes();
  EXPECT_EQ(hd.output(0), Eigen::VectorXd::Ones(1));  // final defaults to 1

  auto scalar = make_block("Step", {{"step_time", 2.0}, {"initial", -1.0}, {"width", 2}});
  BlockHarness hs(*scalar);
  EXPECT_EQ(hs.output(0), Eigen::Vector2d(-1.0, -1.0));

  EXPECT_DIAGRAM_ERROR(make_block("Step", {{"final", 1.0}}), "missing parameter 'step_time'");
  EXPECT_DIAGRAM_ERROR(
      make_block("Step", {{"step_time", 1.0}, {"initial", {1.0, 2.0}}, {"final", {1.0, 2.0, 3.0}}}),
      "test.json: /blocks/0/params/initial: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Step", Json({{"step_time", 1.0}}));
}

TEST(Sine, MatchesItsEquationElementWise) {
  const Eigen::Vector2d amplitude(2.0, 0.5), frequency(3.0, 0.25), phase(0.1, -1.0),
      bias(1.0, -2.0);
  blocks::Sine block(amplitude, frequency, phase, bias);
  EXPECT_EQ(block.input_ports().size(), 0u);
  EXPECT_EQ(block.output_ports()[0].width, 2);
  BlockHarness h(block);
  for (double t : {0.0, 1.3, 17.25}) {
    h.set_time(t);
    const Eigen::VectorXd y = h.output(0);
    EXPECT_NEAR(y[0], 1.0 + 2.0 * std::sin(3.0 * t + 0.1), 1e-14) << "t = " << t;
    EXPECT_NEAR(y[1], -2.0 + 0.5 * std::sin(0.25 * t - 1.0), 1e-14) << "t = " << t;
  }
  // A hand-checked value: 1 + 2 sin(3.9 + 0.1) = 1 + 2 sin(4) = -0.513604990615...
  h.set_time(1.3);
  EXPECT_NEAR(h.output(0)[0], -0.5136049906158564, 1e-13);
}

TEST(Sine, RejectsMismatchedLengths) {
  const Eigen::Vector2d two(1.0, 1.0);
  const Eigen::Vector3d three(1.0, 1.0, 1.0);
  EXPECT_DIAGRAM_ERROR(blocks::Sine s(two, two, three, two),
                       "amplitude, frequency, phase and bias must have the same length, "
                       "got 2, 2, 3 and 2");
}

TEST(Sine, Registry) {
  auto block = make_block("Sine", {{"amplitude", {1.0, 2.0, 3.0}}, {"frequency", 2.0}});
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  h.set_time(0.4);
  const Eigen::VectorXd y = h.output(0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(y[c], (c + 1.0) * std::sin(0.8), 1e-15);

  auto defaults = make_block("Sine", Json::object());  // amplitude 1, 1 rad/s, phase 0, bias 0
  BlockHarness hd(*defaults);
  hd.set_time(0.5);
  EXPECT_NEAR(hd.output(0)[0], std::sin(0.5), 1e-15);

  auto biased = make_block("Sine", {{"bias", 3.0}, {"phase", 1.0}, {"width", 2}});
  BlockHarness hb(*biased);
  hb.set_time(0.25);
  EXPECT_NEAR(hb.output(0)[1], 3.0 + std::sin(1.25), 1e-15);

  EXPECT_DIAGRAM_ERROR(make_block("Sine", {{"amplitude", {1.0, 2.0}}, {"phase", {0.0, 1.0, 2.0}}}),
                       "test.json: /blocks/0/params/amplitude: expected 3 numbers, got 2");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Sine", Json({{"amplitude", 1.0}}));
}

TEST(Clock, OutputsTime) {
  blocks::Clock block;
  EXPECT_EQ(block.input_ports().size(), 0u);
  EXPECT_EQ(block.output_ports()[0].width, 1);
  EXPECT_FALSE(testing::has_feedthrough(block.output_ports()[0]));
  BlockHarness h(block);
  h.set_time(3.75);
  EXPECT_EQ(h.output(0)[0], 3.75);
  h.set_time(-0.5);
  EXPECT_EQ(h.output(0)[0], -0.5);
}

TEST(Clock, Registry) {
  auto block = make_block("Clock", Json::object());
  EXPECT_EQ(block->output_ports()[0].name, "y");
  EXPECT_DIAGRAM_ERROR(make_block("Clock", {{"bogus", 1}}),
                       "test.json: /blocks/0/params/bogus: unknown parameter 'bogus' for block "
                       "type Clock (it takes: none)");
}

}  // namespace
}  // namespace flotilla::sources_test

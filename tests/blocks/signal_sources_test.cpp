// Chirp and SignalGenerator: the waveforms against their closed forms, the chirp's
// instantaneous frequency, the square wave's and sawtooth's jumps as exact time events,
// their integrals through the Simulator, and the parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "blocks/generic/chirp.hpp"
#include "blocks/generic/signal_generator.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/source_diagram_util.hpp"

namespace flotilla::signal_sources_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

double output_at(BlockHarness& h, double t) {
  h.set_time(t);
  h.initial_modes();
  return h.output(0)[0];
}

// ---- Chirp ----

double chirp_phase(double f0, double f1, double T, double t) {
  return f0 * t + (f1 - f0) * t * t / (2.0 * T);
}

TEST(Chirp, MatchesTheClosedForm) {
  auto block = make_block(
      "Chirp",
      {{"initial_frequency", 0.5}, {"target_time", 10.0}, {"frequency_at_target_time", 3.0}});
  EXPECT_FALSE(block->output_ports()[0].direct_feedthrough());
  BlockHarness h(*block);
  for (double t : {0.0, 0.1, 1.0, 2.345, 7.5, 10.0, 14.2, 100.0})
    EXPECT_NEAR(output_at(h, t), std::sin(2 * kPi * chirp_phase(0.5, 3.0, 10.0, t)), 1e-12) << t;
  // Simulink's defaults: 0.1 Hz, 100 s, 1 Hz.
  auto defaults = make_block("Chirp", Json::object());
  BlockHarness d(*defaults);
  EXPECT_NEAR(output_at(d, 37.0), std::sin(2 * kPi * chirp_phase(0.1, 1.0, 100.0, 37.0)), 1e-12);
}

// The zeros of y are where the phase is a multiple of 1/2; their spacing is 1 / (2 f(t)) with
// the instantaneous frequency f(t) = f0 + (f1 - f0) t / T: f1 at the target time.
TEST(Chirp, InstantaneousFrequencyReachesTheTargetAtTheTargetTime) {
  const double f0 = 0.1, f1 = 1.0, T = 100.0;
  auto block = make_block("Chirp", Json::object());
  BlockHarness h(*block);
  // The first zero after t, by bisection on the block's output.
  const auto zero_after = [&](double t) {
    double a = t + 1e-3, b = a + 0.05;
    while (output_at(h, a) * output_at(h, b) > 0) a = b, b += 0.05;
    for (int i = 0; i < 200 && b - a > 1e-13; ++i) {
      const double m = 0.5 * (a + b);
      (output_at(h, a) * output_at(h, m) <= 0 ? b : a) = m;
    }
    return 0.5 * (a + b);
  };
  // At t = T the phase is 55: a zero exactly there.
  EXPECT_NEAR(output_at(h, T), 0.0, 1e-12);
  const double z1 = zero_after(T);
  const double z2 = zero_after(z1);
  EXPECT_NEAR(chirp_phase(f0, f1, T, z1), 55.5, 1e-9);
  // The frequency midway between two zeros is 1 / (2 spacing), exactly for a linear sweep.
  const double f_mid = f0 + (f1 - f0) * 0.5 * (z1 + z2) / T;
  EXPECT_NEAR(1.0 / (2.0 * (z2 - z1)), f_mid, 1e-9);
  EXPECT_NEAR(1.0 / (2.0 * (z1 - T)), f1 + (f1 - f0) * 0.5 * (z1 - T) / T, 1e-9);
}

TEST(Chirp, VectorParametersBroadcast) {
  auto block = make_block("Chirp", {{"initial_frequency", {0.0, 1.0}}, {"target_time", 2.0}});
  ASSERT_EQ(block->output_ports()[0].width, 2);
  BlockHarness h(*block);
  h.set_time(1.5);
  testing::expect_near(h.output(0),
                       vec({std::sin(2 * kPi * chirp_phase(0.0, 1.0, 2.0, 1.5)),
                            std::sin(2 * kPi * chirp_phase(1.0, 1.0, 2.0, 1.5))}),
                       1e-13);
}

TEST(Chirp, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(make_block("Chirp", {{"target_time", 0.0}}),
                       "target_time must be a positive number (seconds), got 0");
  EXPECT_DIAGRAM_ERROR(make_block("Chirp", {{"target_time", {1.0, -2.0}}}),
                       "target_time[1] must be a positive number (seconds), got -2");
  EXPECT_DIAGRAM_ERROR(blocks::Chirp(vec({kInf}), vec({1.0}), vec({1.0})),
                       "initial_frequency must be a finite number (Hz), got inf");
  EXPECT_DIAGRAM_ERROR(blocks::Chirp(vec({1.0}), vec({1.0}), vec({-kInf})),
                       "frequency_at_target_time must be a finite number (Hz)");
  EXPECT_DIAGRAM_ERROR(
      make_block("Chirp", {{"initial_frequency", {1.0, 2.0}}, {"target_time", {1.0, 2.0, 3.0}}}),
      "/initial_frequency: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("Chirp", {{"initial_frequency", "fast"}}), "initial_frequency");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Chirp", Json::object());
}

// ---- SignalGenerator ----

TEST(SignalGenerator, SineInRadiansPerSecondAndHertz) {
  auto rad = make_block("SignalGenerator", {{"amplitude", 2.0}, {"frequency", 3.0}});
  EXPECT_FALSE(rad->has_time_events());
  BlockHarness h(*rad);
  for (double t : {0.0, 0.3, 1.7, 12.0}) EXPECT_NEAR(output_at(h, t), 2 * std::sin(3 * t), 1e-12);
  auto hz = make_block("SignalGenerator", {{"frequency", 0.5}, {"units", "hertz"}});
  BlockHarness g(*hz);
  for (double t : {0.0, 0.3, 1.7, 12.0})
    EXPECT_NEAR(output_at(g, t), std::sin(2 * kPi * 0.5 * t), 1e-12);
}

TEST(SignalGenerator, SquareEdgesAreExactTimeEvents) {
  // 4 rad/s: the period pi / 2, edges every pi / 4.
  auto block = make_block("SignalGenerator",
                          {{"waveform", "square"}, {"amplitude", {1.5, -1.0}}, {"frequency", 4.0}});
  EXPECT_TRUE(block->has_time_events());
  BlockHarness h(*block);
  const double half = (2 * kPi / 4.0) / 2.0;
  h.set_time(0.0);
  h.initial_modes();
  EXPECT_EQ(h.output(0), vec({1.5, -1.0}));
  for (int m = 1; m <= 10000; ++m) {
    const double edge = h.next_time_event();
    ASSERT_EQ(edge, m * half) << m;  // from the counter: no drift
    h.set_time(edge);
    ASSERT_EQ(h.output(0)[0], m % 2 == 1 ? 1.5 : -1.5) << "before edge " << m;
    h.time_event();
    ASSERT_EQ(h.output(0)[0], m % 2 == 1 ? -1.5 : 1.5) << "after edge " << m;
  }
  // Started anywhere: A sign(sin(w t)), the upper level on [k P, k P + P/2).
  for (double t : {0.1, 0.9, 2.0, 100.3, -0.2})
    EXPECT_EQ(output_at(h, t), std::sin(4.0 * t) > 0 ? 1.5 : -1.5) << t;
  EXPECT_EQ(output_at(h, 3 * half), -1.5);  // on an edge: the value after it
  EXPECT_EQ(h.next_time_event(), 4 * half);
}

TEST(SignalGenerator, SawtoothRisesFromMinusAToAEachPeriod) {
  auto block = make_block(
      "SignalGenerator",
      {{"waveform", "sawtooth"}, {"amplitude", 2.0}, {"frequency", 0.5}, {"units", "hertz"}});
  BlockHarness h(*block);  // period 2 s
  EXPECT_EQ(output_at(h, 0.0), -2.0);
  EXPECT_EQ(output_at(h, 1.0), 0.0);
  EXPECT_EQ(output_at(h, 1.5), 1.0);
  EXPECT_EQ(output_at(h, 4.5), -1.0);
  EXPECT_EQ(h.next_time_event(), 6.0);
  h.set_time(6.0);
  EXPECT_EQ(h.output(0)[0], 2.0);  // the top, before the jump
  h.time_event();
  EXPECT_EQ(h.output(0)[0], -2.0);
  EXPECT_EQ(h.next_time_event(), 8.0);
}

TEST(SignalGenerator, RejectsBadParameters) {
  EXPECT_DIAGRAM_ERROR(
      make_block("SignalGenerator", {{"waveform", "triangle"}}),
      "/waveform: expected \"sine\", \"square\" or \"sawtooth\", got \"triangle\"");
  EXPECT_DIAGRAM_ERROR(make_block("SignalGenerator", {{"units", "rpm"}}),
                       "/units: expected \"rad_per_sec\" or \"hertz\", got \"rpm\"");
  EXPECT_DIAGRAM_ERROR(make_block("SignalGenerator", {{"frequency", 0.0}}),
                       "/frequency: expected a positive number, got 0");
  EXPECT_DIAGRAM_ERROR(make_block("SignalGenerator", {{"frequency", -1.0}}),
                       "/frequency: expected a positive number, got -1");
  EXPECT_DIAGRAM_ERROR(
      make_block("SignalGenerator", {{"waveform", "square"}, {"frequency", 1e-320}}),
      "frequency must be a positive number giving a finite period");
  EXPECT_DIAGRAM_ERROR(
      blocks::SignalGenerator(blocks::SignalGenerator::Waveform::kSine, vec({std::nan("")}), 1.0),
      "amplitude must be finite, got nan");
  EXPECT_DIAGRAM_ERROR(make_block("SignalGenerator", {{"amplitude", {1.0, 2.0}}, {"width", 3}}),
                       "amplitude");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("SignalGenerator", Json::object());
}

// The wave integrated by CVODE at default tolerances: the integrator stops at each jump.
testing::DiagramRun integrate(const std::string& waveform, double t_final) {
  const std::string dir = test::temp_dir("signal_generator");
  const Json diagram = {
      {"blocks",
       {{{"name", "wave"},
         {"type", "SignalGenerator"},
         {"params",
          {{"waveform", waveform}, {"amplitude", 2.0}, {"frequency", 1.0}, {"units", "hertz"}}}},
        {{"name", "int"}, {"type", "Integrator"}}}},
      {"connections", {{{"from", "wave.y"}, {"to", "int.u"}}}},
      {"log", {{"x", "int.y"}}},
      {"solver", {{"t_final", t_final}}}};
  return testing::run_diagram_file(testing::write_text(dir, waveform + ".json", diagram.dump()));
}

TEST(SignalGenerator, SquareWaveIntegralIsExact) {
  const testing::DiagramRun r = integrate("square", 2.3);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  // Two whole periods integrate to 0, then 2 * 0.3 on the upper level.
  EXPECT_NEAR(r.last("x"), 0.6, 1e-12);
  EXPECT_EQ(r.result.stats.time_events, 4);  // 0.5, 1, 1.5, 2
  const testing::DiagramRun odd = integrate("square", 2.8);
  EXPECT_NEAR(odd.last("x"), 1.0 - 0.6, 1e-12);  // 2 * 0.5 - 2 * 0.3
}

TEST(SignalGenerator, SawtoothIntegral) {
  const testing::DiagramRun r = integrate("sawtooth", 2.25);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  // Whole periods give 0; then the integral of 2 (2 s - 1) over [0, 0.25]: 2 (0.0625 - 0.25).
  // A ramp is no polynomial of degree 0 for BDF: within the default tolerances (rtol 1e-6,
  // atol 1e-8; measured 4.8e-8), not to roundoff as the square wave.
  EXPECT_NEAR(r.last("x"), -0.375, 2e-7);
}

}  // namespace
}  // namespace flotilla::signal_sources_test

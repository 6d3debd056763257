// The hand-fused baseline (bench/baseline/) is the same system as the diagram
// diagrams/paper/formation.json: the same states, initial state and right-hand side, and
// the same trajectories under the same solver settings and event loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/baseline/formation_baseline.hpp"
#include "framework/engine/signal_sink.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::bench::baseline_equivalence_test {
namespace {

using Baseline = FormationBaseline;

std::string formation_file() {
  return test::source_dir() + "/diagrams/paper/formation.json";
}
std::string model_file() {
  return test::source_dir() + "/models/cybership2.json";
}

// The blocks of a vessel subsystem with continuous state, and where the baseline keeps it.
struct StateBlock {
  const char* name;
  Baseline::Field field;
  int size;
};
constexpr StateBlock kStateBlocks[] = {
    {"disturbance", Baseline::kB, 3},  {"kinematics", Baseline::kEta, 3},
    {"kinetics", Baseline::kNu, 3},    {"filter", Baseline::kNuR, 3},
    {"weights", Baseline::kW, 84},     {"predictor", Baseline::kNuHat, 3},
    {"wdot_l2", Baseline::kWdotL2, 1}, {"nut_l2", Baseline::kNutL2, 1},
    {"z2_l2", Baseline::kZ2L2, 1},     {"tau_l2", Baseline::kTauL2, 1},
};

// For every baseline state, the index of the same state in the diagram's state vector,
// from the diagram's block state offsets. Fails the test unless it is a permutation.
std::vector<int> diagram_index(const System& system, int size) {
  std::vector<int> index(static_cast<std::size_t>(size), -1);
  for (int i = 0; i < Baseline::kVessels; ++i) {
    for (const StateBlock& sb : kStateBlocks) {
      const std::string name = "vessel" + std::to_string(i + 1) + "/" + sb.name;
      const int b = system.find_block(name);
      EXPECT_GE(b, 0) << name;
      if (b < 0) continue;
      const SystemBlock& block = system.blocks()[static_cast<std::size_t>(b)];
      EXPECT_EQ(block.block->continuous_state_size(), sb.size) << name;
      for (int k = 0; k < sb.size; ++k)
        index[static_cast<std::size_t>(Baseline::offset(i, sb.field) + k)] = block.state_offset + k;
    }
  }
  std::vector<int> sorted = index;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < size; ++k) EXPECT_EQ(sorted[static_cast<std::size_t>(k)], k);
  return index;
}

TEST(BaselineEquivalence, SameStatesAsTheDiagram) {
  const LoadedDiagram d = load_diagram(formation_file());
  const Baseline baseline(model_file());
  EXPECT_EQ(baseline.state_size(), d.system.state_size());
  EXPECT_EQ(baseline.state_size(), 515);
  diagram_index(d.system, baseline.state_size());  // every diagram state, once
  // Every diagram block with continuous state is one that the baseline covers.
  int covered = 0;
  for (const SystemBlock& sb : d.system.blocks())
    if (sb.block->continuous_state_size() > 0) covered += sb.block->continuous_state_size();
  EXPECT_EQ(covered, baseline.state_size());
}

// The diagram's state `x_diagram` in the baseline's layout.
std::vector<double> to_baseline(const std::vector<double>& x_diagram,
                                const std::vector<int>& index) {
  std::vector<double> x(index.size());
  for (std::size_t k = 0; k < index.size(); ++k)
    x[k] = x_diagram[static_cast<std::size_t>(index[k])];
  return x;
}

// One right-hand side of each at (t, x), the baseline holding the same noise sample as the
// diagram: every derivative agrees to round-off, for the two sum the same terms in a
// different order (measured: at most 4.4e-16 relative; at t0, 512 of the 515 derivatives
// are bit-identical, after 5 s 489).
void expect_same_rhs(Simulator& sim, Baseline& baseline, const System& system,
                     const std::vector<int>& index, double t,
                     const std::vector<double>& x_diagram) {
  const std::size_t n = index.size();
  const std::vector<double> x = to_baseline(x_diagram, index);
  std::vector<double> xdot(n);
  std::vector<double> xdot_diagram(n);
  ASSERT_EQ(baseline.rhs(t, x.data(), xdot.data()), 0);
  ASSERT_EQ(sim.evaluate_rhs(t, x_diagram.data(), xdot_diagram.data()), 0);
  auto tolerance = [](double expected) { return 1e-13 * std::max(1.0, std::fabs(expected)); };
  for (std::size_t k = 0; k < n; ++k) {
    const double expected = xdot_diagram[static_cast<std::size_t>(index[k])];
    EXPECT_NEAR(xdot[k], expected, tolerance(expected)) << "state " << k << " at t = " << t;
  }
  // nu_dot of (2), through the kinetics block's own state offset.
  for (int i = 0; i < Baseline::kVessels; ++i) {
    const int kinetics = system.find_block("vessel" + std::to_string(i + 1) + "/kinetics");
    ASSERT_GE(kinetics, 0);
    const int nu = system.blocks()[static_cast<std::size_t>(kinetics)].state_offset;
    for (int c = 0; c < 3; ++c) {
      const double expected = xdot_diagram[static_cast<std::size_t>(nu + c)];
      EXPECT_NE(expected, 0.0);  // the controller acts from t0
      EXPECT_NEAR(xdot[static_cast<std::size_t>(Baseline::offset(i, Baseline::kNu) + c)], expected,
                  tolerance(expected))
          << "nu_dot of vessel " << i + 1 << ", component " << c << " at t = " << t;
    }
  }
}

// x(t0) and the first right-hand side: the diagram's initialisation (filters at their
// input, predictors at nu, noise sample k = 0 held) against the baseline's.
TEST(BaselineEquivalence, InitialStateAndFirstRightHandSide) {
  const LoadedDiagram d = load_diagram(formation_file());
  Baseline baseline(model_file());
  const std::vector<int> index = diagram_index(d.system, baseline.state_size());

  // A run interrupted before its first step leaves the initialised state and outputs.
  Simulator sim(d.system, d.solver);
  MemorySink sink;
  std::atomic<bool> stop{true};
  RunOptions options;
  options.interrupt = &stop;
  ASSERT_EQ(sim.run(resolve_log(d.system, d.log), sink, options).status,
            RunResult::Status::kInterrupted);
  const std::vector<double> x_diagram = sim.state();

  const std::vector<double> x0 = baseline.initial_state();
  ASSERT_EQ(x0.size(), index.size());
  const std::vector<double> expected = to_baseline(x_diagram, index);
  for (std::size_t k = 0; k < x0.size(); ++k)  // the same arithmetic: equal to the last bit
    EXPECT_EQ(x0[k], expected[k]) << "state " << k;

  expect_same_rhs(sim, baseline, d.system, index, d.solver.start_time, x_diagram);
}

// The same after 5 s, where every state has moved (the weights, the disturbance, the
// quadratures): the diagram's state and held noise sample k = 50 (the hit at t = 5).
TEST(BaselineEquivalence, SameRightHandSideMidRun) {
  const LoadedDiagram d = load_diagram(formation_file());
  SolverSettings settings = d.solver;
  settings.final_time = settings.start_time + 5.0;
  Simulator sim(d.system, settings);
  MemorySink sink;
  ASSERT_EQ(sim.run(resolve_log(d.system, d.log), sink).status, RunResult::Status::kCompleted);

  Baseline baseline(model_file());
  baseline.hold_noise(50);
  const std::vector<int> index = diagram_index(d.system, baseline.state_size());
  expect_same_rhs(sim, baseline, d.system, index, settings.final_time, sim.state());
}

// The largest |baseline - diagram| of one signal over a run, and where it is.
struct Deviation {
  double max_abs = 0.0;
  int vessel = 0;
  std::size_t row = 0;
  void add(double baseline, double diagram, int i, std::size_t r) {
    const double d = std::fabs(baseline - diagram);
    if (!(d <= max_abs)) {  // NaN counts as the worst
      max_abs = d;
      vessel = i + 1;
      row = r;
    }
  }
};

// Tolerances. The baseline and the diagram integrate the same equations with the same
// settings and event loop; only the order of some floating-point operations differs, so
// their difference starts at round-off. Measured here (GCC 12, x86-64, Release): both take
// the same CVODE steps (11012 over these 20 s) and differ by at most 7e-14 in eta, 6e-13 in
// nu, 3e-10 N in tau and 1.3e-10 in wdot_L2 (over the full 70 s: 3e-13, 6e-12, 2e-9, 7e-10).
// That agreement is not guaranteed: a round-off difference may flip one of CVODE's discrete
// decisions (a step size, the order, a GMRES iteration count) on another compiler, CPU or
// build type, and the two runs then follow different step sequences and differ by up to the
// integration error that rtol 1e-6 / atol 1e-8 permits. That error, measured against an
// rtol 1e-10 / atol 1e-12 reference over these 20 s, is 3.0e-7 in eta, 6.4e-7 in nu,
// 1.6e-4 N in tau (the kinetic law (17) amplifies state errors by M / gamma_i1 and k_i2)
// and 2.7e-4 in wdot_L2; runs at rtol 0.9e-6 .. 1.1e-6 or with dense instead of Krylov
// Newton differ from the rtol 1e-6 run by 2e-8, 2.5e-7, 8e-5 and 6e-5. Two solutions that
// are each within that error differ by at most twice it; the tolerances are three times
// it, rounded up (units of the signals: m and rad, m/s and rad/s, N and N m).
constexpr double kEtaTolerance = 1e-6;
constexpr double kNuTolerance = 2e-6;
constexpr double kTauTolerance = 5e-4;
constexpr double kWdotTolerance = 1e-3;

// Runs the diagram (20 s of it, with the file's solver settings) and the baseline with
// the same settings, and compares eta, nu, tau and ||W_hat_dot||_L2 of every vessel on
// every output row.
TEST(BaselineEquivalence, SameTrajectoriesOnEveryRow) {
  const LoadedDiagram d = load_diagram(formation_file());
  SolverSettings settings = d.solver;            // BDF, krylov, rtol 1e-6, atol 1e-8, 0.01 s grid
  ASSERT_EQ(settings.relative_tolerance, 1e-6);  // what the tolerances above were measured at
  ASSERT_EQ(settings.absolute_tolerance, 1e-8);
  settings.final_time = settings.start_time + 20.0;

  Simulator sim(d.system, settings);
  MemorySink sink;
  const RunResult diagram = sim.run(resolve_log(d.system, d.log), sink);
  ASSERT_EQ(diagram.status, RunResult::Status::kCompleted) << diagram.message;

  Baseline baseline(model_file());
  std::vector<BaselineSample> samples;
  const RunStats stats = baseline.run(settings, &samples);

  // The same event loop: output rows, noise hits and re-initialisations.
  ASSERT_EQ(samples.size(), sink.times().size());
  EXPECT_EQ(samples.size(), 2001u);
  EXPECT_EQ(stats.output_rows, diagram.stats.output_rows);
  EXPECT_EQ(stats.discrete_hits, diagram.stats.discrete_hits);
  EXPECT_EQ(stats.discrete_hits, 201);
  EXPECT_EQ(stats.reinitializations, diagram.stats.reinitializations);
  EXPECT_GT(stats.steps, 0);
  EXPECT_GT(stats.rhs_evaluations, 0);

  const char* const kEta[3] = {"x", "y", "psi"};
  const char* const kNu[3] = {"u", "v", "r"};
  const char* const kTau[3] = {"_u", "_v", "_r"};
  Deviation eta[3], nu[3], tau[3], wdot;
  for (int i = 0; i < Baseline::kVessels; ++i) {
    const std::string v = std::to_string(i + 1);
    std::vector<double> eta_log[3], nu_log[3], tau_log[3];
    for (int c = 0; c < 3; ++c) {
      eta_log[c] = sink.column(kEta[c] + v);
      nu_log[c] = sink.column(kNu[c] + v);
      tau_log[c] = sink.column("tau" + v + kTau[c]);
    }
    const std::vector<double> wdot_log = sink.column("wdot_L2_" + v);
    for (std::size_t row = 0; row < samples.size(); ++row) {
      const BaselineSample& s = samples[row];
      ASSERT_EQ(s.t, sink.times()[row]) << "row " << row;
      for (int c = 0; c < 3; ++c) {
        eta[c].add(s.eta[i][c], eta_log[c][row], i, row);
        nu[c].add(s.nu[i][c], nu_log[c][row], i, row);
        tau[c].add(s.tau[i][c], tau_log[c][row], i, row);
      }
      wdot.add(s.wdot_l2[i], wdot_log[row], i, row);
    }
  }
  auto check = [&](const Deviation& dev, double tolerance, const std::string& what) {
    EXPECT_LE(dev.max_abs, tolerance)
        << what << " of vessel " << dev.vessel << " at t = " << sink.times()[dev.row];
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", dev.max_abs);
    ::testing::Test::RecordProperty("max_deviation_" + what, text);
  };
  for (int c = 0; c < 3; ++c) {
    check(eta[c], kEtaTolerance, kEta[c]);
    check(nu[c], kNuTolerance, kNu[c]);
    check(tau[c], kTauTolerance, std::string("tau") + kTau[c]);
  }
  check(wdot, kWdotTolerance, "wdot_L2");
}

}  // namespace
}  // namespace flotilla::bench::baseline_equivalence_test

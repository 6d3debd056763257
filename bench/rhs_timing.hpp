#pragma once
// The cost of one right-hand side of a built diagram, timed alone.
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/timing.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::bench {

// Seconds per right-hand side of `sim` near the state x, over `calls` calls.
inline double seconds_per_rhs(Simulator& sim, double t, std::vector<double> x, int calls) {
  std::vector<double> xdot(x.size());
  double sink = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) {
    x[static_cast<std::size_t>(k) % x.size()] += 1e-12;  // nothing can be hoisted out
    sim.evaluate_rhs(t, x.data(), xdot.data());
    sink += xdot[0];
  }
  const double seconds = seconds_since(start) / calls;
  if (sink == 0.123456789) std::printf(" ");  // keeps the results used
  return seconds;
}

}  // namespace flotilla::bench

#pragma once
// Small diagrams built in a block test and run through the Simulator (CVODE BDF) at tight
// tolerances, the log kept in memory: the "one Simulator run per block family" tests.
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::testing {

// Connects each {from, to} pair, in order.
inline void connect_all(DiagramBuilder& b,
                        const std::vector<std::pair<std::string, std::string>>& connections) {
  for (const auto& [from, to] : connections) b.connect(from, to);
}

// A run's log and result (one definition for every block test: source_diagram_util.hpp
// shares it).
struct DiagramRun {
  MemorySink sink;
  RunResult result;
  // The last logged value of `column`.
  double last(const std::string& column) const { return sink.column(column).back(); }
};

// Builds `b` and runs it from 0 to t_final (rtol 1e-11, atol 1e-12, a row every 0.05),
// logging `log` ({column, signal}).
inline DiagramRun run_tight(DiagramBuilder&& b, double t_final,
                            const std::vector<std::pair<std::string, std::string>>& log) {
  const System system = std::move(b).build();
  SolverSettings s;
  s.relative_tolerance = 1e-11;
  s.absolute_tolerance = 1e-12;
  s.final_time = t_final;
  s.output_interval = 0.05;
  Simulator sim(system, s);
  DiagramRun run;
  run.result = sim.run(resolve_log(system, log), run.sink);
  return run;
}

}  // namespace flotilla::testing

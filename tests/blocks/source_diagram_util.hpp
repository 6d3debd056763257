#pragma once
// Helpers for the source blocks' tests: files written into a temporary folder, and a
// diagram file loaded (as `flotilla run` does) and run by the Simulator, its log in memory.
#include <fstream>
#include <string>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/blocks/diagram_run_util.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::testing {

// Writes `text` to dir/name and returns the path.
inline std::string write_text(const std::string& dir, const std::string& name,
                              const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Loads the diagram file at `path` and runs it with its own solver settings.
inline DiagramRun run_diagram_file(const std::string& path) {
  const LoadedDiagram d = load_diagram(path);
  DiagramRun r;
  Simulator sim(d.system, d.solver);
  r.result = sim.run(resolve_log(d.system, d.log), r.sink, RunOptions{});
  return r;
}

}  // namespace flotilla::testing

#pragma once
// Runs a loaded diagram into a directory: DIR/signals.csv (the log, written as the run
// goes), DIR/run.json and DIR/metrics.json.
#include <string>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"

namespace flotilla {

// Runs and writes DIR/signals.csv and DIR/run.json (creating DIR), and DIR/metrics.json
// when the diagram defines metrics and the run completed (computed from the log in
// memory, the same numbers that signals.csv holds). A failed or interrupted run still
// writes the first two: the rows logged until then, and why it stopped.
RunResult run_to_directory(const LoadedDiagram& diagram, const SolverSettings& settings,
                           const std::string& directory, const RunOptions& options = {});

}  // namespace flotilla

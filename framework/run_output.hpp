#pragma once
// Runs a loaded diagram into a directory: DIR/signals.csv (the log, written as the
// run goes) and DIR/run.json (status, statistics, settings, resolved variants).
#include <string>

#include "framework/json_loader.hpp"
#include "framework/simulator.hpp"

namespace flotilla {

// Writes `text` to `path` through `path.partial`, moved into place when complete, so that
// a reader never sees half a file. Throws Error if it cannot.
void write_file_atomically(const std::string& path, const std::string& text);

// Builds the run.json document.
Json run_report(const LoadedDiagram& diagram, const SolverSettings& settings,
                const RunResult& result);

// Runs and writes DIR/signals.csv and DIR/run.json (creating DIR), and DIR/metrics.json
// when the diagram defines metrics and the run completed. A failed or interrupted run
// still writes the first two: the rows logged until then, and why it stopped.
RunResult run_to_directory(const LoadedDiagram& diagram, const SolverSettings& settings,
                           const std::string& directory, const RunOptions& options = {});

}  // namespace flotilla

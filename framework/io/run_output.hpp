#pragma once
// What a run writes: DIR/run.json (status, statistics, settings, resolved variants), and
// every output file written whole or not at all.
#include <string>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"

namespace flotilla {

// Writes `text` to `path` (replacing it), flushed and closed: throws Error naming the path
// and the reason (a full disk, say) if any of it fails.
void write_file(const std::string& path, const std::string& text);
// Writes `text` to `path` through `path.partial`, moved into place when complete, so that
// a reader never sees half a file. Throws Error if it cannot.
void write_file_atomically(const std::string& path, const std::string& text);
// The same for a JSON document (indented by 2, with a final line break).
void write_json_file(const std::string& path, const Json& value);
// Renames `from` to `to` (replacing it); throws Error naming both if it cannot.
void move_into_place(const std::string& from, const std::string& to);

// Builds the run.json document.
Json run_report(const LoadedDiagram& diagram, const SolverSettings& settings,
                const RunResult& result);

}  // namespace flotilla

#pragma once
// Formation diagrams of N vessels (docs/formations.md): a LeaderTrajectory block, N
// instances of diagrams/paper/subsystems/vessel.json wired by a communication graph
// (tree, chain or ring), the formation's offsets P_i on a circle or a grid, initial
// offsets delta_i drawn from a seed, and the log, solver and metrics sections of a
// runnable diagram. For five vessels, the default tree on the default circle is
// docs/scenario.md's graph and formation (only delta_i differ from diagrams/paper/formation.json).
// This header builds and writes the JSON document; it includes the spec (formation_spec.hpp)
// and the graph and offsets (formation_graph.hpp), so that callers need only this one.
#include <filesystem>
#include <string>

#include "framework/engine/params.hpp"
#include "generators/diagram_file.hpp"
#include "generators/formation_graph.hpp"
#include "generators/formation_spec.hpp"

namespace flotilla::generators {

// The diagram. Throws DiagramError for a bad spec (message names the field).
Json formation_diagram(const FormationSpec& spec);

// Writes formation_diagram(spec) to `file` (creating its directory), referencing
// `vessel_json` relative to file's directory (spec.vessel_subsystem is replaced).
// Throws DiagramError if vessel_json does not exist, Error if the file cannot be written.
void write_formation(const FormationSpec& spec, const std::filesystem::path& vessel_json,
                     const std::filesystem::path& file);

}  // namespace flotilla::generators

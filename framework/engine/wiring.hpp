#pragma once
// The first two stages of DiagramBuilder::build(): resolving each connection's
// "block.port" references to ports (checking widths and that no input is fed
// twice), then checking that every input is connected.
#include <vector>

#include "framework/engine/flat_diagram.hpp"

namespace flotilla {

// Stage 1: which output drives each input, from the connections in order (`names`: the
// entries' indices by name, as DiagramBuilder::add kept them). Throws DiagramError for an
// unknown block or port, a width mismatch or an input connected twice (at the first
// connection that does it). Inputs no connection reaches keep entry -1.
Drivers resolve_connections(const std::vector<DiagramEntry>& entries, const EntryNames& names,
                            const std::vector<DiagramConnection>& connections);

// Stage 2: throws DiagramError naming the first input (in the order of the entries and
// their ports) that no connection drives.
void check_unconnected_inputs(const std::vector<DiagramEntry>& entries, const Drivers& drivers);

}  // namespace flotilla

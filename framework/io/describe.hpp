#pragma once
// Human-readable views of a built diagram: `flotilla check` and `flotilla graph`.
#include <string>

#include "framework/io/loaded_diagram.hpp"

namespace flotilla {

// Blocks (type, ports, states, sample times), variants, execution order, solver.
std::string describe(const LoadedDiagram& diagram);

// Graphviz DOT: one node per leaf block, subsystems as clusters, one edge per connection
// (labelled with the ports and, for vectors, the width).
std::string to_dot(const LoadedDiagram& diagram);

}  // namespace flotilla

#pragma once
// What the Python API shows of a loaded diagram and of the block catalog, as JSON
// (python/flotilla/_diagram.py turns it into dicts and lists).
#include "framework/engine/params.hpp"
#include "framework/io/loaded_diagram.hpp"

namespace flotilla::python {

// name, description, file, blocks (each: name, type, origin, inputs with their sources,
// outputs, states, sample time), parameters, variants, solver (as run.json has it), log,
// metrics, plugins, conditions (as run.json records them).
Json diagram_info(const LoadedDiagram& diagram);

// Every registered block type: name, category, summary, plugin (its file, or null),
// inputs, outputs and params with their docs (what `flotilla blocks` prints).
Json block_catalog();

}  // namespace flotilla::python

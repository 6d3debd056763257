#pragma once
// Loads a JSON diagram file (docs/diagram-format.md; schema/diagram.schema.json):
// its parameters, blocks, subsystems (other files, with parameters bound per
// instance), variants, connections, log and solver sections, and builds it.
//
// Every error is a DiagramError located at the file and the JSON path of the offending
// value ("diagrams/a.json: /blocks/3/params/gain: ...", see DiagramError::location()),
// saying what was expected; an error inside a subsystem file also lists the instances
// through which that file was reached (DiagramError::instances()).
#include <string>

#include "framework/io/json_file.hpp"
#include "framework/io/loaded_diagram.hpp"

namespace flotilla {

LoadedDiagram load_diagram(const std::string& path, const LoadOptions& options = {});

// Loads a diagram from its JSON text as if it were the file `path` (which need not exist):
// errors are located at `path`, and subsystems, includes and plugins are found relative
// to its folder (the Python API's load_dict).
LoadedDiagram load_diagram_text(const std::string& text, const std::string& path,
                                const LoadOptions& options = {});

}  // namespace flotilla

#pragma once
// A diagram file as the loader reads it: JSON (json_file.hpp) whose top level is an object
// with a diagram's keys.
#include <string>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"

namespace flotilla {

// Throws DiagramError at `file` unless `root` is an object with only a diagram's keys.
void check_diagram_keys(const Json& root, const std::string& file);

// Reads a diagram file and checks its keys. A file that cannot be read is reported at
// `included_at` (the subsystem instance) when there is one.
Json read_diagram_file(const std::string& file, const SourceLocation* included_at = nullptr);

}  // namespace flotilla

#pragma once
// Reading JSON: diagram files and the files they include ({"$include"}), and values given
// on the command line. Documents nested deeper than a fixed limit are refused before
// parsing, so that no input can exhaust the stack; errors give the file, line and column.
#include <string>

#include "framework/engine/params.hpp"

namespace flotilla {

// Reads and parses a JSON file (nesting limited); DiagramError located at the file, with
// line and column in the message.
Json read_json_file(const std::string& path);

// Parses a command-line value: JSON if it parses ("3", "[1,2]"), else an expression ("2*pi").
Json parse_command_line_value(const std::string& text);

}  // namespace flotilla

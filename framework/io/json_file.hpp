#pragma once
// Reading JSON: diagram files and the files they include ({"$include"}), and values given
// on the command line. Only regular files of at most 64 MiB are read (user_files.hpp).
// Documents nested deeper than a fixed limit are refused before parsing, so that no input
// can exhaust the stack; an object with a key given twice is refused (nlohmann would keep
// the last); errors give the file, line and column.
#include <string>

#include "framework/engine/params.hpp"

namespace flotilla {

// Reads and parses a JSON file (nesting limited, no duplicate keys); DiagramError located at
// the file, with line and column in the message. `what` names the file's role ("diagram").
Json read_json_file(const std::string& path, const std::string& what = "JSON file");

// Parses JSON text as read_json_file parses a file's (the same limits and checks), with
// errors located at `path` (a file name for messages: the Python API's load_dict).
Json parse_json_text(const std::string& text, const std::string& path);

// The diagram file `relative` that `including_file` names (a subsystem, an $include; for
// the diagram a command names, `including_file` is ""): next to it, else in FLOTILLA_PATH
// (framework/engine/search_path.hpp). When it is nowhere and FLOTILLA_PATH is set, throws
// DiagramError at `at` saying where it looked; else returns the path next to it, for the
// read to report what is there.
std::string find_diagram_file(const std::string& including_file, const std::string& relative,
                              const SourceLocation& at);

// Parses a command-line value: JSON if it parses ("3", "[1,2]"), else an expression ("2*pi").
Json parse_command_line_value(const std::string& text);

}  // namespace flotilla

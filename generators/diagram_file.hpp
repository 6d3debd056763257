#pragma once
// Writing a generated diagram file: where its subsystem files are, as the file refers to
// them, and the text written whole or not at all.
#include <filesystem>
#include <string>

#include "framework/engine/params.hpp"

namespace flotilla::generators {

// `target`'s path as a file in `directory` refers to it (relative where one exists).
std::string relative_reference(const std::filesystem::path& target,
                               const std::filesystem::path& directory);

// The diagram as text: one line per block, connection, parameter, log column, metric.
std::string format_diagram(const Json& diagram);

// Writes `text` to `file` whole (through `file`.partial, renamed; a device such as
// /dev/stdout in place), creating its directory.
// Throws Error naming `who` ("formation") and the file if it cannot be written; a previous
// `file` is then kept.
void write_diagram_text(const std::string& text, const std::filesystem::path& file,
                        const std::string& who);

}  // namespace flotilla::generators

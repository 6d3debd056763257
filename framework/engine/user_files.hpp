#pragma once
// What Flotilla accepts from a user's path or a user's name.
//
// Files: every file read from a path a user gave (diagrams, subsystem and included files,
// sweep files, CSV logs read back) goes through read_regular_file, which accepts regular
// files only, of at most kMaxInputFileBytes: a FIFO would block for ever, a device
// (/dev/zero) or a huge file would be read until memory runs out, and a directory or a
// symlink loop deserves a better message than "not valid JSON".
//
// Names: every name that becomes part of a path (a compared variant choice becomes the
// folder DIR/<choice>/, a figure name the file figures/<name>.png) follows one rule,
// is_path_name, so that no name can leave the output folder ("../x", "/tmp/x"), write
// into it (".") or nest ("a/b").
#include <cstdint>
#include <string>

#include "framework/engine/error.hpp"

namespace flotilla {

// The largest file read from a user's path: 64 MiB, far above any diagram or log read back.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64ull * 1024 * 1024;

// What the path is when it is not a regular file ("is a directory", "is a character
// device", "does not exist", "is a symlink loop", ...); "" for a regular file.
std::string regular_file_problem(const std::string& path);

// The whole content of the regular file at `path`. Throws DiagramError located at the file
// saying what the path is instead ("is a directory", "is a FIFO", "is a character device",
// "is a symlink loop", "does not exist", "is N bytes, more than the limit of ..."), or that
// it contains a NUL character. `what` names the file's role in the message ("diagram").
std::string read_regular_file(const std::string& path, const std::string& what);

// The rule of names that become paths: 1 to 100 letters, digits, '_', '-' or '.', not
// starting with '.'.
inline constexpr std::size_t kMaxPathNameLength = 100;
inline constexpr const char* kPathNameRule =
    "a name that becomes a file or folder name is 1 to 100 ASCII letters, digits, '_', '-' or "
    "'.', not starting with '.'";
bool is_path_name(const std::string& name);

// `text` as a JSON string, quotes and escapes included ("\"a\\nb\""): control characters,
// NUL and invalid UTF-8 become visible in a message.
std::string quoted_for_message(const std::string& text);

// Throws DiagramError(at, "...") when `name` breaks the rule; `role` says what it names
// ("the variant choice", "the figure").
void check_path_name(const std::string& name, const std::string& role, const SourceLocation& at);

}  // namespace flotilla

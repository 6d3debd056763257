#pragma once
// The paths a command writes to (`run --out DIR`, `compare --out`, `sweep --out`,
// `graph -o FILE`), checked before any work: a folder must be a folder or creatable, a
// file must not be a folder. The errors name the option, the path, what it is and what
// was expected ("--out results.csv: the path is a regular file (expected a folder to
// write into)"), instead of a filesystem error deep in the run.
#include <string>

namespace flotilla {

// Checks that `path`, given as `option` ("--out"), can be the folder a command writes into:
// an existing folder in which a folder can be made, or a path whose missing folders can be
// made (they are made to try, and removed again). Throws Error otherwise: the path or one of
// its parents is a file, a symlink loop, or the file system refuses (read-only, /proc).
void check_output_folder(const std::string& path, const std::string& option);

// Checks that `path`, given as `option` ("-o"), can be a file written: not a folder, in an
// existing folder. Throws Error otherwise.
void check_output_file(const std::string& path, const std::string& option);

}  // namespace flotilla

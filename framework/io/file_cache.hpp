#pragma once
// What loading learns about files, so that each is found, read and checked once: the
// subsystem files a diagram names (a chain of 1000 masses names one file 1000 times), the
// documents parsed from them, and their canonical paths (the loader's include stack).
// One load keeps its own; a sweep shares one among its cases (LoadOptions::files), which
// then see the files as they were when the first case read them.
#include <string>
#include <unordered_map>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"

namespace flotilla {

class FileCache {
 public:
  // The file that `name` (a "subsystem" value) in `including_file` refers to
  // (find_diagram_file); `at` locates the instance for an error.
  const std::string& subsystem_path(const std::string& including_file, const std::string& name,
                                    const SourceLocation& at);
  // A diagram file's document, read and checked (read_diagram_file): the top-level file,
  // or a subsystem file included at `included_at` (where its read errors are located).
  const Json& document(const std::string& file, const SourceLocation* included_at = nullptr);
  // std::filesystem::weakly_canonical(file).
  const std::string& canonical_path(const std::string& file);

 private:
  // Node-based maps: the references handed out stay valid as they grow.
  std::unordered_map<std::string, std::string> paths_;  // by "including file\nname"
  std::unordered_map<std::string, Json> documents_;
  std::unordered_map<std::string, std::string> canonical_;
};

}  // namespace flotilla

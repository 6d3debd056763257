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
  // The subsystem file's document, read and checked as a diagram (read_diagram_file).
  const Json& subsystem_root(const std::string& file, const SourceLocation& at);
  // The top-level diagram file's document (read_diagram_file).
  const Json& diagram_root(const std::string& file);
  // std::filesystem::weakly_canonical(file).
  const std::string& canonical_path(const std::string& file);

 private:
  // Node-based maps: the references handed out stay valid as they grow.
  std::unordered_map<std::string, std::string> paths_;  // by "including file\nname"
  std::unordered_map<std::string, Json> roots_;         // subsystem files
  std::unordered_map<std::string, Json> diagrams_;      // top-level files
  std::unordered_map<std::string, std::string> canonical_;
};

}  // namespace flotilla

#include "framework/io/file_cache.hpp"

#include <filesystem>

#include "framework/io/diagram_file.hpp"
#include "framework/io/json_file.hpp"

namespace flotilla {

const std::string& FileCache::subsystem_path(const std::string& including_file,
                                             const std::string& name, const SourceLocation& at) {
  const std::string key = including_file + '\n' + name;
  auto it = paths_.find(key);
  if (it == paths_.end())
    it = paths_.emplace(key, find_diagram_file(including_file, name, at / "/subsystem")).first;
  return it->second;
}

const Json& FileCache::document(const std::string& file, const SourceLocation* included_at) {
  auto it = documents_.find(file);
  if (it == documents_.end())
    it = documents_.emplace(file, read_diagram_file(file, included_at)).first;
  return it->second;
}

const std::string& FileCache::canonical_path(const std::string& file) {
  auto it = canonical_.find(file);
  if (it == canonical_.end())
    it = canonical_.emplace(file, std::filesystem::weakly_canonical(file).string()).first;
  return it->second;
}

}  // namespace flotilla

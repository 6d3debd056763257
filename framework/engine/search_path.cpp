#include "framework/engine/search_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "framework/engine/format.hpp"

namespace flotilla {

namespace fs = std::filesystem;

std::vector<std::string> search_path_folders(const char* variable) {
  std::vector<std::string> folders;
  const char* value = std::getenv(variable);
  if (value == nullptr) return folders;
  const std::string text = value;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t colon = std::min(text.find(':', start), text.size());
    if (colon > start) folders.push_back(text.substr(start, colon - start));
    start = colon + 1;
  }
  return folders;
}

namespace {

bool path_exists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

}  // namespace

SearchResult find_on_search_path(const std::string& name, const std::string& folder,
                                 const char* variable) {
  SearchResult result;
  // The name as given when named from the working folder (a message then shows it as the
  // user wrote it).
  const fs::path here =
      folder.empty() ? fs::path(name) : (fs::path(folder) / name).lexically_normal();
  result.path = here.string();
  if (path_exists(here)) {
    result.found = true;
    return result;
  }
  if (fs::path(name).is_absolute()) {
    result.looked_in = "at that path";
    return result;
  }
  const std::vector<std::string> folders = search_path_folders(variable);
  for (const auto& f : folders) {
    const fs::path candidate = (fs::path(f) / name).lexically_normal();
    if (path_exists(candidate)) {
      result.path = candidate.string();
      result.found = true;
      return result;
    }
  }
  result.looked_in =
      "in " + (folder.empty() ? std::string("the working folder") : folder) +
      (folders.empty() ? ", and " + std::string(variable) + " is not set"
                       : ", then in " + std::string(variable) + ": " + join_or_none(folders, ", "));
  return result;
}

}  // namespace flotilla

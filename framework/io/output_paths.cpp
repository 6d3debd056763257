#include "framework/io/output_paths.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "framework/engine/error.hpp"

namespace flotilla {

namespace fs = std::filesystem;

namespace {

// What an existing path is ("a regular file"); errno's meaning when stat() fails.
std::string kind_of(const fs::path& p, bool& exists, bool& is_folder) {
  struct stat st;
  exists = ::stat(p.c_str(), &st) == 0;
  is_folder = exists && S_ISDIR(st.st_mode);
  if (!exists) {
    if (errno == ENOENT || errno == ENOTDIR) return "does not exist";
    if (errno == ELOOP) return "is a symlink loop";
    return std::string("cannot be examined (") + std::strerror(errno) + ")";
  }
  if (S_ISDIR(st.st_mode)) return "is a folder";
  if (S_ISREG(st.st_mode)) return "is a regular file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (named pipe)";
  if (S_ISCHR(st.st_mode)) return "is a character device";
  if (S_ISBLK(st.st_mode)) return "is a block device";
  if (S_ISSOCK(st.st_mode)) return "is a socket";
  return "is not a folder";
}

[[noreturn]] void refuse(const std::string& option, const std::string& path,
                         const std::string& problem, const char* expected) {
  throw Error(option + " " + path + ": " + problem + " (expected " + expected + ")");
}

// Makes `dir` (whose parent is a folder) and removes it again: whether the file system
// lets a folder be made there. Returns errno's meaning, or "" when it could. A folder that
// another process made meanwhile (the other MPI ranks of a sweep check the same --out at
// once) answers as well: it can be made.
std::string try_making(const fs::path& dir) {
  if (::mkdir(dir.c_str(), 0700) != 0) return errno == EEXIST ? "" : std::strerror(errno);
  ::rmdir(dir.c_str());
  return "";
}

}  // namespace

void check_output_folder(const std::string& path, const std::string& option) {
  constexpr const char* kExpected = "a folder to write into";
  if (path.empty()) refuse(option, "''", "an empty path", kExpected);
  bool exists = false, is_folder = false;
  const std::string kind = kind_of(path, exists, is_folder);
  if (exists && !is_folder) refuse(option, path, "the path " + kind, kExpected);
  if (!exists && kind != "does not exist") refuse(option, path, "the path " + kind, kExpected);
  // The nearest existing ancestor: a folder, in which the first missing folder can be made.
  fs::path probe =
      exists ? fs::path(path) / (".flotilla-probe-" + std::to_string(::getpid())) : fs::path(path);
  for (fs::path parent = probe.parent_path();; parent = parent.parent_path()) {
    const fs::path here = parent.empty() ? fs::path(".") : parent;
    bool parent_exists = false, parent_is_folder = false;
    const std::string parent_kind = kind_of(here, parent_exists, parent_is_folder);
    if (parent_exists && !parent_is_folder)
      refuse(option, path, here.string() + " " + parent_kind + ", so no folder can be made in it",
             kExpected);
    if (parent_exists) break;
    if (parent.empty() || parent == parent.root_path())
      refuse(option, path, here.string() + " " + parent_kind, kExpected);
    probe = parent;
  }
  const std::string why = try_making(probe);
  if (why.empty()) return;
  if (exists) refuse(option, path, "the folder is not writable (" + why + ")", kExpected);
  refuse(option, path, "the folder " + probe.string() + " cannot be made (" + why + ")", kExpected);
}

void check_output_file(const std::string& path, const std::string& option) {
  constexpr const char* kExpected = "a file to write, in an existing folder";
  if (path.empty()) refuse(option, "''", "an empty path", kExpected);
  bool exists = false, is_folder = false;
  const std::string kind = kind_of(path, exists, is_folder);
  if (is_folder) refuse(option, path, "the path " + kind, kExpected);
  if (exists) return;
  const fs::path parent = fs::path(path).parent_path();
  const fs::path here = parent.empty() ? fs::path(".") : parent;
  bool parent_exists = false, parent_is_folder = false;
  const std::string parent_kind = kind_of(here, parent_exists, parent_is_folder);
  if (!parent_is_folder) refuse(option, path, here.string() + " " + parent_kind, kExpected);
}

}  // namespace flotilla

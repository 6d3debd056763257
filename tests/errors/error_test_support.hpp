#pragma once
// Support for the error tests (tests/errors/): where the fixtures are, loading a
// diagram that must fail, checking what its message says, temporary directories,
// and running the flotilla command line in a child process.
//
// The fixtures are small files, one per case: tests/data/bad/<area>/<case>.json
// (tests/data/bad/parts/ holds the subsystem files that the cases include) and
// tests/data/good/ the diagrams that must load.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/io/json_loader.hpp"

namespace flotilla::error_tests {

namespace fs = std::filesystem;

inline std::string source_path(const std::string& relative) {
  return std::string(FLOTILLA_SOURCE_DIR) + "/" + relative;
}
inline std::string bad(const std::string& relative) {
  return source_path("tests/data/bad/" + relative);
}
inline std::string good(const std::string& relative) {
  return source_path("tests/data/good/" + relative);
}

// Loads `path`, which must fail with a flotilla::Error, and returns the message.
// Records a failure when the file loads or when another exception type escapes.
inline std::string load_error(const std::string& path, const LoadOptions& options = {}) {
  try {
    load_diagram(path, options);
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": threw " << typeid(e).name()
                  << ", which is not a flotilla::Error: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << path << ": loaded, but it should have been rejected";
  return "";
}

// Success when `message` contains every fragment; else the message and the missing ones.
inline ::testing::AssertionResult Mentions(const std::string& message,
                                           std::initializer_list<std::string> fragments) {
  std::string missing;
  for (const auto& fragment : fragments)
    if (message.find(fragment) == std::string::npos) missing += "\n  missing: " + fragment;
  if (missing.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the message\n  " << message << missing;
}

inline std::size_t count_of(const std::string& text, const std::string& fragment) {
  std::size_t n = 0;
  for (auto pos = text.find(fragment); pos != std::string::npos;
       pos = text.find(fragment, pos + fragment.size()))
    ++n;
  return n;
}

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

inline void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) ADD_FAILURE() << "cannot write " << path;
}

// A fresh directory under the system's temporary directory, removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ =
        fs::temp_directory_path() / ("flotilla-errors-" + tag + "-" + std::to_string(::getpid()) +
                                     "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// How a child process ended, and what it printed.
struct CommandResult {
  bool exited = false;  // WIFEXITED
  int exit_code = -1;   // WEXITSTATUS, when exited
  bool signaled = false;
  int signal = 0;
  std::string out;
  std::string err;

  // For assertion messages.
  std::string describe() const {
    std::string s = exited     ? "exit code " + std::to_string(exit_code)
                    : signaled ? "killed by signal " + std::to_string(signal)
                               : "ended abnormally";
    return s + "\n--- stderr:\n" + err + "--- stdout:\n" + out.substr(0, 2000);
  }
};

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs the flotilla executable with `args`, in `dir`, capturing its output in files there.
// With `timeout_seconds` > 0 it runs under timeout(1): a run that would block (reading a
// FIFO) is killed and ends with exit code 124 instead of hanging the test.
inline CommandResult run_flotilla(const std::vector<std::string>& args, const TempDir& dir,
                                  int timeout_seconds = 0) {
  static std::atomic<int> counter{0};
  const std::string id = std::to_string(counter++);
  const fs::path out = dir.path() / ("stdout-" + id + ".txt");
  const fs::path err = dir.path() / ("stderr-" + id + ".txt");
  std::string command =
      "cd " + shell_quote(dir.path().string()) + " && exec " +
      (timeout_seconds > 0 ? "timeout -s KILL " + std::to_string(timeout_seconds) + " " : "") +
      shell_quote(FLOTILLA_BINARY);
  for (const auto& a : args) command += " " + shell_quote(a);
  command += " >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  if (status != -1) {
    r.exited = WIFEXITED(status);
    if (r.exited) r.exit_code = WEXITSTATUS(status);
    r.signaled = WIFSIGNALED(status);
    if (r.signaled) r.signal = WTERMSIG(status);
  }
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// Every case file under tests/data/bad/ (not the included parts), sorted.
inline std::vector<std::string> bad_fixtures() {
  std::vector<std::string> out;
  const fs::path root = bad("");
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
    if (fs::relative(entry.path(), root).begin()->string() == "parts") continue;
    out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace flotilla::error_tests

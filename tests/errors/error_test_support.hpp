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
#include <cctype>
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

// Runs `wrapper` (commands that exec their arguments: "timeout 20 ", "") and the flotilla
// executable with `args`, in `dir`, capturing its output in files there.
inline CommandResult run_wrapped(const std::string& wrapper, const std::vector<std::string>& args,
                                 const TempDir& dir) {
  static std::atomic<int> counter{0};
  const std::string id = std::to_string(counter++);
  const fs::path out = dir.path() / ("stdout-" + id + ".txt");
  const fs::path err = dir.path() / ("stderr-" + id + ".txt");
  std::string command = "cd " + shell_quote(dir.path().string()) + " && exec " + wrapper +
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

// Runs the flotilla executable with `args`, in `dir`, capturing its output in files there.
// With `timeout_seconds` > 0 it runs under timeout(1): a run that would block (reading a
// FIFO) is killed and ends with exit code 124 instead of hanging the test.
inline CommandResult run_flotilla(const std::vector<std::string>& args, const TempDir& dir,
                                  int timeout_seconds = 0) {
  return run_wrapped(
      timeout_seconds > 0 ? "timeout -s KILL " + std::to_string(timeout_seconds) + " " : "", args,
      dir);
}

// Under AddressSanitizer (scripts/test.sh --sanitize) the binary's memory and time grow
// by its shadow memory, redzones and quarantine: the bounds scale with it.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr long kSanitizerFactor = 4;
#else
inline constexpr long kSanitizerFactor = 1;
#endif

struct BoundedRun {
  CommandResult result;
  long peak_kilobytes = -1;  // the child's maximum resident set size
};

// `flotilla args...` in `dir` under `timeout` (seconds) and /usr/bin/time (peak memory),
// so that a test can bound what a command takes where a limit is the point.
inline BoundedRun run_bounded(const std::vector<std::string>& args, const TempDir& dir,
                              int seconds = 60) {
  static std::atomic<int> counter{0};
  const fs::path rss = dir.path() / ("rss-" + std::to_string(counter++) + ".txt");
  BoundedRun r;
  r.result = run_wrapped("/usr/bin/time -f %M -o " + shell_quote(rss.string()) + " timeout " +
                             std::to_string(seconds * kSanitizerFactor) + " ",
                         args, dir);
  std::istringstream in(read_file(rss));
  std::string line;
  while (std::getline(in, line))  // the last line is %M (time may report a signal first)
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0])))
      r.peak_kilobytes = std::stol(line);
  return r;
}

// Success when `message` is as a user's terminal should see it: at most `max_bytes` long,
// valid UTF-8, no control character but a line break before the two spaces of a
// continuation line ("\n  in subsystem instance") or at the end; else what is wrong.
inline ::testing::AssertionResult CleanMessage(const std::string& message,
                                               std::size_t max_bytes = 2000) {
  if (message.size() > max_bytes)
    return ::testing::AssertionFailure() << "a message of " << message.size() << " bytes (over "
                                         << max_bytes << "): " << message.substr(0, 300) << "...";
  for (std::size_t i = 0; i < message.size();) {
    const auto c = static_cast<unsigned char>(message[i]);
    const bool line_break =
        c == '\n' && (i + 1 == message.size() || message.compare(i + 1, 2, "  ") == 0);
    if ((c < 0x20 && !line_break) || c == 0x7f)
      return ::testing::AssertionFailure()
             << "control character " << int(c) << " at byte " << i << " of: " << message;
    std::size_t n = c < 0x80                 ? 1
                    : c >= 0xc2 && c <= 0xdf ? 2
                    : c >= 0xe0 && c <= 0xef ? 3
                    : c >= 0xf0 && c <= 0xf4 ? 4
                                             : 0;
    if (n == 0 || i + n > message.size())
      return ::testing::AssertionFailure() << "invalid UTF-8 at byte " << i << " of: " << message;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(message[i + k]) & 0xc0) != 0x80)
        return ::testing::AssertionFailure() << "invalid UTF-8 at byte " << i << " of: " << message;
    i += n;
  }
  return ::testing::AssertionSuccess();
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

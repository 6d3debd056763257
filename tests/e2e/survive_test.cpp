// Outputs that survive: `kill -9`, SIGHUP, SIGTERM and SIGINT in the middle of `run`,
// `compare` and `sweep` leave the previous complete output in the folder byte for byte,
// and the new one marked partial (an interrupted run also says so in run.json.partial);
// the next complete run replaces the old files and leaves no partial ones. An --out in
// use is locked: a second run into it is refused, naming the folder and the lock, and the
// lock of a killed run is gone with it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/test_support.hpp"

namespace flotilla::test::survive_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Every regular file under `dir` (relative path -> bytes), the lock file left out.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == ".flotilla.lock") continue;
    files[fs::relative(entry.path(), dir).string()] = read_file(entry.path().string());
  }
  return files;
}

std::size_t file_size_or_zero(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  return ec ? 0 : static_cast<std::size_t>(size);
}

// The rows of a CSV log; a killed run may have written its last row only in part (the
// kernel took what the stream had buffered), so that row is dropped when `killed`.
std::size_t csv_rows(const std::string& path, bool killed) {
  std::string text = read_file(path);
  if (killed && !text.empty() && text.back() != '\n') text.erase(text.rfind('\n') + 1);
  const std::string whole = temp_dir("survive_rows") + "/rows.csv";
  std::ofstream(whole) << text;
  return read_csv(whole).rows();  // throws on a short row anywhere else
}

std::size_t lines_of(const std::string& path) {
  if (!fs::exists(path)) return 0;
  const std::string text = read_file(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A flotilla process started in the repository root, its output in files of `scratch`.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::string& scratch)
      : out_(scratch + "/child_out.txt"), err_(scratch + "/child_err.txt") {
    pid_ = ::fork();
    if (pid_ == 0) {
      if (::chdir(source_dir().c_str()) != 0) ::_exit(127);
      std::FILE* out = std::freopen(out_.c_str(), "w", stdout);
      std::FILE* err = std::freopen(err_.c_str(), "w", stderr);
      if (out == nullptr || err == nullptr) ::_exit(127);
      std::vector<std::string> all = {flotilla_binary()};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !ended_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Polls until `ready` holds; false if the process ended first (or after ten minutes, a
  // bound that only a hung test reaches).
  bool wait_for(const std::function<bool()>& ready) {
    for (int i = 0; i < 30000; ++i) {
      if (ready()) return true;
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        ended_ = true;
        status_ = status;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  // Sends `signal` and waits for the process to end; returns its wait status.
  int stop(int signal) {
    ::kill(pid_, signal);
    return wait();
  }
  int wait() {
    if (!ended_) {
      ::waitpid(pid_, &status_, 0);
      ended_ = true;
    }
    return status_;
  }
  std::string err() const { return read_file(err_); }

 private:
  std::string out_, err_;
  pid_t pid_ = -1;
  bool ended_ = false;
  int status_ = 0;
};

// Each command: a short complete run, a long one to interrupt (and when it is in the
// middle), a second complete run that differs from the first, and what the interrupted
// one must have left marked partial.
struct Command {
  std::string name;
  std::function<std::vector<std::string>(const std::string& out, bool long_run, double t)> args;
  std::function<bool(const std::string& out)> in_the_middle;
  std::function<void(const std::string& out, bool killed)> check_partial;
};

const char* const kLongRun[] = {"--max-rows", "1e10", "--max-log-bytes", "1e12"};

std::vector<std::string> with_long_run(std::vector<std::string> args, bool long_run) {
  if (long_run) args.insert(args.end(), std::begin(kLongRun), std::end(kLongRun));
  return args;
}

std::string sweep_file(const std::string& scratch) {
  const std::string path = scratch + "/amplitudes.json";
  std::ofstream(path) << R"({"diagram": ")" << source_dir()
                      << R"(/diagrams/examples/mass_spring_damper.json",
    "seeds": {"parameter": "force_amplitude", "count": 2, "first": 1},
    "solver": {"t_final": 1}, "metrics": ["x_final"]})";
  return path;
}

Command run_command() {
  return {"run",
          [](const std::string& out, bool long_run, double t) {
            return with_long_run({"run", "diagrams/examples/van_der_pol_stiff.json", "--t-final",
                                  long_run ? "1e7" : std::to_string(t), "--out", out},
                                 long_run);
          },
          [](const std::string& out) {
            return file_size_or_zero(out + "/signals.csv.partial") > 64 * 1024;
          },
          [](const std::string& out, bool killed) {
            EXPECT_GT(csv_rows(out + "/signals.csv.partial", killed), 256u);
            if (killed) {  // no time to say so
              EXPECT_FALSE(fs::exists(out + "/run.json.partial"));
              return;
            }
            const json report = json::parse(read_file(out + "/run.json.partial"));
            EXPECT_EQ(report["status"], "interrupted");
          }};
}

Command compare_command() {
  return {
      "compare",
      [](const std::string& out, bool long_run, double t) {
        return with_long_run(
            {"compare", "diagrams/examples/mass_spring_damper.json", "--variant", "force=step,sine",
             "--no-figures", "--t-final", long_run ? "1e7" : std::to_string(t), "--out", out},
            long_run);
      },
      [](const std::string& out) {
        return file_size_or_zero(out + "/step/signals.csv.partial") > 64 * 1024;
      },
      [](const std::string& out, bool killed) {
        EXPECT_GT(csv_rows(out + "/step/signals.csv.partial", killed), 256u);
        if (killed) return;
        const json report = json::parse(read_file(out + "/step/run.json.partial"));
        EXPECT_EQ(report["status"], "interrupted");
        EXPECT_NE(read_file(out + "/comparison.md.partial").find("interrupted"), std::string::npos);
        EXPECT_FALSE(fs::exists(out + "/sine/signals.csv.partial"));  // not started
      }};
}

Command sweep_command(const std::string& scratch) {
  const std::string file = sweep_file(scratch);
  return {"sweep",
          [file](const std::string& out, bool long_run, double t) {
            return std::vector<std::string>{"sweep",
                                            file,
                                            "--quiet",
                                            "--seeds",
                                            long_run ? "100000" : "2",
                                            "--t-final",
                                            std::to_string(t),
                                            "--out",
                                            out};
          },
          [](const std::string& out) { return lines_of(out + "/cases.rank0.partial.jsonl") >= 3; },
          [](const std::string& out, bool killed) {
            EXPECT_GE(lines_of(out + "/cases.rank0.partial.jsonl"), 3u);
            if (killed) {
              EXPECT_FALSE(fs::exists(out + "/sweep.json.partial"));
              return;
            }
            const json run = json::parse(read_file(out + "/sweep.json.partial"));
            EXPECT_EQ(run["status"], "interrupted");
            EXPECT_EQ(run["cases"], 100000);
            const long done = run["cases_done"].get<long>();
            EXPECT_GE(done, 3);
            EXPECT_EQ(lines_of(out + "/cases.csv.partial"), static_cast<std::size_t>(done) + 1);
          }};
}

// A short run of `command` to its end (horizon t), in this process's wait.
CommandResult run_complete(const Command& command, const std::string& out, double t) {
  std::string line;
  for (const auto& a : command.args(out, false, t)) line += " '" + a + "'";
  return run_flotilla(line);
}

struct Case {
  std::string command;
  int signal;
};

class Interrupted : public ::testing::TestWithParam<Case> {};

TEST_P(Interrupted, KeepsThePreviousCompleteOutputAndMarksTheNewOnePartial) {
  const Case& param = GetParam();
  const std::string scratch = temp_dir("survive_" + param.command + std::to_string(param.signal));
  const Command command = param.command == "run"       ? run_command()
                          : param.command == "compare" ? compare_command()
                                                       : sweep_command(scratch);
  const std::string out = scratch + "/out";
  const CommandResult first = run_complete(command, out, 1.0);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto before = snapshot(out);
  ASSERT_GE(before.size(), 2u);

  Child child(command.args(out, true, 1.0), scratch);
  ASSERT_TRUE(child.wait_for([&] { return command.in_the_middle(out); })) << child.err();
  const int status = child.stop(param.signal);
  const bool killed = param.signal == SIGKILL;
  if (killed) {
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  } else {
    ASSERT_TRUE(WIFEXITED(status)) << child.err();
    EXPECT_EQ(WEXITSTATUS(status), 2) << child.err();
  }
  // The previous complete output, byte for byte; every new file is marked partial.
  const auto after = snapshot(out);
  for (const auto& [name, bytes] : before) {
    ASSERT_TRUE(after.count(name)) << name << " is gone";
    EXPECT_EQ(after.at(name), bytes) << name << " changed";
  }
  for (const auto& [name, bytes] : after) {
    if (!before.count(name)) {
      EXPECT_NE(name.find(".partial"), std::string::npos) << name;
    }
  }
  command.check_partial(out, killed);

  // The next complete run takes the folder (no lock left by a killed run), replaces the
  // previous run's files and leaves nothing partial.
  const CommandResult next = run_complete(command, out, 2.0);
  ASSERT_EQ(next.exit_code, 0) << next.err;
  const auto replaced = snapshot(out);
  for (const auto& [name, bytes] : replaced)
    EXPECT_EQ(name.find(".partial"), std::string::npos) << name << " left behind";
  const std::string log = param.command == "run"       ? "signals.csv"
                          : param.command == "compare" ? "step/signals.csv"
                                                       : "cases.csv";
  ASSERT_TRUE(replaced.count(log));
  EXPECT_NE(replaced.at(log), before.at(log)) << log << " was not replaced";
}

std::vector<Case> every_case() {
  std::vector<Case> cases;
  for (const char* command : {"run", "compare", "sweep"})
    for (int signal : {SIGKILL, SIGHUP, SIGTERM, SIGINT}) cases.push_back({command, signal});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Survive, Interrupted, ::testing::ValuesIn(every_case()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           const char* name = info.param.signal == SIGKILL   ? "Kill"
                                              : info.param.signal == SIGHUP  ? "Hup"
                                              : info.param.signal == SIGTERM ? "Term"
                                                                             : "Int";
                           return info.param.command + name;
                         });

// While a run writes into a folder, a run, a comparison and a sweep into it are refused
// (exit code 2, naming the folder, the lock and the process holding it) and change none
// of its files.
TEST(OutputLock, ASecondRunIntoAFolderInUseIsRefused) {
  const std::string scratch = temp_dir("survive_lock");
  const std::string out = scratch + "/out";
  const Command run = run_command();
  Child child(run.args(out, true, 1.0), scratch);
  ASSERT_TRUE(child.wait_for([&] { return run.in_the_middle(out); })) << child.err();
  const std::vector<std::string> seconds = {
      "run diagrams/examples/mass_spring_damper.json --t-final 1 --out '" + out + "'",
      "compare diagrams/examples/mass_spring_damper.json --variant force=step,sine "
      "--no-figures --t-final 1 --out '" +
          out + "'",
      "sweep '" + sweep_file(scratch) + "' --quiet --out '" + out + "'"};
  for (const auto& second : seconds) {
    SCOPED_TRACE(second);
    const CommandResult r = run_flotilla(second);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("flotilla: error: output directory '" + out + "' is in use"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(out + "/.flotilla.lock"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(process "), std::string::npos) << r.err;
  }
  // The refused runs wrote nothing: the folder holds the running run's files only.
  std::vector<std::string> names;
  for (const auto& [name, bytes] : snapshot(out)) names.push_back(name);
  EXPECT_EQ(names, std::vector<std::string>{"signals.csv.partial"});
  const int status = child.stop(SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  // Once it has ended, the folder is free.
  const CommandResult after =
      run_flotilla("run diagrams/examples/mass_spring_damper.json --t-final 1 --out '" + out + "'");
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

// A choice's folder of a comparison that is running is locked too.
TEST(OutputLock, AChoiceFolderOfARunningComparisonIsRefused) {
  const std::string scratch = temp_dir("survive_lock_choice");
  const std::string out = scratch + "/out";
  const Command compare = compare_command();
  Child child(compare.args(out, true, 1.0), scratch);
  ASSERT_TRUE(child.wait_for([&] { return compare.in_the_middle(out); })) << child.err();
  const CommandResult r = run_flotilla(
      "run diagrams/examples/mass_spring_damper.json --t-final 1 --out '" + out + "/step'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(out + "/step/.flotilla.lock"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/step/signals.csv"));
  child.stop(SIGTERM);
}

}  // namespace
}  // namespace flotilla::test::survive_test

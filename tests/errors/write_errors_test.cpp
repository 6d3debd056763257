// Every write error is exit code 2 with the path (or "standard output"): each command
// that prints, with its standard output on a full device (/dev/full), `graph -o` and
// `formation --out` into one, an --out that is a file, and in-process the writers
// (CsvSink, write_file, write_file_atomically) on a full device.
#include <cstdlib>

#include "framework/io/csv_sink.hpp"
#include "framework/io/run_output.hpp"
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::write_errors_test {
namespace {

const std::string kMsd = "diagrams/examples/mass_spring_damper.json";

// Runs flotilla in the repository root with standard output into `stdout_path`.
CommandResult run_to(const std::string& arguments, const std::string& stdout_path,
                     const TempDir& dir) {
  const std::string err = dir.file("stderr.txt");
  const std::string command = "cd " + shell_quote(source_path("")) + " && " +
                              shell_quote(FLOTILLA_BINARY) + " " + arguments + " > " +
                              shell_quote(stdout_path) + " 2> " + shell_quote(err) + " < /dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exited = WIFEXITED(status);
  if (r.exited) r.exit_code = WEXITSTATUS(status);
  r.err = read_file(err);
  return r;
}

std::string sweep_file(const TempDir& dir) {
  const std::string path = dir.file("sweep.json");
  write_file(path, R"({"diagram": ")" + source_path(kMsd) +
                       R"(", "parameters": {"c": [0.2, 0.4]}, "solver": {"t_final": 1},
                          "metrics": ["x_final"]})");
  return path;
}

TEST(WriteErrors, EveryCommandThatPrintsFailsWhenStandardOutputIsFull) {
  TempDir dir("write-stdout");
  const std::vector<std::string> commands = {
      "check " + kMsd,
      "blocks",
      "blocks Gain",
      "graph " + kMsd,
      "run " + kMsd + " --t-final 1 --out " + shell_quote(dir.file("run")),
      "compare " + kMsd + " --variant force=step,sine --no-figures --t-final 1 --out " +
          shell_quote(dir.file("compare")),
      "sweep " + shell_quote(sweep_file(dir)) + " --quiet --out " + shell_quote(dir.file("sweep")),
      "formation --vessels 2 --out " + shell_quote(dir.file("formation.json")),
      "--help",
      "run --help"};
  for (const auto& command : commands) {
    SCOPED_TRACE(command);
    // Into a file it works (so the command does print), into /dev/full it must fail.
    const CommandResult ok = run_to(command, dir.file("stdout.txt"), dir);
    ASSERT_TRUE(ok.exited);
    EXPECT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_FALSE(read_file(dir.file("stdout.txt")).empty());
    const CommandResult full = run_to(command, "/dev/full", dir);
    ASSERT_TRUE(full.exited);
    EXPECT_EQ(full.exit_code, 2) << full.err;
    EXPECT_EQ(full.err.rfind("flotilla: error: cannot write to standard output", 0), 0u)
        << full.err;
  }
}

// What fails at the last flush says why.
TEST(WriteErrors, AShortOutputOnAFullDeviceSaysWhy) {
  TempDir dir("write-stdout-reason");
  const CommandResult r = run_to("check " + kMsd, "/dev/full", dir);
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "flotilla: error: cannot write to standard output: No space left on device\n");
}

TEST(WriteErrors, GraphAndFormationIntoAFullDeviceNameIt) {
  TempDir dir("write-files");
  for (const std::string& command :
       {"graph " + kMsd + " -o /dev/full", std::string("formation --vessels 2 --out /dev/full"),
        std::string("chain --masses 2 --out /dev/full")}) {
    SCOPED_TRACE(command);
    const CommandResult r = run_to(command, dir.file("stdout.txt"), dir);
    ASSERT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Mentions(r.err, {"cannot write '/dev/full'", "No space left on device"}));
  }
  // -o and --out write a device in place (no FILE.partial renamed over it).
  EXPECT_FALSE(fs::exists("/dev/full.partial"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(WriteErrors, AnOutputFolderThatIsAFileIsNamed) {
  TempDir dir("write-out-file");
  const std::string file = dir.file("taken");
  write_file(file, "not a folder\n");
  for (const std::string& command :
       {"run " + kMsd + " --t-final 1 --out " + file,
        "compare " + kMsd + " --variant force=step,sine --no-figures --t-final 1 --out " + file,
        "sweep " + sweep_file(dir) + " --quiet --out " + file}) {
    SCOPED_TRACE(command);
    const CommandResult r = run_to(command, dir.file("stdout.txt"), dir);
    ASSERT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Mentions(r.err, {"flotilla: error: --out " + file,
                                 "the path is a regular file (expected a folder to write into)"}));
  }
  EXPECT_EQ(read_file(file), "not a folder\n");
}

TEST(WriteErrors, TheWritersThrowNamingTheFileAndTheReason) {
  try {
    CsvSink csv("/dev/full");
    csv.begin({"x"});
    const double x = 1.0;
    for (int i = 0; i < 100000; ++i) csv.row(i, {&x, 1});
    csv.close();
    ADD_FAILURE() << "CsvSink wrote to /dev/full";
  } catch (const Error& e) {
    EXPECT_TRUE(Mentions(e.what(), {"cannot write '/dev/full'", "No space left on device"}));
  }
  try {
    flotilla::write_file("/dev/full", "text");
    ADD_FAILURE() << "write_file wrote to /dev/full";
  } catch (const Error& e) {
    EXPECT_TRUE(Mentions(e.what(), {"cannot write '/dev/full'", "No space left on device"}));
  }
  TempDir dir("write-atomic");
  const std::string missing = dir.file("no/such/folder/run.json");
  try {
    write_file_atomically(missing, "{}");
    ADD_FAILURE() << "write_file_atomically wrote into a missing folder";
  } catch (const Error& e) {
    EXPECT_TRUE(Mentions(e.what(), {"cannot write '" + missing + ".partial'"}));
  }
}

}  // namespace
}  // namespace flotilla::error_tests::write_errors_test

// Paths that are not regular files, names that would become paths outside the output
// folder, and things said twice: each is refused with exit code 2 and a message naming
// the file (or the option) and what is wrong. The special files (FIFOs, symlink loops, a
// sparse 2 GB file) are made here in a temporary folder; everything that could block if
// the code regressed (a FIFO) runs under a timeout.
#include <sys/stat.h>

#include "framework/engine/csv_table.hpp"
#include "framework/engine/user_files.hpp"
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::files_and_names_test {
namespace {

constexpr int kTimeout = 20;  // seconds; a blocked read ends the run, not the test suite

class FilesAndNames : public ::testing::Test {
 protected:
  CommandResult check(const std::string& path) {
    return run_flotilla({"check", path}, dir_, kTimeout);
  }
  static ::testing::AssertionResult FlotillaError(const CommandResult& r,
                                                  std::initializer_list<std::string> fragments) {
    if (!r.exited || r.exit_code != 2)
      return ::testing::AssertionFailure() << "expected exit code 2, got " << r.describe();
    if (r.err.rfind("flotilla: error: ", 0) != 0)
      return ::testing::AssertionFailure() << "stderr does not start with 'flotilla: error: ':\n"
                                           << r.err;
    return Mentions(r.err, fragments);
  }
  // A diagram in the temporary folder whose parameter k is {"$include": include}.
  std::string diagram_including(const std::string& include) {
    const std::string path = dir_.file("including.json");
    write_file(path, R"({"parameters": {"k": {"$include": ")" + include +
                         R"("}}, "blocks": [{"name": "c", "type": "Constant",
                         "params": {"value": "=k"}}], "log": {"c": "c.y"}})");
    return path;
  }
  // A diagram in the temporary folder with a subsystem instance of `subsystem`.
  std::string diagram_with_subsystem(const std::string& subsystem) {
    const std::string path = dir_.file("with_subsystem.json");
    write_file(path, R"({"blocks": [{"name": "p", "subsystem": ")" + subsystem + R"("}]})");
    return path;
  }
  std::string fifo(const std::string& name) {
    const std::string path = dir_.file(name);
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
    return path;
  }

  const std::string diagram_ = good("command_line.json");
  TempDir dir_{"files-names"};
};

// --- 1. Files that are not files -------------------------------------------------------

TEST_F(FilesAndNames, DiagramThatIsAFifoIsRefusedWithoutBlocking) {
  const std::string path = fifo("diagram.json");
  EXPECT_TRUE(FlotillaError(check(path), {path, "is a FIFO", "expected a regular file"}));
}

TEST_F(FilesAndNames, IncludedFileThatIsAFifoIsRefusedWithoutBlocking) {
  fifo("k.json");
  const std::string path = diagram_including("k.json");
  EXPECT_TRUE(FlotillaError(check(path), {path, "/parameters/k/$include", "k.json", "is a FIFO"}));
}

TEST_F(FilesAndNames, SubsystemFileThatIsAFifoIsRefusedWithoutBlocking) {
  fifo("plant.json");
  const std::string path = diagram_with_subsystem("plant.json");
  EXPECT_TRUE(FlotillaError(check(path), {path, "/blocks/0/subsystem", "plant.json", "is a FIFO"}));
}

TEST_F(FilesAndNames, SweepFileThatIsAFifoIsRefusedWithoutBlocking) {
  const std::string path = fifo("sweep.json");
  const CommandResult r = run_flotilla({"sweep", path, "--out", dir_.file("out")}, dir_, kTimeout);
  EXPECT_TRUE(FlotillaError(r, {path, "sweep file", "is a FIFO"}));
}

TEST_F(FilesAndNames, DiagramThatIsACharacterDevice) {
  EXPECT_TRUE(FlotillaError(check("/dev/zero"), {"/dev/zero", "is a character device"}));
  EXPECT_TRUE(FlotillaError(check("/dev/urandom"), {"/dev/urandom", "is a character device"}));
}

TEST_F(FilesAndNames, DiagramThatIsADirectory) {
  EXPECT_TRUE(FlotillaError(check(dir_.path().string()), {"is a directory"}));
  EXPECT_TRUE(FlotillaError(check(dir_.path().string() + "/"), {"is a directory"}));
}

TEST_F(FilesAndNames, DiagramThatIsASymlinkLoop) {
  fs::create_symlink(dir_.file("b.json"), dir_.file("a.json"));
  fs::create_symlink(dir_.file("a.json"), dir_.file("b.json"));
  EXPECT_TRUE(FlotillaError(check(dir_.file("a.json")), {dir_.file("a.json"), "symlink loop"}));
}

TEST_F(FilesAndNames, SubsystemThatIsASymlinkLoop) {
  fs::create_symlink(dir_.file("self.json"), dir_.file("self.json"));
  const std::string path = diagram_with_subsystem("self.json");
  EXPECT_TRUE(FlotillaError(check(path), {path, "/blocks/0/subsystem", "symlink loop"}));
}

TEST_F(FilesAndNames, DiagramThatIsADanglingSymlink) {
  fs::create_symlink(dir_.file("gone.json"), dir_.file("link.json"));
  EXPECT_TRUE(FlotillaError(check(dir_.file("link.json")),
                            {dir_.file("link.json"), "symlink to a file that does not exist"}));
}

TEST_F(FilesAndNames, DiagramThatDoesNotExist) {
  EXPECT_TRUE(FlotillaError(check(dir_.file("nothing.json")),
                            {dir_.file("nothing.json"), "does not exist"}));
}

TEST_F(FilesAndNames, DiagramLargerThanTheLimitIsNotRead) {
  const std::string path = dir_.file("huge.json");
  write_file(path, "{");
  fs::resize_file(path, 2147483648ull);  // sparse: no disk space used
  EXPECT_TRUE(FlotillaError(
      check(path), {path, "is 2147483648 bytes, more than the limit of 67108864 bytes (64 MiB)"}));
}

TEST_F(FilesAndNames, CsvReadBackThatIsNotARegularFile) {
  for (const std::string& path : {dir_.path().string(), std::string("/dev/zero")}) {
    try {
      read_csv_table(path);
      ADD_FAILURE() << path << " was read";
    } catch (const Error& e) {
      EXPECT_TRUE(Mentions(e.what(), {path, "CSV file", "expected a regular file"}));
    }
  }
}

TEST_F(FilesAndNames, ReadRegularFileReadsAProcFileWhoseSizeSaysZero) {
  // /proc files report size 0 but have content: they are read to the end.
  EXPECT_NE(read_regular_file("/proc/self/status", "test file").find("Name:"), std::string::npos);
}

// --- 2. Names that become paths --------------------------------------------------------

TEST_F(FilesAndNames, CompareRefusesChoicesThatAreNotNames) {
  for (const std::string& choice :
       std::vector<std::string>{"../escaped", "/tmp/escaped", ".", "..", "a/b", "step/", "a b",
                                "it's", "line\nbreak", "caf\xc3\xa9", std::string(101, 'c')}) {
    SCOPED_TRACE(choice);
    const CommandResult r =
        run_flotilla({"compare", diagram_, "--variant", "input=" + choice + ",step", "--out",
                      dir_.file("out"), "--no-figures"},
                     dir_);
    EXPECT_TRUE(FlotillaError(
        r, {"--variant input", "the variant choice", "1 to 100", "not starting with '.'"}));
    EXPECT_FALSE(fs::exists(dir_.path() / "escaped"));
    EXPECT_FALSE(fs::exists("/tmp/escaped/signals.csv"));
  }
}

TEST_F(FilesAndNames, EveryNamesFixtureStatesTheRuleOrTheNul) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(bad("names"))) {
    ++n;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    const std::string message = load_error(path);
    EXPECT_TRUE(Mentions(message, {path}));
    const bool rule = message.find("not starting with '.'") != std::string::npos;
    const bool nul = message.find("NUL character") != std::string::npos;
    EXPECT_TRUE(rule || nul) << message;
  }
  EXPECT_GE(n, 12);
}

TEST_F(FilesAndNames, SubsystemPathWithANulIsNotCutShort) {
  EXPECT_TRUE(Mentions(load_error(bad("names/subsystem_path_nul.json")),
                       {"/blocks/3/subsystem", "gain_through\\u0000.json", "NUL character"}));
}

// --- 3. Silent acceptance ----------------------------------------------------------------

TEST_F(FilesAndNames, DuplicateTopLevelKeyNamesLineColumnAndKey) {
  const std::string path = bad("duplicates/blocks_twice.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "line 4, column 3", "duplicate key \"blocks\"", "line 3, column 3"}));
}

TEST_F(FilesAndNames, DuplicateNestedKeyNamesItsObject) {
  const std::string path = bad("duplicates/param_value_twice.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/0/params", "line 3", "duplicate key \"value\""}));
  EXPECT_TRUE(Mentions(load_error(bad("duplicates/deep_in_variant.json")),
                       {"/variants/v/choices/a/blocks/0/params", "duplicate key \"value\""}));
  EXPECT_TRUE(Mentions(load_error(bad("duplicates/escaped_same_key.json")),
                       {"/blocks/0/params", "duplicate key \"value\""}));
}

TEST_F(FilesAndNames, DuplicateKeyInASubsystemOrIncludedFile) {
  EXPECT_TRUE(Mentions(
      load_error(bad("duplicates/in_subsystem_file.json")),
      {"/blocks/1/subsystem", "duplicate_key.json", "/parameters", "duplicate key \"k\""}));
  EXPECT_TRUE(Mentions(
      load_error(bad("duplicates/in_included_file.json")),
      {"/parameters/table/$include", "duplicate_key_value.json", "duplicate key \"gain\""}));
}

TEST_F(FilesAndNames, DuplicateKeyInACommandLineValue) {
  const CommandResult r =
      run_flotilla({"check", diagram_, "--param", R"(k={"a": 1, "a": 2})"}, dir_);
  EXPECT_TRUE(FlotillaError(r, {"--param k", "duplicate key \"a\""}));
}

TEST_F(FilesAndNames, LogColumnNamedTime) {
  const std::string path = bad("log/column_named_time.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/log/time", "'time' is implied"}));
}

TEST_F(FilesAndNames, CompareRefusesAChoiceGivenTwice) {
  const CommandResult r = run_flotilla({"compare", diagram_, "--variant", "input=step,sine,step",
                                        "--out", dir_.file("out"), "--no-figures"},
                                       dir_);
  EXPECT_TRUE(FlotillaError(r, {"--variant input", "'step' is given twice"}));
  EXPECT_FALSE(fs::exists(dir_.path() / "out" / "step"));
}

TEST_F(FilesAndNames, Rk4StepGivingTooManyStepsOnTheCommandLine) {
  const CommandResult r = run_flotilla(
      {"run", diagram_, "--out", dir_.file("out"), "--solver", "rk4", "--rk4-step", "1e-300"}, dir_,
      kTimeout);
  EXPECT_TRUE(
      FlotillaError(r, {"--rk4-step 1e-300", "rk4_step gives", "more than the limit of 1e+09"}));
}

TEST_F(FilesAndNames, Rk4StepGivingTooManyStepsInTheFile) {
  const std::string path = bad("solver/rk4_step_tiny.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "rk4_step", "more than the limit of 1e+09"}));
}

}  // namespace
}  // namespace flotilla::error_tests::files_and_names_test

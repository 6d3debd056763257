#pragma once
// Helpers shared by the end-to-end tests: running the flotilla binary, reading
// files and CSV logs, listing the diagrams of the repository.
#include <map>
#include <string>
#include <vector>

namespace flotilla::test {

// The repository root and the flotilla binary (from CMake).
std::string source_dir();
std::string flotilla_binary();

struct CommandResult {
  int exit_code = -1;      // the process's exit status; -1 if it did not exit normally
  bool signalled = false;  // killed by a signal (a crash)
  std::string out;
  std::string err;
};

// Runs `flotilla <arguments>` through the shell, capturing standard output and error.
CommandResult run_flotilla(const std::string& arguments);
// The same with `environment` ("FLOTILLA_PATH=/a FLOTILLA_PLUGIN_PATH=", through env(1));
// FLOTILLA_PATH and FLOTILLA_PLUGIN_PATH are unset unless it sets them.
CommandResult run_flotilla(const std::string& arguments, const std::string& environment);

// The path of diagrams/examples/<name>.json.
std::string example_diagram(const std::string& name);

// Whether mpirun is on PATH (the MPI sweep tests skip without it).
bool have_mpirun();

std::string read_file(const std::string& path);

// A CSV file with a header row, as columns of numbers.
struct Csv {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows() const;
  const std::vector<double>& at(const std::string& column) const;
};
Csv read_csv(const std::string& path);

// Every diagram file under diagrams/ (relative to the repository root), sorted; the
// files under a "subsystems" folder are used by others and are not run on their own; the
// files under a "studies" folder are sweep files, not diagrams (tests/e2e/studies_test.cpp).
std::vector<std::string> diagram_files(bool include_subsystems);

// A fresh, empty temporary directory.
std::string temp_dir(const std::string& name);

}  // namespace flotilla::test

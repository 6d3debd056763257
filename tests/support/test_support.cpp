#include "tests/support/test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace flotilla::test {

namespace fs = std::filesystem;

std::string source_dir() {
  return FLOTILLA_SOURCE_DIR;
}
std::string flotilla_binary() {
  return FLOTILLA_BINARY;
}

std::string example_diagram(const std::string& name) {
  return source_dir() + "/diagrams/examples/" + name + ".json";
}

bool have_mpirun() {
  return std::system("command -v mpirun > /dev/null 2>&1") == 0;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

// The folders temp_dir made in this process, removed when it exits.
struct TempDirs {
  std::vector<fs::path> made;
  ~TempDirs() {
    std::error_code ec;
    for (const auto& dir : made) fs::remove_all(dir, ec);
  }
};

}  // namespace

std::string temp_dir(const std::string& name) {
  static TempDirs dirs;
  // The process id keeps test runs apart that share /tmp (two checkouts, ctest -j).
  const fs::path dir =
      fs::temp_directory_path() / ("flotilla_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  dirs.made.push_back(dir);
  return dir.string();
}

CommandResult run_flotilla(const std::string& arguments) {
  return run_flotilla(arguments, "");
}

CommandResult run_flotilla(const std::string& arguments, const std::string& environment) {
  static int counter = 0;
  const std::string dir =
      temp_dir("cmd_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = dir + "/out.txt";
  const std::string err = dir + "/err.txt";
  const std::string cmd =
      "cd '" + source_dir() + "' && env -u FLOTILLA_PATH -u FLOTILLA_PLUGIN_PATH " + environment +
      " '" + flotilla_binary() + "' " + arguments + " > '" + out + "' 2> '" + err + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
    // The shell reports a child killed by a signal as 128 + signal.
    r.signalled = r.exit_code > 128;
  } else {
    r.signalled = true;
  }
  r.out = read_file(out);
  r.err = read_file(err);
  fs::remove_all(dir);
  return r;
}

std::size_t Csv::rows() const {
  return columns.empty() ? 0 : columns.begin()->second.size();
}

const std::vector<double>& Csv::at(const std::string& column) const {
  auto it = columns.find(column);
  if (it == columns.end()) throw std::out_of_range("no CSV column " + column);
  return it->second;
}

Csv read_csv(const std::string& path) {
  std::istringstream in(read_file(path));
  Csv csv;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty CSV");
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) csv.header.push_back(cell);
  for (const auto& h : csv.header) csv.columns[h];
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t j = 0;
    for (std::string cell; std::getline(row, cell, ','); ++j) {
      if (j >= csv.header.size()) throw std::runtime_error(path + ": row longer than header");
      csv.columns[csv.header[j]].push_back(std::stod(cell));
    }
    if (j != csv.header.size()) throw std::runtime_error(path + ": short row: " + line);
  }
  return csv;
}

std::vector<std::string> diagram_files(bool include_subsystems) {
  std::vector<std::string> out;
  const fs::path root = fs::path(source_dir()) / "diagrams";
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
    const std::string rel = fs::relative(entry.path(), source_dir()).string();
    if (!include_subsystems && rel.find("/subsystems/") != std::string::npos) continue;
    if (rel.find("/studies/") != std::string::npos) continue;  // sweep files (studies_test)
    out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace flotilla::test

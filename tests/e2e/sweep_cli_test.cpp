// `flotilla sweep` end to end: the four output files of a serial run, the same cases.csv
// from `mpirun -n 2`, the command-line overrides, and a bad sweep file (exit code 2, the
// message naming the file and the JSON path). No run leaves .partial files behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/closed_forms.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::test::sweep_cli_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::step_response;  // tests/support/closed_forms.hpp

std::string msd() {
  return source_dir() + "/diagrams/examples/mass_spring_damper.json";
}

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// The files of a directory, sorted.
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The four outputs and the lock file, which stays (framework/io/output_lock.hpp).
const std::vector<std::string> kOutputs = {".flotilla.lock", "cases.csv", "summary.json",
                                           "summary.md", "sweep.json"};

// Lines of cases.csv split at every comma: a quoted field with commas (a failure message)
// comes in pieces, of which the tests look at the first only.
std::vector<std::vector<std::string>> rows_of(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row(1);
  for (char c : text) {
    if (c == ',') {
      row.emplace_back();
    } else if (c == '\n') {
      rows.push_back(row);
      row.assign(1, "");
    } else {
      row.back() += c;
    }
  }
  return rows;
}

// `mpirun -n 2 flotilla ARGS` (Open MPI refuses root unless told; CI runs as root). Open MPI
// never frees what MPI_Init allocates (LeakSanitizer finds some 120 kB in libmpi, libopen-pal
// and their plug-ins, and aborts the rank at exit), so under the sanitizer build
// (scripts/test.sh --sanitize) the ranks run without leak detection; the serial runs keep it.
CommandResult run_mpi(const std::string& arguments, const std::string& scratch) {
  const std::string out = scratch + "/mpi_stdout.txt", err = scratch + "/mpi_stderr.txt";
  const std::string cmd = "cd '" + source_dir() +
                          "' && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                          "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" "
                          "mpirun -n 2 '" +
                          flotilla_binary() + "' " + arguments + " > '" + out + "' 2> '" + err +
                          "' < /dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

TEST(SweepCli, SerialRunWritesCasesSummaryAndRunFiles) {
  const std::string dir = temp_dir("sweep_cli_serial");
  const std::string sweep = write(dir + "/msd_sweep.json", R"({
    "diagram": ")" + msd() + R"(",
    "description": "damping and force",
    "variants": {"force": ["step", "sine"]},
    "parameters": {"c": [0.2, 0.4]},
    "solver": {"t_final": 2},
    "metrics": ["x_final", "x_peak"]
  })");
  const CommandResult r = run_flotilla("sweep " + sweep + " --out " + dir + "/out --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet: no line per case
  EXPECT_NE(r.out.find("4 cases, 0 failed, 1 process"), std::string::npos) << r.out;
  EXPECT_EQ(listing(dir + "/out"), kOutputs);  // and no .partial files

  const auto rows = rows_of(read_file(dir + "/out/cases.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"case", "status", "force", "c", "x_peak", "x_final",
                                               "message"}));
  const char* force[] = {"step", "step", "sine", "sine"};
  const double c[] = {0.2, 0.4, 0.2, 0.4};
  for (std::size_t i = 1; i < 5; ++i) {
    ASSERT_EQ(rows[i].size(), 7u);
    EXPECT_EQ(rows[i][0], std::to_string(i - 1));
    EXPECT_EQ(rows[i][1], "completed");
    EXPECT_EQ(rows[i][2], force[i - 1]);
    EXPECT_EQ(std::stod(rows[i][3]), c[i - 1]);
    EXPECT_EQ(rows[i][6], "");
  }
  // x(2) of the step force, to 1e-6 of F/k = 0.25.
  for (std::size_t i = 1; i < 3; ++i)
    EXPECT_NEAR(std::stod(rows[i][5]), step_response(2.0, 1.0, c[i - 1], 4.0, 1.0), 0.25e-6);

  const json summary = json::parse(read_file(dir + "/out/summary.json"));
  EXPECT_EQ(summary["sweep"], sweep);
  EXPECT_EQ(summary["diagram"], msd());
  ASSERT_EQ(summary["groups"].size(), 4u);
  EXPECT_EQ(summary["groups"][3]["group"], "force=sine c=0.4");
  EXPECT_EQ(summary["groups"][0]["metrics"]["x_final"]["mean"].get<double>(),
            std::stod(rows[1][5]));
  const std::string md = read_file(dir + "/out/summary.md");
  EXPECT_NE(md.find("damping and force"), std::string::npos) << md;
  EXPECT_NE(md.find("| force=step c=0.2 | 1 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("### x_peak"), std::string::npos) << md;
  const json run = json::parse(read_file(dir + "/out/sweep.json"));
  EXPECT_EQ(run["cases"], 4);
  EXPECT_EQ(run["failed"], 0);
  EXPECT_EQ(run["ranks"], 1);
  EXPECT_GT(run["steps"].get<long>(), 40);
}

// --seeds and --t-final override the file; without --quiet a line per case.
TEST(SweepCli, SeedsAndFinalTimeFromTheCommandLine) {
  const std::string dir = temp_dir("sweep_cli_overrides");
  const std::string sweep = write(dir + "/amplitudes.json", R"({
    "diagram": ")" + msd() + R"(",
    "parameters": {"c": [0.4]},
    "seeds": {"parameter": "force_amplitude", "count": 1, "first": 2},
    "solver": {"t_final": 10},
    "metrics": ["x_final"]
  })");
  const CommandResult r =
      run_flotilla("sweep " + sweep + " --seeds 2 --t-final 1.5 --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("flotilla sweep: case 1/2: c=0.4 force_amplitude=2 completed"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("flotilla sweep: case 2/2: c=0.4 force_amplitude=3 completed"),
            std::string::npos)
      << r.err;
  const auto rows = rows_of(read_file(dir + "/out/cases.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"case", "status", "c", "force_amplitude", "x_final",
                                               "message"}));
  for (std::size_t i = 1; i < 3; ++i) {
    const double amplitude = 1.0 + static_cast<double>(i);
    EXPECT_EQ(std::stod(rows[i][3]), amplitude);
    // x(1.5), not x(10), to 1e-6 of F/k.
    EXPECT_NEAR(std::stod(rows[i][4]), step_response(1.5, 1.0, 0.4, 4.0, amplitude),
                amplitude * 0.25e-6);
  }
  const json summary = json::parse(read_file(dir + "/out/summary.json"));
  ASSERT_EQ(summary["groups"].size(), 1u);
  EXPECT_EQ(summary["seeds"], 2);
  EXPECT_EQ(summary["groups"][0]["metrics"]["x_final"]["n"], 2);
  EXPECT_EQ(listing(dir + "/out"), kOutputs);
}

// x' = x^2 from x0 (escape at t = 1/x0): the case x0 = 1 fails within t_final = 2.
const char* kEscape = R"({
  "parameters": {"x0": 1.0},
  "blocks": [
    {"name": "x", "type": "Integrator", "params": {"initial_condition": "=x0"}},
    {"name": "square", "type": "Product", "params": {"inputs": 2}}
  ],
  "connections": [
    {"from": "x.y", "to": ["square.u1", "square.u2"]},
    {"from": "square.y", "to": "x.u"}
  ],
  "log": {"x": "x.y"},
  "solver": {"method": "bdf", "rtol": 1e-8, "atol": 1e-10, "t_final": 2.0, "output_interval": 0.01},
  "metrics": {"x_final": {"op": "final", "column": "x"}, "x_max": {"op": "max", "column": "x"}}
})";

TEST(SweepCli, MpirunWithTwoRanksWritesTheSerialCasesCsv) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed (scripts/setup.sh installs Open MPI)";
  const std::string dir = temp_dir("sweep_cli_mpi");
  write(dir + "/escape.json", kEscape);
  const std::string sweep = write(dir + "/escape_sweep.json", R"({
    "diagram": "escape.json",
    "parameters": {"x0": [0.25, 1, 0.1, 0.2, 0.3]}
  })");
  const CommandResult serial = run_flotilla("sweep " + sweep + " --out " + dir + "/serial");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  const CommandResult mpi = run_mpi("sweep " + sweep + " --out " + dir + "/mpi", dir);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  EXPECT_NE(serial.out.find("5 cases, 1 failed, 1 process"), std::string::npos) << serial.out;
  EXPECT_NE(mpi.out.find("5 cases, 1 failed, 2 ranks"), std::string::npos) << mpi.out;
  // Rank 1 ran the odd cases (the failed one among them), rank 0 the even ones.
  EXPECT_NE(mpi.err.find("case 2/5 (rank 1): x0=1 FAILED: solver failed at t = 0.99"),
            std::string::npos)
      << mpi.err;
  EXPECT_NE(mpi.err.find("case 4/5 (rank 1): x0=0.2 completed"), std::string::npos) << mpi.err;
  EXPECT_NE(mpi.err.find("case 5/5 (rank 0): x0=0.3 completed"), std::string::npos) << mpi.err;

  const std::string csv = read_file(dir + "/serial/cases.csv");
  EXPECT_EQ(read_file(dir + "/mpi/cases.csv"), csv);  // byte for byte
  EXPECT_EQ(read_file(dir + "/mpi/summary.json"), read_file(dir + "/serial/summary.json"));
  EXPECT_EQ(read_file(dir + "/mpi/summary.md"), read_file(dir + "/serial/summary.md"));
  // The cases are right, the failure recorded with its reason (quoted: it has commas).
  const auto rows = rows_of(csv);
  ASSERT_GE(rows.size(), 6u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"case", "status", "x0", "x_final", "x_max", "message"}));
  EXPECT_EQ(rows[2][1], "failed");
  EXPECT_EQ(rows[2][5].rfind("\"solver failed at t = 0.99", 0), 0u) << csv;
  for (const std::size_t i : {1, 3, 4, 5}) {
    ASSERT_EQ(rows[i][1], "completed") << csv;
    const double x0 = std::stod(rows[i][2]);
    const double exact = 1.0 / (1.0 / x0 - 2.0);
    EXPECT_NEAR(std::stod(rows[i][3]), exact, 1e-5 * exact) << "x0 = " << x0;
  }

  const json one = json::parse(read_file(dir + "/serial/sweep.json"));
  const json two = json::parse(read_file(dir + "/mpi/sweep.json"));
  EXPECT_EQ(one["ranks"], 1);
  EXPECT_EQ(two["ranks"], 2);
  for (const char* key : {"cases", "failed", "steps"}) EXPECT_EQ(one[key], two[key]) << key;
  EXPECT_EQ(two["cases"], 5);
  EXPECT_EQ(two["failed"], 1);
  // No rank left its progress file (cases.rank<K>.partial.jsonl) or a .partial output.
  EXPECT_EQ(listing(dir + "/serial"), kOutputs);
  EXPECT_EQ(listing(dir + "/mpi"), kOutputs);

  // Structure: the first case's sample time serves every rank (rank 1 runs only T = 0.1, yet
  // its cases fail as in one process).
  const std::string loop = write(dir + "/loop_sweep.json", R"({
    "diagram": ")" + source_dir() + R"(/diagrams/examples/sampled_data_loop.json",
    "parameters": {"T": [0.2, 0.1, 0.2, 0.1]}, "solver": {"t_final": 1}})");
  const CommandResult a = run_flotilla("sweep " + loop + " --quiet --out " + dir + "/loop1");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CommandResult b = run_mpi("sweep " + loop + " --quiet --out " + dir + "/loop2", dir);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string loop_csv = read_file(dir + "/loop1/cases.csv");
  EXPECT_EQ(read_file(dir + "/loop2/cases.csv"), loop_csv);
  const auto loop_rows = rows_of(loop_csv);
  ASSERT_EQ(loop_rows.size(), 5u) << loop_csv;
  EXPECT_EQ(loop_rows[2][1], "failed");
  EXPECT_EQ(loop_rows[4][1], "failed");
  EXPECT_EQ(loop_rows[3][1], "completed");
}

TEST(SweepCli, BadSweepFileExitsWith2NamingTheFileAndPath) {
  const std::string dir = temp_dir("sweep_cli_bad");
  const std::string sweep = write(dir + "/bad_sweep.json", R"({
    "diagram": ")" + msd() + R"(",
    "parameters": {"c": {"from": 0, "to": 1, "count": 3, "scale": "log"}}
  })");
  const CommandResult r = run_flotilla("sweep " + sweep + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(r.signalled);
  EXPECT_EQ(r.err, "flotilla: error: " + sweep +
                       ": /parameters/c: a log range needs from > 0 and to > 0\n");
  EXPECT_FALSE(fs::exists(dir + "/out"));  // nothing written

  // A sweep that does not fit its diagram: also before any case runs.
  const std::string unknown = write(dir + "/unknown_metric.json", R"({
    "diagram": ")" + msd() + R"(", "metrics": ["x_nope"]})");
  const CommandResult u = run_flotilla("sweep " + unknown + " --out " + dir + "/out2");
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_EQ(u.err.rfind("flotilla: error: " + unknown + ": /metrics: 'x_nope' is not a metric", 0),
            0u)
      << u.err;
  EXPECT_FALSE(fs::exists(dir + "/out2"));

  // Under mpirun every rank fails alike; rank 0 reports, once.
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed (scripts/setup.sh installs Open MPI)";
  const CommandResult m = run_mpi("sweep " + sweep + " --out " + dir + "/out3", dir);
  EXPECT_NE(m.exit_code, 0);
  const std::string message =
      "flotilla: error: " + sweep + ": /parameters/c: a log range needs from > 0 and to > 0\n";
  const auto first = m.err.find(message);
  ASSERT_NE(first, std::string::npos) << m.err;
  EXPECT_EQ(m.err.find(message, first + 1), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(dir + "/out3"));
}

}  // namespace
}  // namespace flotilla::test::sweep_cli_test

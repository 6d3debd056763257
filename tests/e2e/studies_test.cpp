// The sweep studies of diagrams/paper/studies, end to end on a short horizon: each runs
// through `flotilla sweep`, the seed study gives the same cases.csv under `mpirun -n 2`
// as in one process, and the predictor-gain study shows the paper's Remark 7.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_support.hpp"

namespace flotilla::studies_test {
namespace {

using test::have_mpirun;
using test::run_flotilla;

// cases.csv as text columns (status, variant choices and messages are not numbers); the
// messages of completed cases are empty, so no quoted field is split here.
struct Cases {
  std::map<std::string, std::vector<std::string>> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  std::vector<double> numbers(const std::string& column) const {
    std::vector<double> out;
    for (const std::string& cell : columns.at(column)) out.push_back(std::stod(cell));
    return out;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == ',')
      cells.emplace_back();
    else
      cells.back() += c;
  }
  return cells;
}

Cases read_cases(const std::string& path) {
  std::istringstream in(test::read_file(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  Cases cases;
  for (const auto& h : header) cases.columns[h];
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    for (std::size_t j = 0; j < header.size() && j < cells.size(); ++j)
      cases.columns[header[j]].push_back(cells[j]);
  }
  return cases;
}

std::string study(const std::string& name) {
  return test::source_dir() + "/diagrams/paper/studies/" + name + ".json";
}

struct StudyCase {
  const char* name;
  std::size_t cases;  // with --seeds 2
};

class Study : public ::testing::TestWithParam<StudyCase> {};

TEST_P(Study, RunsEveryCaseOnAShortHorizon) {
  const std::string out = test::temp_dir(std::string("study_") + GetParam().name);
  const test::CommandResult r = run_flotilla("sweep " + study(GetParam().name) +
                                             " --t-final 0.5 --seeds 2 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Cases cases = read_cases(out + "/cases.csv");
  ASSERT_EQ(cases.rows(), GetParam().cases);
  for (const std::string& status : cases.columns.at("status")) EXPECT_EQ(status, "completed");
  EXPECT_NE(r.out.find(std::to_string(GetParam().cases) + " cases, 0 failed"), std::string::npos)
      << r.out;
  // Every case completed with a finite, positive ||W_hat_dot_1||_L2.
  for (double v : cases.numbers("wdot_L2[vessel 1]")) EXPECT_GT(v, 0.0);
  EXPECT_TRUE(test::read_file(out + "/summary.md").find("wdot_L2[vessel 5]") != std::string::npos);
}

// seeds: 2 variants x 2 seeds; predictor_gain: 5 scales x 2 seeds; learning_rate:
// 2 variants x 4 rates x 2 seeds.
INSTANTIATE_TEST_SUITE_P(Paper, Study,
                         ::testing::Values(StudyCase{"seeds", 4}, StudyCase{"predictor_gain", 10},
                                           StudyCase{"learning_rate", 16}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SeedStudy, MpirunWithTwoRanksGivesTheSerialCasesCsv) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed (scripts/setup.sh installs Open MPI)";
  const std::string serial = test::temp_dir("seeds_serial");
  const std::string ranks = test::temp_dir("seeds_mpi");
  const std::string args = " sweep " + study("seeds") + " --t-final 1 --seeds 3 --quiet --out ";
  const test::CommandResult a = run_flotilla(args.substr(1) + serial);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // Open MPI refuses root unless told; CI runs as root. Open MPI never frees what MPI_Init
  // allocates, so the sanitized build's leak check is off for the ranks only.
  const std::string mpi =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" "
      "mpirun -n 2 " +
      test::flotilla_binary() + args + ranks + " > " + ranks + "/stdout.txt 2> " + ranks +
      "/stderr.txt";
  ASSERT_EQ(std::system(mpi.c_str()), 0) << test::read_file(ranks + "/stderr.txt");
  const std::string csv = test::read_file(serial + "/cases.csv");
  EXPECT_EQ(test::read_file(ranks + "/cases.csv"), csv);
  EXPECT_EQ(read_cases(serial + "/cases.csv").rows(), 6u);
  EXPECT_NE(test::read_file(ranks + "/sweep.json").find("\"ranks\": 2"), std::string::npos);
  EXPECT_NE(test::read_file(serial + "/sweep.json").find("\"ranks\": 1"), std::string::npos);
}

// Remark 7: with the same disturbance, a larger predictor gain h_i1 gives a smaller
// ||W_hat_dot_i||_L2 for every vessel (h_i1 = s * [516, 676, 55.2], s = 0 ... 2).
TEST(PredictorGainStudy, LargerGainLowersTheWeightRateNorm) {
  const std::string out = test::temp_dir("predictor_gain_remark7");
  const test::CommandResult r = run_flotilla("sweep " + study("predictor_gain") +
                                             " --t-final 2 --seeds 1 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Cases cases = read_cases(out + "/cases.csv");
  ASSERT_EQ(cases.rows(), 5u);
  const std::vector<double> scale = cases.numbers("h1_scale");
  for (std::size_t k = 1; k < scale.size(); ++k) ASSERT_GT(scale[k], scale[k - 1]);
  for (int vessel = 1; vessel <= 5; ++vessel) {
    const std::vector<double> w = cases.numbers("wdot_L2[vessel " + std::to_string(vessel) + "]");
    for (std::size_t k = 1; k < w.size(); ++k)
      EXPECT_LT(w[k], w[k - 1]) << "vessel " << vessel << ", scale " << scale[k];
  }
}

}  // namespace
}  // namespace flotilla::studies_test

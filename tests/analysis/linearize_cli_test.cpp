// `flotilla linearize` end to end: linearization.json's matrices, names and spectrum, the
// eigenvalues CSV, the sparse output (triplets and Matrix Market) of a large model, and the
// errors (exit code 2, the option and reference named, no output written).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/test_support.hpp"

namespace flotilla::linearize_cli_test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kMassSpringDamper = "diagrams/examples/mass_spring_damper.json";

TEST(LinearizeCli, WritesTheMatricesTheNamesAndTheSpectrum) {
  const std::string out = test::temp_dir("linearize_cli_msd");
  const auto r = test::run_flotilla("linearize " + test::source_dir() + "/" + kMassSpringDamper +
                                    " --inputs plant.force --outputs plant.position,plant.velocity"
                                    " --at 0,2.5 --figure --out " +
                                    out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("flotilla: linearized at t = 2.5: 2 states, 1 inputs, 2 outputs"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("-0.19999"), std::string::npos) << r.out;
  const json doc = json::parse(test::read_file(out + "/linearization.json"));
  EXPECT_EQ(doc["states"], json({"plant/dynamics[0]", "plant/dynamics[1]"}));
  EXPECT_EQ(doc["inputs"], json({"plant.force"}));
  EXPECT_EQ(doc["outputs"], json({"plant.position", "plant.velocity"}));
  ASSERT_EQ(doc["points"].size(), 2u);
  const json& p = doc["points"][1];
  EXPECT_EQ(p["time"], 2.5);
  EXPECT_EQ(p["A"]["format"], "dense");
  const double want_a[2][2] = {{0, 1}, {-4, -0.4}};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      EXPECT_NEAR(p["A"]["values"][i][j].get<double>(), want_a[i][j], 1e-8);
  EXPECT_NEAR(p["B"]["values"][1][0].get<double>(), 1.0, 1e-8);
  EXPECT_NEAR(p["C"]["values"][0][0].get<double>(), 1.0, 1e-8);
  EXPECT_EQ(p["D"]["nonzeros"], 0);
  const json& modes = p["spectrum"]["modes"];
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_NEAR(modes[0]["damping"].get<double>(), 0.1, 1e-8);
  EXPECT_NEAR(modes[0]["natural_frequency"].get<double>(), 2.0, 1e-8);
  EXPECT_NEAR(modes[0]["states"][0]["participation"].get<double>(), 0.5, 1e-8);
  std::istringstream csv(test::read_file(out + "/eigenvalues.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);  // a header, two points of two modes each
  EXPECT_EQ(lines[0], "point,time,real,imag,damping,natural_frequency,state,participation");
  EXPECT_EQ(lines[3].substr(0, 6), "2,2.5,");
  double real = 0, imag = 0;
  ASSERT_EQ(std::sscanf(lines[4].c_str(), "2,2.5,%lf,%lf,", &real, &imag), 2) << lines[4];
  EXPECT_NEAR(real, -0.2, 1e-8);
  EXPECT_NEAR(imag, -std::sqrt(3.96), 1e-8);
  EXPECT_NE(lines[4].find(",plant/dynamics[0],0.5"), std::string::npos) << lines[4];
  EXPECT_FALSE(fs::exists(out + "/A.mtx"));  // dense: no files
  EXPECT_EQ(test::read_file(out + "/spectrum.png").substr(1, 3), "PNG");
  EXPECT_NE(
      test::read_file(out + "/spectrum.gp").find("'eigenvalues.csv' using ($1 == 2 ? $3 : NaN):4"),
      std::string::npos);
}

// 515 states: A as triplets in the JSON and as A.mtx, the two agreeing.
TEST(LinearizeCli, ALargeModelIsWrittenSparseAsTripletsAndMatrixMarket) {
  const std::string out = test::temp_dir("linearize_cli_formation");
  const auto r = test::run_flotilla("linearize " + test::source_dir() +
                                    "/diagrams/paper/formation.json --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(test::read_file(out + "/linearization.json"));
  const json& a = doc["points"][0]["A"];
  EXPECT_EQ(a["format"], "triplets");
  EXPECT_EQ(a["file"], "A.mtx");
  const long nonzeros = a["nonzeros"].get<long>();
  ASSERT_EQ(a["values"].size(), static_cast<std::size_t>(nonzeros));
  std::istringstream mtx(test::read_file(out + "/A.mtx"));
  std::string line;
  std::getline(mtx, line);
  EXPECT_EQ(line, "%%MatrixMarket matrix coordinate real general");
  std::getline(mtx, line);  // the comment
  long rows = 0, columns = 0, entries = 0;
  mtx >> rows >> columns >> entries;
  EXPECT_EQ(rows, a["rows"].get<long>());
  EXPECT_EQ(columns, rows);
  EXPECT_EQ(entries, nonzeros);
  long i = 0, j = 0;
  double v = 0;
  mtx >> i >> j >> v;  // the first entry, one-based, as the first triplet
  EXPECT_EQ(i - 1, a["row_indices"][0].get<long>());
  EXPECT_EQ(j - 1, a["column_indices"][0].get<long>());
  EXPECT_EQ(v, a["values"][0].get<double>());
  EXPECT_FALSE(doc["points"][0].contains("state"));     // above the dense limit
  EXPECT_EQ(doc["points"][0]["B"]["format"], "dense");  // no inputs: 515 x 0
}

TEST(LinearizeCli, BadRequestsExitWithTwoAndWriteNothing) {
  const std::string diagram = test::source_dir() + "/" + kMassSpringDamper;
  const std::string out = test::temp_dir("linearize_cli_errors");
  const struct {
    std::string arguments;
    std::string message;
  } cases[] = {
      {"--inputs nope.y", "--inputs nope.y: signal 'nope.y': no block 'nope'"},
      {"--outputs plant.nope", "--outputs plant.nope:"},
      {"--at -1", "--at -1: expected a time from the start time 0 on"},
      {"--at 1e400", "--at"},
      {"--at abc", "--at"},
      {"--max-spectrum-block 0", "--max-spectrum-block"},
      // A subsystem's port that exists, indexed past its width: the index is the problem.
      {"--outputs plant.position[5]",
       "--outputs plant.position[5]: signal 'plant/position.y[5]': index out of range for a "
       "port of width 1"},
      {"--outputs plant.nothing[0]", "--outputs plant.nothing[0]: signal 'plant.nothing[0]'"},
      // A time too far for the run to it: named as the --at value, with the limit's option.
      {"--at 1e308",
       "--at 1e+308: the run from the start to this time is refused: 1e+308 gives inf output "
       "rows over [0, 1e+308]; at most 10000000 (--max-rows)"},
  };
  for (const auto& c : cases) {
    const auto r = test::run_flotilla("linearize " + diagram + " " + c.arguments + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << c.arguments;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << ": " << r.err;
    EXPECT_FALSE(fs::exists(out + "/linearization.json")) << c.arguments;
  }
  const auto missing = test::run_flotilla("linearize " + out + "/none.json --out " + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.json"), std::string::npos) << missing.err;
  const auto file_as_out =
      test::run_flotilla("linearize " + diagram + " --out " + diagram);  // a file
  EXPECT_EQ(file_as_out.exit_code, 2);
  EXPECT_NE(file_as_out.err.find("--out"), std::string::npos) << file_as_out.err;
}

// A later request that fails leaves the earlier complete output as it was.
TEST(LinearizeCli, AFailedRequestKeepsThePreviousOutput) {
  const std::string diagram = test::source_dir() + "/" + kMassSpringDamper;
  const std::string out = test::temp_dir("linearize_cli_keep");
  ASSERT_EQ(test::run_flotilla("linearize " + diagram + " --out " + out).exit_code, 0);
  const std::string before = test::read_file(out + "/linearization.json");
  EXPECT_EQ(test::run_flotilla("linearize " + diagram + " --at -5 --out " + out).exit_code, 2);
  EXPECT_EQ(test::read_file(out + "/linearization.json"), before);
}

}  // namespace
}  // namespace flotilla::linearize_cli_test

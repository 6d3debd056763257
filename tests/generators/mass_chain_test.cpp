// The mass chain generator (generators/mass_chain.hpp), `flotilla chain`, and
// diagrams/examples/mass_chain.json against the linear system's exact solution.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <filesystem>

#include "framework/engine/error.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "generators/mass_chain.hpp"
#include "tests/support/diagram_json.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::generators::mass_chain_test {
namespace {

namespace fs = std::filesystem;

fs::path mass_json() {
  return fs::path(test::source_dir()) / "diagrams/examples/subsystems/chain_mass.json";
}

// The chain as z' = A z + b sin t, z = (x_1..x_N, v_1..v_N), from z(0) = 0, solved exactly:
// z = z_p + z_h with the forced response z_p(t) = Im(w e^{it}), (iI - A) w = b, and the free
// response z_h(t) = V e^{Lambda t} V^{-1} (-z_p(0)) from A's eigen-decomposition.
class ChainSolution {
 public:
  ChainSolution(int n, double m, double k, double c) : n_(n) {
    const int size = 2 * n;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(size, size);
    for (int i = 0; i < n; ++i) {
      a(i, n + i) = 1.0;
      for (int j : {i - 1, i + 1}) {
        if (j < 0 || j >= n) continue;  // the wall: x = v = 0
        a(n + i, j) += k / m;
        a(n + i, n + j) += c / m;
      }
      a(n + i, i) -= 2.0 * k / m;
      a(n + i, n + i) -= 2.0 * c / m;
    }
    Eigen::VectorXcd b = Eigen::VectorXcd::Zero(size);
    b[n] = 1.0 / m;  // F_1 = sin t on the first mass
    const Eigen::MatrixXcd shifted =
        std::complex<double>(0.0, 1.0) * Eigen::MatrixXcd::Identity(size, size) -
        a.cast<std::complex<double>>();
    forced_ = shifted.partialPivLu().solve(b);
    const Eigen::EigenSolver<Eigen::MatrixXd> eigen(a);
    values_ = eigen.eigenvalues();
    vectors_ = eigen.eigenvectors();
    const Eigen::VectorXcd start = -forced_.imag().cast<std::complex<double>>();
    coefficients_ = vectors_.partialPivLu().solve(start);
  }

  // x_i(t), i from 1.
  double position(int i, double t) const {
    const std::complex<double> rotation = std::exp(std::complex<double>(0.0, t));
    const int row = i - 1;
    std::complex<double> free = 0.0;
    for (Eigen::Index j = 0; j < values_.size(); ++j)
      free += vectors_(row, j) * std::exp(values_[j] * t) * coefficients_[j];
    return (forced_[row] * rotation).imag() + free.real();
  }

 private:
  int n_;
  Eigen::VectorXcd forced_, values_, coefficients_;
  Eigen::MatrixXcd vectors_;
};

using test::block_named;  // tests/support/diagram_json.hpp

std::string driver_of(const Json& diagram, const std::string& input) {
  for (const Json& c : diagram["connections"])
    if (c["to"] == input) return c["from"].get<std::string>();
  return "";
}

TEST(MassChainGenerator, NeighboursAreWiredAndTheWallsCloseTheEnds) {
  MassChainSpec spec;
  spec.masses = 3;
  const Json d = mass_chain_diagram(spec);
  EXPECT_EQ(d["blocks"].size(), 5u);  // wall, push, m1..m3
  EXPECT_EQ(d["connections"].size(), 15u);
  EXPECT_EQ(driver_of(d, "m1.x_left"), "wall.y");
  EXPECT_EQ(driver_of(d, "m1.force"), "push.y");
  EXPECT_EQ(driver_of(d, "m2.x_left"), "m1.x");
  EXPECT_EQ(driver_of(d, "m2.v_right"), "m3.v");
  EXPECT_EQ(driver_of(d, "m2.force"), "wall.y");
  EXPECT_EQ(driver_of(d, "m3.x_right"), "wall.y");
  EXPECT_EQ(block_named(d, "m2")["params"]["k"], "=k");
  EXPECT_EQ(d["parameters"]["k"], 10.0);
  EXPECT_EQ(d["log"]["x3"], "m3.x");
  EXPECT_EQ(d["solver"]["linear_solver"], "klu");
}

TEST(MassChainGenerator, BadSpecificationsAreRejectedWithTheirValue) {
  const auto message = [](MassChainSpec spec) -> std::string {
    try {
      mass_chain_diagram(spec);
    } catch (const DiagramError& e) {
      return e.what();
    }
    return "accepted";
  };
  MassChainSpec spec;
  spec.masses = 0;
  EXPECT_EQ(message(spec), "chain: --masses must be an integer from 1 to 50000, got 0");
  spec.masses = kMaxChainMasses + 1;
  EXPECT_EQ(message(spec), "chain: --masses must be an integer from 1 to 50000, got 50001");
  spec.masses = 2;
  spec.mass = 0.0;
  EXPECT_EQ(message(spec), "chain: --mass must be a finite number > 0, got 0");
  spec.mass = 1.0;
  spec.stiffness = -1.0;
  EXPECT_EQ(message(spec), "chain: --stiffness must be a finite number >= 0, got -1");
  spec.stiffness = 1.0;
  spec.damping = std::nan("");
  EXPECT_EQ(message(spec).substr(0, 40), "chain: --damping must be a finite number");
  spec.damping = 1.0;
  spec.t_final = -2.0;
  EXPECT_EQ(message(spec), "chain: --t-final must be a finite number > 0, got -2");
  spec.t_final = 2e5;
  EXPECT_EQ(message(spec),
            "chain: --t-final must be at most 100000 (10^7 rows of the 0.01 s output grid), got "
            "2e+05");
  spec.t_final = 20.0;
  spec.linear_solver = "bogus";
  EXPECT_EQ(message(spec),
            "chain: --linear-solver: unknown linear solver 'bogus' (expected auto, dense, klu, "
            "krylov or none)");
}

// 12 blocks and 2 states per mass; the subsystem's ports cost nothing once built.
TEST(MassChainGenerator, WrittenChainsBuildTwelveBlocksAndTwoStatesPerMass) {
  const std::string dir = test::temp_dir("mass_chain_build");
  for (int n : {1, 7, 40}) {
    MassChainSpec spec;
    spec.masses = n;
    const std::string file = dir + "/chain" + std::to_string(n) + ".json";
    write_mass_chain(spec, mass_json(), file);
    const LoadedDiagram d = load_diagram(file);
    EXPECT_EQ(d.system.blocks().size(), static_cast<std::size_t>(generators::chain_block_count(n)))
        << n;
    EXPECT_EQ(d.system.state_size(), generators::kStatesPerMass * n);
  }
  EXPECT_THROW(write_mass_chain(MassChainSpec{.masses = 2}, dir, dir + "/x.json"), DiagramError);
}

// The example (10 masses, 20 s) against the exact solution: the worst error of x_1 and x_10
// over the 2001 rows is within 2e-5 of the response's scale (measured: 7.3e-6 of it), with
// rtol 1e-6 and atol 1e-8.
TEST(MassChainExample, PositionsMatchTheExactSolution) {
  const LoadedDiagram d = load_diagram(test::source_dir() + "/diagrams/examples/mass_chain.json");
  Simulator sim(d.system, d.solver);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(d.system, d.log), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  const ChainSolution exact(10, 1.0, 10.0, 1.0);
  const auto x1 = sink.column("x1");
  const auto x10 = sink.column("x10");
  ASSERT_EQ(x1.size(), 2001u);
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < x1.size(); ++i) {
    const double t = sink.times()[i];
    scale = std::max(scale, std::fabs(exact.position(1, t)));
    worst = std::max({worst, std::fabs(x1[i] - exact.position(1, t)),
                      std::fabs(x10[i] - exact.position(10, t))});
  }
  EXPECT_GT(scale, 0.01);
  EXPECT_LT(worst / scale, 2e-5);
  std::printf("mass_chain: largest |x - exact| = %.3g (scale %.3g)\n", worst, scale);
}

// The committed example is what `flotilla chain --masses 10` writes next to its subsystem.
TEST(MassChainExample, IsTheGeneratorsChainOfTen) {
  MassChainSpec spec;
  spec.masses = 10;
  const Json expected = mass_chain_diagram(spec);
  const Json committed =
      Json::parse(test::read_file(test::source_dir() + "/diagrams/examples/mass_chain.json"));
  EXPECT_EQ(committed, expected);
}

TEST(MassChainCli, WritesAChainThatFlotillaChecks) {
  const std::string file = test::temp_dir("mass_chain_cli") + "/chain5.json";
  const test::CommandResult r = test::run_flotilla(
      "chain --masses 5 --stiffness 4 --t-final 3 "
      "--mass-subsystem " +
      mass_json().string() + " --out " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + file + ": 5 masses, 62 blocks, 10 states"), std::string::npos)
      << r.out;
  const Json d = Json::parse(test::read_file(file));
  EXPECT_EQ(d["parameters"]["k"], 4.0);
  EXPECT_EQ(d["solver"]["t_final"], 3.0);
  const test::CommandResult check = test::run_flotilla("check " + file);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("62 blocks, 10 continuous states"), std::string::npos)
      << check.out.substr(0, 300);
}

TEST(MassChainCli, BadArgumentsExitWithCodeTwoAndSayWhy) {
  const std::string dir = test::temp_dir("mass_chain_cli_bad");
  const std::string subsystem = " --mass-subsystem " + mass_json().string();
  const test::CommandResult zero =
      test::run_flotilla("chain --masses 0" + subsystem + " --out " + dir + "/a.json");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.err.find("--masses must be an integer from 1 to 50000, got 0"), std::string::npos)
      << zero.err;
  EXPECT_FALSE(fs::exists(dir + "/a.json"));

  const test::CommandResult huge =
      test::run_flotilla("chain --masses 99999999999" + subsystem + " --out " + dir + "/b.json");
  EXPECT_EQ(huge.exit_code, 2) << huge.err;
  EXPECT_FALSE(fs::exists(dir + "/b.json"));

  const test::CommandResult missing =
      test::run_flotilla("chain --masses 5 --mass-subsystem no/mass.json --out " + dir + "/c.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("the mass subsystem file 'no/mass.json' is not a file"),
            std::string::npos)
      << missing.err;

  const test::CommandResult into_directory =
      test::run_flotilla("chain --masses 5" + subsystem + " --out " + dir);
  EXPECT_EQ(into_directory.exit_code, 2);
  EXPECT_NE(into_directory.err.find("--out"), std::string::npos) << into_directory.err;

  const test::CommandResult solver = test::run_flotilla("chain --masses 5 --linear-solver bogus" +
                                                        subsystem + " --out " + dir + "/e.json");
  EXPECT_EQ(solver.exit_code, 2);
  EXPECT_NE(solver.err.find("unknown linear solver 'bogus'"), std::string::npos) << solver.err;
  EXPECT_FALSE(fs::exists(dir + "/e.json"));

  // The values are checked before the subsystem file is looked for.
  const test::CommandResult both =
      test::run_flotilla("chain --masses 0 --mass-subsystem no/mass.json --out " + dir + "/f.json");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--masses must be"), std::string::npos) << both.err;

  const test::CommandResult negative =
      test::run_flotilla("chain --masses 5 --damping -3" + subsystem + " --out " + dir + "/d.json");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("--damping must be a finite number >= 0, got -3"), std::string::npos)
      << negative.err;
}

}  // namespace
}  // namespace flotilla::generators::mass_chain_test

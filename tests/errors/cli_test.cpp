// The flotilla command line on bad arguments and bad input: each ends with exit
// code 2 (never a crash or a signal) and says what was wrong on stderr.
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::cli_test {
namespace {

class CliExitCodes : public ::testing::Test {
 protected:
  // `flotilla run <diagram> --out <temp>/out <extra...>`.
  CommandResult run(const std::string& diagram, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"run", diagram, "--out", dir_.file("out")};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_flotilla(args, dir_);
  }
  // Checks that the command failed cleanly with code 2 and an error line on stderr.
  static ::testing::AssertionResult FailedWith2(const CommandResult& r) {
    if (!r.exited || r.exit_code != 2)
      return ::testing::AssertionFailure() << "expected exit code 2, got " << r.describe();
    return ::testing::AssertionSuccess();
  }
  static ::testing::AssertionResult FlotillaError(const CommandResult& r,
                                                  std::initializer_list<std::string> fragments) {
    if (auto ok = FailedWith2(r); !ok) return ok;
    if (r.err.rfind("flotilla: error: ", 0) != 0)
      return ::testing::AssertionFailure() << "stderr does not start with 'flotilla: error: ':\n"
                                           << r.err;
    return Mentions(r.err, fragments);
  }

  const std::string diagram_ = good("command_line.json");
  TempDir dir_{"cli"};
};

TEST_F(CliExitCodes, GoodDiagramRuns) {
  const CommandResult r = run(diagram_);
  ASSERT_TRUE(r.exited) << r.describe();
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_TRUE(fs::exists(dir_.path() / "out" / "signals.csv"));
}

TEST_F(CliExitCodes, ParamNamingNoParameter) {
  EXPECT_TRUE(
      FlotillaError(run(diagram_, {"--param", "gain=2"}),
                    {diagram_, "--param gain", "no parameter 'gain'", "its parameters: k"}));
}

TEST_F(CliExitCodes, ParamWithoutEquals) {
  EXPECT_TRUE(FlotillaError(run(diagram_, {"--param", "k"}), {"--param k", "expected name=value"}));
}

TEST_F(CliExitCodes, ParamWithAnEmptyValue) {
  EXPECT_TRUE(
      FlotillaError(run(diagram_, {"--param", "k="}), {"--param k=", "expected name=value"}));
}

TEST_F(CliExitCodes, ParamGivenTwice) {
  EXPECT_TRUE(
      FlotillaError(run(diagram_, {"--param", "k=1", "--param", "k=2"}), {"--param k", "twice"}));
}

TEST_F(CliExitCodes, ParamExpressionWithAnUnknownName) {
  EXPECT_TRUE(FlotillaError(run(diagram_, {"--param", "k=2*foo"}), {diagram_, "'foo'"}));
}

TEST_F(CliExitCodes, ParamNumberTooLargeForADouble) {
  EXPECT_TRUE(FlotillaError(run(diagram_, {"--param", "k=1e999"}), {"k", "1e999"}));
}

TEST_F(CliExitCodes, VariantWithAnUnknownName) {
  EXPECT_TRUE(
      FlotillaError(run(diagram_, {"--variant", "force=sine"}),
                    {diagram_, "--variant force=sine", "no variant 'force'", "input (step|sine)"}));
}

TEST_F(CliExitCodes, VariantWithAnUnknownChoice) {
  EXPECT_TRUE(
      FlotillaError(run(diagram_, {"--variant", "input=ramp"}),
                    {diagram_, "--variant input=ramp", "no choice 'ramp'", "choices: step, sine"}));
}

TEST_F(CliExitCodes, VariantWithoutEquals) {
  EXPECT_TRUE(FlotillaError(run(diagram_, {"--variant", "input"}),
                            {"--variant input", "expected name=value"}));
}

TEST_F(CliExitCodes, NegativeRtol) {
  EXPECT_TRUE(FlotillaError(run(diagram_, {"--rtol", "-1"}),
                            {"command line", "rtol must be a positive number"}));
}

TEST_F(CliExitCodes, ZeroFinalTime) {
  EXPECT_TRUE(FlotillaError(run(diagram_, {"--t-final", "0"}),
                            {"command line", "t_final", "greater than t_start"}));
}

TEST_F(CliExitCodes, ZeroOutputInterval) {
  EXPECT_TRUE(FlotillaError(run(diagram_, {"--output-interval", "0"}),
                            {"command line", "output_interval must be a positive number"}));
}

TEST_F(CliExitCodes, MissingDiagramFile) {
  const std::string missing = dir_.file("no_such_diagram.json");
  EXPECT_TRUE(FlotillaError(run(missing), {missing, "does not exist"}));
}

TEST_F(CliExitCodes, LogEntryNamingAnUnknownSignal) {
  const auto path = bad("log/unknown_signal.json");
  EXPECT_TRUE(FlotillaError(run(path), {path, "/log/x", "no block 'gain'"}));
  EXPECT_FALSE(fs::exists(dir_.path() / "out" / "signals.csv"));
}

// Errors in the command's syntax are CLI11's: its message, then the --help hint.
TEST_F(CliExitCodes, UnknownSubcommand) {
  const CommandResult r = run_flotilla({"simulate", diagram_}, dir_);
  EXPECT_TRUE(FailedWith2(r));
  EXPECT_TRUE(Mentions(r.err, {"--help"}));
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

TEST_F(CliExitCodes, NoSubcommand) {
  const CommandResult r = run_flotilla({}, dir_);
  EXPECT_TRUE(FailedWith2(r));
  EXPECT_TRUE(Mentions(r.err, {"subcommand"}));
}

TEST_F(CliExitCodes, RunWithoutADiagram) {
  const CommandResult r = run_flotilla({"run"}, dir_);
  EXPECT_TRUE(FailedWith2(r));
  EXPECT_TRUE(Mentions(r.err, {"diagram", "required"}));
}

TEST_F(CliExitCodes, OptionValueThatIsNotANumber) {
  const CommandResult r = run(diagram_, {"--rtol", "tight"});
  EXPECT_TRUE(FailedWith2(r));
  EXPECT_TRUE(Mentions(r.err, {"--rtol", "tight"}));
}

TEST_F(CliExitCodes, UnknownOption) {
  const CommandResult r = run(diagram_, {"--tolerance", "1e-6"});
  EXPECT_TRUE(FailedWith2(r));
  EXPECT_TRUE(Mentions(r.err, {"--tolerance"}));
}

TEST_F(CliExitCodes, UnknownSolverMethod) {
  const CommandResult r = run(diagram_, {"--solver", "euler"});
  EXPECT_TRUE(FailedWith2(r));
  EXPECT_TRUE(Mentions(r.err, {"euler"}));
}

TEST_F(CliExitCodes, BlocksWithAnUnknownType) {
  EXPECT_TRUE(FlotillaError(run_flotilla({"blocks", "Gian"}, dir_), {"unknown block type 'Gian'"}));
}

// Pathological input: nesting and lengths far beyond any real diagram must still end
// in an error, not in a stack overflow.
class CliNoCrash : public ::testing::Test {
 protected:
  CommandResult check(const std::string& name, const std::string& text) {
    const std::string path = dir_.file(name);
    write_file(path, text);
    return run_flotilla({"check", path}, dir_);
  }
  static std::string repeat(const std::string& s, int n) {
    std::string out;
    out.reserve(s.size() * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) out += s;
    return out;
  }
  static std::string constant(const std::string& name, const std::string& value) {
    return "{\"blocks\": [{\"name\": \"" + name +
           "\", \"type\": \"Constant\", \"params\": " + "{\"value\": " + value + "}}]}";
  }
  static ::testing::AssertionResult Exited2(const CommandResult& r) {
    if (r.exited && r.exit_code == 2) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected exit code 2, got " << r.describe();
  }

  TempDir dir_{"cli-no-crash"};
};

TEST_F(CliNoCrash, ModeratelyDeepInputIsHandled) {
  // Nesting within the limits (200 levels of JSON, 100 of an expression) is handled;
  // deeper input is refused with a clear error, below.
  EXPECT_TRUE(
      Exited2(check("arrays.json", constant("c", repeat("[", 150) + "1" + repeat("]", 150)))));
  const CommandResult r = check(
      "parentheses.json", constant("c", "\"=" + repeat("(", 90) + "1" + repeat(")", 90) + "\""));
  ASSERT_TRUE(r.exited) << r.describe();
  EXPECT_EQ(r.exit_code, 0) << r.describe();
}

TEST_F(CliNoCrash, DeeplyNestedArrayInAParameter) {
  EXPECT_TRUE(
      Exited2(check("arrays.json", constant("c", repeat("[", 20000) + "1" + repeat("]", 20000)))));
}

TEST_F(CliNoCrash, DeeplyNestedExpression) {
  EXPECT_TRUE(Exited2(check("parentheses.json", constant("c", "\"=" + repeat("(", 20000) + "1" +
                                                                  repeat(")", 20000) + "\""))));
  EXPECT_TRUE(Exited2(check("minus.json", constant("c", "\"=" + repeat("-", 200000) + "1\""))));
}

TEST_F(CliNoCrash, VeryLongNames) {
  EXPECT_TRUE(Exited2(check("long_block_name.json", constant(repeat("a", 80000), "1"))));
  EXPECT_TRUE(
      Exited2(check("long_parameter_name.json",
                    "{\"parameters\": {\"" + repeat("p", 80000) + "\": 1}, \"blocks\": []}")));
}

TEST_F(CliNoCrash, DeeplyNestedJsonAnywhere) {
  EXPECT_TRUE(Exited2(check("comment.json", "{\"comment\": " + repeat("[", 200000) +
                                                repeat("]", 200000) + ", \"blocks\": []}")));
}

}  // namespace
}  // namespace flotilla::error_tests::cli_test

// A block's "atol" and "nonnegative": wrong values, wrong sizes and blocks they do not
// apply to are refused, naming the file, the JSON path and the block.
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::state_options_test {
namespace {

struct StateOptionsCase {
  const char* fixture;  // under tests/data/bad/state_options/
  std::vector<std::string> fragments;
};

class StateOptionsErrors : public ::testing::TestWithParam<StateOptionsCase> {};

TEST_P(StateOptionsErrors, NameTheFileThePathAndWhatWasExpected) {
  const std::string path = bad(std::string("state_options/") + GetParam().fixture + ".json");
  const std::string message = load_error(path);
  EXPECT_TRUE(Mentions(message, {path}));
  for (const std::string& fragment : GetParam().fragments)
    EXPECT_NE(message.find(fragment), std::string::npos) << "no '" << fragment << "' in\n"
                                                         << message;
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, StateOptionsErrors,
    ::testing::Values(
        StateOptionsCase{"atol_on_block_without_state",
                         {"/blocks/1", "block 'x' has no continuous state"}},
        StateOptionsCase{"nonnegative_on_block_without_state",
                         {"/blocks/1", "block 'x' has no continuous state"}},
        StateOptionsCase{
            "atol_wrong_length",
            {"/blocks/1/atol", "3 continuous states", "one absolute tolerance or 3", "got 2"}},
        StateOptionsCase{"atol_negative", {"/blocks/1/atol/1", "positive and finite", "-1e-09"}},
        StateOptionsCase{"atol_zero_by_expression", {"/blocks/1/atol", "positive", "got 0"}},
        StateOptionsCase{"atol_not_a_number", {"/blocks/1/atol", "expected a positive number"}},
        StateOptionsCase{"atol_empty_array", {"/blocks/1/atol", "expected a positive number"}},
        StateOptionsCase{"atol_overflows", {"/blocks/1/atol"}},
        StateOptionsCase{"nonnegative_not_boolean",
                         {"/blocks/1/nonnegative", "expected true or false"}},
        StateOptionsCase{"nonnegative_on_inport", {"/blocks/0", "Inport has no continuous state"}},
        StateOptionsCase{"atol_on_subsystem_instance",
                         {"/blocks/0/atol", "set them on the blocks inside the subsystem"}}),
    [](const auto& info) { return std::string(info.param.fixture); });

// rk4 cannot keep a state non-negative: the run is refused, naming the block.
TEST(StateOptionsErrors, NonnegativeWithRk4IsRefusedNamingTheBlock) {
  const TempDir dir("nonnegative_rk4");
  const std::string diagram = source_path("diagrams/examples/robertson.json");
  const CommandResult r = run_flotilla({"run", diagram, "--solver", "rk4", "--linear-solver",
                                        "none", "--rk4-step", "1", "--out", dir.file("out")},
                                       dir, 120);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_TRUE(Mentions(
      r.err, {diagram, "/blocks/0", "block 'y'", "\"nonnegative\"", "variable-step method"}));
}

}  // namespace
}  // namespace flotilla::error_tests::state_options_test

// Bad blocks and parameter values: unknown types and parameters, missing and
// mistyped values, wrong sizes and shapes, non-finite numbers, expression errors.
#include <limits>

#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::block_params_test {
namespace {

TEST(ErrorsBlocks, ASizeThatWouldExhaustMemoryIsRefusedBeforeAllocating) {
  // 200 inputs of 10^6 values: 2e8 doubles (1.6 GB) of signals.
  const auto path = bad("blocks/size_exhausts_memory.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "201000000 signal values", "at most 134217728"}));
}

TEST(ErrorsBlocks, AWidthAboveTheLimitIsRefusedNamingIt) {
  const auto path = bad("blocks/width_too_large.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0/params/width: ",
                                          "20000000 is too large (at most 10000000)"}));
}

TEST(ErrorsBlocks, ASizeNotCalledWidthIsLimitedToo) {
  const auto path = bad("blocks/basis_size_too_large.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0/params/basis_size: ",
                                          "20000000 is too large (at most 10000000)"}));
}

TEST(ErrorsBlocks, UnknownTypeListsTheKnownTypes) {
  const auto path = bad("blocks/unknown_type.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/1/type: ", "unknown block type 'Gian'",
                                  "known types:", "Constant", "Gain", "StateSpace", "Inport"}));
}

TEST(ErrorsBlocks, UnknownParameterListsTheAcceptedOnes) {
  const auto path = bad("blocks/unknown_parameter.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/1/params/offset: ", "unknown parameter 'offset'",
                                  "Gain", "it takes: gain, width"}));
}

TEST(ErrorsBlocks, MissingRequiredParameter) {
  const auto path = bad("blocks/missing_parameter.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/1/params", "missing parameter 'sample_time'",
                                  "expected a period or [period, offset]"}));
}

TEST(ErrorsBlocks, StringWhereANumberIsExpected) {
  const auto path = bad("blocks/string_for_number.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/blocks/0/params/step_time: ", "expected a number", "\"soon\""}));
}

TEST(ErrorsBlocks, VectorOfTheWrongLength) {
  const auto path = bad("blocks/vector_wrong_length.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1/params/initial_condition: ",
                                          "expected 3 numbers, got 2"}));
}

TEST(ErrorsBlocks, MatrixWithRaggedRowsNamesTheRow) {
  const auto path = bad("blocks/matrix_ragged_rows.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/0/params/A/1: ", "a row of 2 numbers", "[-4]"}));
}

TEST(ErrorsBlocks, StateSpaceANotSquare) {
  const auto path = bad("blocks/matrix_not_square.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/blocks/0/params", "StateSpace", "A must be square", "2x3"}));
}

TEST(ErrorsBlocks, StateSpaceBRowsMismatch) {
  const auto path = bad("blocks/matrix_rows_mismatch.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0/params", "StateSpace",
                                          "B must have as many rows as A (2)", "1x1"}));
}

TEST(ErrorsBlocks, NumberTooLargeForADoubleIsADiagramError) {
  // 1e999 is valid JSON, but no double holds it. nlohmann::json does not parse it as
  // inf: it throws out_of_range (406), which is not a parse_error.
  const auto path = bad("blocks/number_overflow.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "line 3", "1e999"}));
}

TEST(ErrorsBlocks, NonFiniteExpressionValue) {
  const auto path = bad("blocks/non_finite_expression.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/0/params/value: ", "'=1/k'", "is not finite"}));
}

TEST(ErrorsBlocks, NonFiniteValueOfAParameterFromLoadOptions) {
  LoadOptions options;
  options.parameters["k"] = Json(std::numeric_limits<double>::infinity());
  const auto path = good("command_line.json");
  const std::string message = load_error(path, options);
  EXPECT_TRUE(Mentions(message, {path, "/parameters/k", "finite"}));
}

TEST(ErrorsBlocks, ExpressionWithAnUnknownName) {
  const auto path = bad("blocks/expression_unknown_name.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "unknown parameter 'foo'", "parameters here: k"}));
}

TEST(ErrorsBlocks, ExpressionWithAnUnknownNameNamesTheJsonPath) {
  const auto path = bad("blocks/expression_unknown_name.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1/params/gain", "'foo'"}));
}

TEST(ErrorsBlocks, ExpressionSyntaxError) {
  const auto path = bad("blocks/expression_syntax_error.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1/params/gain: ", "'=2*(k+1'",
                                          "at character", "expected ')'"}));
}

TEST(ErrorsBlocks, ExpressionWithAnUnknownFunction) {
  const auto path = bad("blocks/expression_unknown_function.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/blocks/1/params/gain: ", "'=sine(k)'", "unknown function 'sine'"}));
}

TEST(ErrorsBlocks, ParameterDefinedInTermsOfItself) {
  const auto path = bad("blocks/parameter_defined_by_itself.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/parameters/k: ", "parameter 'k' is defined in terms of itself"}));
}

TEST(ErrorsBlocks, ParametersDefinedInTermsOfEachOther) {
  // a = b + 1, b = 2 a: the message names where the cycle closes (it does not list b).
  const auto path = bad("blocks/parameters_cycle.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/parameters/a", "defined in terms of itself"}));
}

}  // namespace
}  // namespace flotilla::error_tests::block_params_test

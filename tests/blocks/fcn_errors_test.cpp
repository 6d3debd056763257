// The Fcn block's errors: each a DiagramError naming the JSON path of the parameter (or of
// the element of an expression list) and the 1-based character of the expression.
#include <gtest/gtest.h>

#include <map>

#include "blocks/generic/fcn_compiler.hpp"
#include "framework/engine/parameters_in_scope.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::fcn_errors_test {
namespace {

using testing::make_block;

const std::map<std::string, Json> kScope = {
    {"mu", 2.0}, {"k", {1.0, 2.0, 3.0}}, {"K", {{1.0, 2.0}, {3.0, 4.0}}}, {"name", "text"}};

std::unique_ptr<Block> make_fcn(const Json& params) {
  const ParametersInScope in_scope([](const std::string& n) -> std::optional<Json> {
    auto it = kScope.find(n);
    return it == kScope.end() ? std::nullopt : std::optional<Json>(it->second);
  });
  return make_block("Fcn", params);
}

// The message of the error `expression` makes with two scalar inputs and a third of width 3.
#define EXPECT_EXPRESSION_ERROR(expression, message)                                          \
  EXPECT_DIAGRAM_ERROR(                                                                       \
      make_fcn({{"expression", expression}, {"inputs", 3}, {"widths", {1, 1, 3}}}),           \
      std::string("test.json: /blocks/0/params/expression: in expression '") + (expression) + \
          "' at character " + (message))

TEST(FcnErrors, NamesArityAndIndicesWithTheirColumn) {
  EXPECT_EXPRESSION_ERROR("u1 + foo", "6: unknown name 'foo'");
  EXPECT_EXPRESSION_ERROR("sin", "1: unknown name 'sin'");
  EXPECT_EXPRESSION_ERROR("2 * foo(u1)", "5: unknown function 'foo' (the functions: sin(x)");
  EXPECT_EXPRESSION_ERROR("  sin(u1, u2)", "3: sin takes 1 argument, got 2");
  EXPECT_EXPRESSION_ERROR("atan2(u1)", "1: atan2 takes 2 arguments, got 1");
  EXPECT_EXPRESSION_ERROR("mod()", "1: mod takes 2 arguments, got 0");
  EXPECT_EXPRESSION_ERROR("max(u1, u2, 1)", "1: max takes 2 arguments, got 3");
  EXPECT_EXPRESSION_ERROR("u4", "1: no input 'u4' (the inputs: u1 to u3)");
  EXPECT_EXPRESSION_ERROR("1 - u0", "5: no input 'u0'");
  EXPECT_EXPRESSION_ERROR("u01", "1: no input 'u01'");
  EXPECT_EXPRESSION_ERROR("u99999999999", "1: no input 'u99999999999'");
  EXPECT_EXPRESSION_ERROR("u + 1", "1: 'u' names the input only when there is one");
  EXPECT_EXPRESSION_ERROR("u3", "1: 'u3' has 3 elements: index one, as u3[0] to u3[2]");
  EXPECT_EXPRESSION_ERROR("u3[3]",
                          "4: index 3 out of range for 'u3' of size 3 (indices are "
                          "0-based: 0 to 2)");
  EXPECT_EXPRESSION_ERROR("u3[-1]", "4: index -1 out of range");
  EXPECT_EXPRESSION_ERROR("u3[0.5]", "4: index 0.5 out of range");
  EXPECT_EXPRESSION_ERROR("u1[1]", "4: index 1 out of range for 'u1' of size 1");
  EXPECT_EXPRESSION_ERROR("u3[ u1 ]", "5: the index of 'u3' must be a constant");
  EXPECT_EXPRESSION_ERROR("u3[0][0]", "1: 'u3' is a vector: one index selects an element");
  EXPECT_EXPRESSION_ERROR("u3[0", "5: expected ']' for the '[' at character 3");
  EXPECT_EXPRESSION_ERROR("k", "1: parameter 'k' has 3 elements: index one, as k[0]");
  EXPECT_EXPRESSION_ERROR("1 + k[3]", "7: index 3 out of range for 'k' of size 3");
  EXPECT_EXPRESSION_ERROR("K[1]", "1: parameter 'K[1]' has 2 elements");
  EXPECT_EXPRESSION_ERROR("mu[0]", "1: 'mu' is not a vector or matrix");
  EXPECT_EXPRESSION_ERROR("name", "1: parameter 'name' is not a number (it is \"text\")");
}

TEST(FcnErrors, SyntaxWithTheirColumn) {
  EXPECT_EXPRESSION_ERROR("", "1: empty expression");
  EXPECT_EXPRESSION_ERROR("   ", "4: empty expression");
  EXPECT_EXPRESSION_ERROR("u1 +", "5: expected a number, a name or '(' at the end");
  EXPECT_EXPRESSION_ERROR("(u1 + 2", "8: expected ')' for the '(' at character 1");
  EXPECT_EXPRESSION_ERROR("1 2", "3: unexpected '2'");
  EXPECT_EXPRESSION_ERROR("u1 = 1", "4: unexpected '=' (compare with ==)");
  EXPECT_EXPRESSION_ERROR("u1 & u2", "4: unexpected '&' (use &&)");
  EXPECT_EXPRESSION_ERROR("u1 | u2", "4: unexpected '|' (use ||)");
  EXPECT_EXPRESSION_ERROR("u1 ? 1", "7: expected ':' for the '?' at character 4");
  EXPECT_EXPRESSION_ERROR("u1 : 1", "4: unexpected ':'");
  EXPECT_EXPRESSION_ERROR("#", "1: unexpected '#'");
  EXPECT_EXPRESSION_ERROR("2 ** 3", "4: unexpected '*'");
  EXPECT_EXPRESSION_ERROR("sin(u1", "7: expected ')' or ',' in the arguments of sin");
  EXPECT_EXPRESSION_ERROR("u1 +* 2", "5: unexpected '*'");
  EXPECT_EXPRESSION_ERROR("1e999", "1: number out of range of a double");
  EXPECT_EXPRESSION_ERROR("0x10", "2: unexpected 'x'");
  EXPECT_EXPRESSION_ERROR("u1 !", "4: unexpected '!'");
  EXPECT_EXPRESSION_ERROR("inf", "1: unknown name 'inf'");
  // A line break counts as one character (the message shows it escaped).
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u\n+ )"}}),
                       "in expression 'u\\n+ )' at character 5: unexpected ')'");
}

TEST(FcnErrors, NestingIsBounded) {
  const int n = blocks::kMaxFcnNesting;
  const std::string parens = std::string(static_cast<std::size_t>(n), '(') + "u1" +
                             std::string(static_cast<std::size_t>(n), ')');
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", parens}, {"inputs", 3}}),
                       "at character 101: nested deeper than 100 levels");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", std::string(100000, '-') + "u1"}}),
                       "at character 101: nested deeper than 100 levels");
  std::string powers = "u1";
  for (int i = 0; i < 200; ++i) powers += "^u1";
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", powers}}), "nested deeper than 100 levels");
  std::string ternaries;
  for (int i = 0; i < 200; ++i) ternaries += "u1 ? 1 : ";
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", ternaries + "0"}}),
                       "nested deeper than 100 levels");
  std::string calls;
  for (int i = 0; i < 200; ++i) calls += "sin(";
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", calls + "u1" + std::string(200, ')')}}),
                       "nested deeper than 100 levels");
}

TEST(FcnErrors, ExpressionListsAndTheOtherParameters) {
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", {"u", "u +"}}}),
                       "test.json: /blocks/0/params/expression/1: in expression 'u +' at "
                       "character 4: expected a number");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", {"u", 3}}}),
                       "test.json: /blocks/0/params/expression/1: expected a string, got 3");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", Json::array()}}),
                       "/params/expression: expected a string or a non-empty array of strings, "
                       "got []");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", 3}}),
                       "/params/expression: expected a string or a non-empty array");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", Json::array({Json::array({"u"})})}}),
                       "/params/expression/0: expected a string, got [\"u\"]");
  EXPECT_DIAGRAM_ERROR(make_fcn(Json::object()), "missing parameter 'expression'");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u"}, {"inputs", 0}}),
                       "/params/inputs: expected an integer in [1, 1024], got 0");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u"}, {"inputs", 5000}}),
                       "/params/inputs: expected an integer in [1, 1024]");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u"}, {"inputs", 1.5}}),
                       "/params/inputs: expected an integer");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u1"}, {"inputs", 3}, {"widths", {1, 2}}}),
                       "/params/widths: expected 3 widths (one per input), got 2");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u1"}, {"widths", 0}}),
                       "/params/widths: expected an integer >= 1, got 0");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u1"}, {"widths", Json::array()}}),
                       "/params/widths: expected a non-empty array");
  EXPECT_DIAGRAM_ERROR(make_fcn({{"expression", "u1[0]"}, {"widths", 1e12}}), "is too large");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("Fcn", (Json{{"expression", "u"}}));
  // Without parameters in scope (no loader), a parameter's name is unknown.
  EXPECT_DIAGRAM_ERROR(make_block("Fcn", {{"expression", "mu * u"}}),
                       "at character 1: unknown name 'mu'");
}

TEST(FcnErrors, AParameterThatFailsToEvaluateReportsItsOwnError) {
  const ParametersInScope in_scope([](const std::string& n) -> std::optional<Json> {
    if (n == "bad") throw DiagramError(SourceLocation{"d.json", "/parameters/bad"}, "a cycle");
    return std::nullopt;
  });
  EXPECT_DIAGRAM_ERROR(make_block("Fcn", {{"expression", "1 + bad"}}), "a cycle");
}

}  // namespace
}  // namespace flotilla::fcn_errors_test

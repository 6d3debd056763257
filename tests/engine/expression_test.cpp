// Expressions in diagram files.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/engine/error.hpp"
#include "framework/io/expression.hpp"

namespace flotilla::expression_test {
namespace {

Json eval(const std::string& text) {
  const Json scope = Json::parse(R"({"k": 4, "m": 0.5, "v": [1, 2, 3], "A": [[1, 2], [3, 4]],
                                     "model": {"M": [[25.8, 0], [0, 33.8]], "name": "cs2"}})");
  return evaluate_expression(text, [&](const std::string& n) {
    if (!scope.contains(n)) throw DiagramError("unknown parameter '" + n + "'");
    return scope.at(n);
  });
}

double num(const std::string& text) {
  return eval(text).get<double>();
}

TEST(Expression, ArithmeticAndPrecedence) {
  EXPECT_DOUBLE_EQ(num("-k/m"), -8.0);
  EXPECT_DOUBLE_EQ(num("1 + 2 * 3 - 4 / 2"), 5.0);
  EXPECT_DOUBLE_EQ(num("2 ^ 3 ^ 2"), 512.0);  // right-associative
  EXPECT_DOUBLE_EQ(num("-2 ^ 2"), -4.0);      // unary minus binds looser than ^
  EXPECT_DOUBLE_EQ(num("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(num("1e-3 * 2"), 0.002);
}

TEST(Expression, FunctionsConstantsIndexingFields) {
  EXPECT_DOUBLE_EQ(num("-cos(2*pi/5)"), -std::cos(2 * std::numbers::pi / 5));
  EXPECT_DOUBLE_EQ(num("sqrt(2/(10*0.1))"), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(num("atan2(1, 1)"), std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(num("max(k, 7) + min(1, m)"), 7.5);
  EXPECT_DOUBLE_EQ(num("v[2] + A[1][0]"), 6.0);
  EXPECT_DOUBLE_EQ(num("model.M[1][1] / 2"), 16.9);
  EXPECT_DOUBLE_EQ(num("e"), std::numbers::e);
  EXPECT_EQ(eval("v"), Json::parse("[1, 2, 3]"));  // a lone name: the whole value
  EXPECT_EQ(eval("model.M"), Json::parse("[[25.8, 0], [0, 33.8]]"));
  EXPECT_EQ(eval("model.name"), "cs2");
}

TEST(Expression, ErrorsSayWhatAndWhere) {
  auto message = [](const std::string& text) {
    try {
      eval(text);
    } catch (const DiagramError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("2 *").find("at character 4: expected a number"), std::string::npos);
  EXPECT_NE(message("foo(1)").find("unknown function 'foo'"), std::string::npos);
  EXPECT_NE(message("sin(1, 2)").find("sin takes 1 argument"), std::string::npos);
  EXPECT_NE(message("v[3]").find("out of range"), std::string::npos);
  EXPECT_NE(message("v * 2").find("'v' is not a number"), std::string::npos);
  EXPECT_NE(message("model.X").find("has no field 'X'"), std::string::npos);
  EXPECT_NE(message("q + 1").find("unknown parameter 'q'"), std::string::npos);
  EXPECT_NE(message("1/0").find("not finite"), std::string::npos);
  EXPECT_NE(message("0x10").find("unexpected 'x'"), std::string::npos);
  EXPECT_NE(message(std::string(150, '(') + "1" + std::string(150, ')')).find("nested deeper"),
            std::string::npos);
}

}  // namespace
}  // namespace flotilla::expression_test

// The Fcn block: each operator and function against the same expression computed here in
// C++ (exact: the program runs the same double operations), precedence and associativity,
// conditionals, vector inputs, several outputs, the diagram's parameters, feedthrough,
// constant folding, and the errors with their JSON path and column.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "blocks/generic/fcn_compiler.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/parameters_in_scope.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::fcn_test {
namespace {

using testing::BlockHarness;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Scope = std::map<std::string, Json>;

// `scope` as the diagram parameters in scope, as the loader sets them.
ParameterLookup lookup_in(const Scope& scope) {
  return [&scope](const std::string& name) -> std::optional<Json> {
    auto it = scope.find(name);
    return it == scope.end() ? std::nullopt : std::optional<Json>(it->second);
  };
}

// An Fcn made through the registry with `scope` in scope.
std::unique_ptr<Block> make_fcn(const Json& params, const Scope& scope = {}) {
  const ParametersInScope in_scope(lookup_in(scope));
  return testing::make_block("Fcn", params);
}

// y of `expression` with scalar inputs u1..un = u.
double eval(const std::string& expression, const std::vector<double>& u, const Scope& scope = {}) {
  auto block =
      make_fcn({{"expression", expression}, {"inputs", std::max<std::size_t>(1, u.size())}}, scope);
  BlockHarness h(*block);
  for (std::size_t i = 0; i < u.size(); ++i) h.set_input(static_cast<int>(i), testing::vec({u[i]}));
  const Eigen::VectorXd y = h.output(0);
  EXPECT_EQ(y.size(), 1);
  return y[0];
}

// Equal bit for bit (both NaN counts as equal).
void expect_same(double got, double want, const std::string& what) {
  if (std::isnan(want))
    EXPECT_TRUE(std::isnan(got)) << what << ": got " << got;
  else
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
        << what << ": got " << got << ", want " << want;
}

const std::vector<std::pair<double, double>> kPairs = {
    {0.3, 1.7}, {-2.5, 0.4}, {3.0, -3.0}, {0.0, 2.0}, {-0.0, -1.25}, {1e-3, 7.5}, {2.0, 0.0}};

TEST(Fcn, EachOperatorAsInCpp) {
  using F = double (*)(double, double);
  const std::vector<std::pair<const char*, F>> ops = {
      {"u1 + u2", [](double a, double b) { return a + b; }},
      {"u1 - u2", [](double a, double b) { return a - b; }},
      {"u1 * u2", [](double a, double b) { return a * b; }},
      {"u1 / u2", [](double a, double b) { return a / b; }},
      {"u1 ^ u2", [](double a, double b) { return std::pow(a, b); }},
      {"u1 < u2", [](double a, double b) { return a < b ? 1.0 : 0.0; }},
      {"u1 <= u2", [](double a, double b) { return a <= b ? 1.0 : 0.0; }},
      {"u1 > u2", [](double a, double b) { return a > b ? 1.0 : 0.0; }},
      {"u1 >= u2", [](double a, double b) { return a >= b ? 1.0 : 0.0; }},
      {"u1 == u2", [](double a, double b) { return a == b ? 1.0 : 0.0; }},
      {"u1 != u2", [](double a, double b) { return a != b ? 1.0 : 0.0; }},
      {"u1 && u2", [](double a, double b) { return a != 0 && b != 0 ? 1.0 : 0.0; }},
      {"u1 || u2", [](double a, double b) { return a != 0 || b != 0 ? 1.0 : 0.0; }},
      {"-u1 + !u2", [](double a, double b) { return -a + (b == 0 ? 1.0 : 0.0); }},
      {"u1 ? u2 : -u2", [](double a, double b) { return a != 0 ? b : -b; }},
      {"u1^2 - u2^2", [](double a, double b) { return a * a - b * b; }},
      {"atan2(u1, u2)", [](double a, double b) { return std::atan2(a, b); }},
      {"min(u1, u2)", [](double a, double b) { return std::min(a, b); }},
      {"max(u1, u2)", [](double a, double b) { return std::max(a, b); }},
      {"pow(u1, u2)", [](double a, double b) { return std::pow(a, b); }},
      {"hypot(u1, u2)", [](double a, double b) { return std::hypot(a, b); }},
      {"mod(u1, u2)", [](double a, double b) { return blocks::fcn::mod(a, b); }},
      {"mu * ((1 - u1^2) * u2) - u1",
       [](double a, double b) { return 2.5 * ((1 - a * a) * b) - a; }},
  };
  for (const auto& [text, f] : ops)
    for (const auto& [a, b] : kPairs)
      expect_same(eval(text, {a, b}, {{"mu", 2.5}}), f(a, b),
                  std::string(text) + " at " + std::to_string(a) + ", " + std::to_string(b));
}

TEST(Fcn, EachFunctionAsInCpp) {
  using F = double (*)(double);
  const std::vector<std::pair<const char*, F>> functions = {
      {"sin", [](double a) { return std::sin(a); }},
      {"cos", [](double a) { return std::cos(a); }},
      {"tan", [](double a) { return std::tan(a); }},
      {"asin", [](double a) { return std::asin(a); }},
      {"acos", [](double a) { return std::acos(a); }},
      {"atan", [](double a) { return std::atan(a); }},
      {"sinh", [](double a) { return std::sinh(a); }},
      {"cosh", [](double a) { return std::cosh(a); }},
      {"tanh", [](double a) { return std::tanh(a); }},
      {"exp", [](double a) { return std::exp(a); }},
      {"log", [](double a) { return std::log(a); }},
      {"log10", [](double a) { return std::log10(a); }},
      {"sqrt", [](double a) { return std::sqrt(a); }},
      {"abs", [](double a) { return std::fabs(a); }},
      {"floor", [](double a) { return std::floor(a); }},
      {"ceil", [](double a) { return std::ceil(a); }},
  };
  for (const auto& [name, f] : functions)
    for (double a : {0.37, -0.81, 0.0, 2.6, -7.25, 1e-8, 123.456}) {
      const std::string text = std::string(name) + "(u)";
      expect_same(eval(text, {a}), f(a), text + " at " + std::to_string(a));
      // Folded at load with the same function: a constant argument gives the same value.
      expect_same(eval(std::string(name) + "(" + format_number(a) + ")", {0.0}), f(a),
                  text + " folded at " + std::to_string(a));
    }
  // Simulink's sign and mod.
  EXPECT_EQ(eval("sign(u)", {-2.5}), -1.0);
  EXPECT_EQ(eval("sign(u)", {0.0}), 0.0);
  EXPECT_EQ(eval("sign(u)", {1e-300}), 1.0);
  EXPECT_TRUE(std::isnan(eval("sign(u)", {kNaN})));
  EXPECT_EQ(eval("mod(u1, u2)", {5.0, 3.0}), 2.0);
  EXPECT_EQ(eval("mod(u1, u2)", {-5.0, 3.0}), 1.0);
  EXPECT_EQ(eval("mod(u1, u2)", {5.0, -3.0}), -1.0);
  EXPECT_EQ(eval("mod(u1, u2)", {-5.0, -3.0}), -2.0);
  EXPECT_EQ(eval("mod(u1, u2)", {5.5, 2.0}), 1.5);
  EXPECT_EQ(eval("mod(u1, u2)", {-0.5, 1.0}), 0.5);
  EXPECT_EQ(eval("mod(u1, u2)", {6.0, 3.0}), 0.0);
  EXPECT_EQ(eval("mod(u1, u2)", {5.0, 0.0}), 5.0);  // mod(a, 0) = a
  EXPECT_EQ(eval("pi + e", {0.0}), std::numbers::pi + std::numbers::e);
}

TEST(Fcn, PrecedenceAndAssociativityAsTheParameterExpressions) {
  const std::vector<std::pair<const char*, double>> cases = {
      {"2^3^2", 512.0},
      {"-2^2", -4.0},
      {"2^-1", 0.5},
      {"(-2)^2", 4.0},
      {"2*3^2", 18.0},
      {"1 + 2*3", 7.0},
      {"(1 + 2)*3", 9.0},
      {"8/4/2", 1.0},
      {"8 - 4 - 2", 2.0},
      {"1 + 2 < 4", 1.0},
      {"1 < 2 == 1", 1.0},
      {"3 > 2 > 1", 0.0},
      {"1 || 0 && 0", 1.0},
      {"(1 || 0) && 0", 0.0},
      {"!0 + 1", 2.0},
      {"!2 == 0", 1.0},
      {"-!0", -1.0},
      {"1 ? 2 : 0 ? 3 : 4", 2.0},
      {"0 ? 2 : 0 ? 3 : 4", 4.0},
      {"0 ? 2 : 1 ? 3 : 4", 3.0},
      {"1 ? 0 ? 5 : 6 : 7", 6.0},
      {"2 + 3 > 4 ? 10 : 20", 10.0},
      {"1.5e1 + .5", 15.5},
      {"- - 3", 3.0},
  };
  for (const auto& [text, want] : cases) {
    EXPECT_EQ(eval(text, {0.0}), want) << text << " (folded)";
    // The same with the numbers as inputs, computed by the program at run time.
    std::string with_inputs;
    std::vector<double> u;
    for (const char* c = text; *c != '\0'; ++c) {
      if (std::isdigit(static_cast<unsigned char>(*c)) || *c == '.') {
        std::size_t n = 0;
        u.push_back(std::stod(c, &n));
        with_inputs += "u" + std::to_string(u.size());
        c += n - 1;
      } else {
        with_inputs += *c;
      }
    }
    EXPECT_EQ(eval(with_inputs, u), want) << with_inputs;
  }
}

TEST(Fcn, ConditionalsTakeOneSideAndTreatNaNAsTrue) {
  EXPECT_EQ(eval("u1 ? u2 : u3", {1.0, 2.0, kNaN}), 2.0);
  EXPECT_EQ(eval("u1 ? u2 : u3", {0.0, kNaN, 3.0}), 3.0);
  EXPECT_EQ(eval("u1 ? u2 : u3", {kNaN, 2.0, 3.0}), 2.0);  // NaN != 0: true, as in C
  EXPECT_EQ(eval("u1 ? u2 : u3", {-0.0, 2.0, 3.0}), 3.0);
  EXPECT_EQ(eval("u1 && u2", {0.0, kNaN}), 0.0);
  EXPECT_EQ(eval("u1 && u2", {1.0, kNaN}), 1.0);
  EXPECT_EQ(eval("u1 && u2", {2.0, -3.0}), 1.0);
  EXPECT_EQ(eval("u1 && u2", {2.0, 0.0}), 0.0);
  EXPECT_EQ(eval("u1 || u2", {1.0, kNaN}), 1.0);
  EXPECT_EQ(eval("u1 || u2", {0.0, 0.0}), 0.0);
  EXPECT_EQ(eval("u1 || u2", {0.0, -4.0}), 1.0);
  EXPECT_EQ(eval("u1 && u2 && u3", {1.0, 1.0, 0.0}), 0.0);
  EXPECT_EQ(eval("u1 && u2 && u3", {1.0, 0.0, 1.0}), 0.0);
  EXPECT_EQ(eval("u1 && u2 && u3", {1.0, 1.0, 5.0}), 1.0);
  EXPECT_EQ(eval("u1 || u2 || u3", {0.0, 0.0, 5.0}), 1.0);
  EXPECT_EQ(eval("u1 || u2 && u3", {0.0, 1.0, 0.0}), 0.0);
  EXPECT_EQ(eval("!u", {kNaN}), 0.0);
  EXPECT_EQ(eval("u < 1", {kNaN}), 0.0);
  EXPECT_EQ(eval("u != u", {kNaN}), 1.0);
  // Nested conditionals and logic inside them, at run time.
  for (double a : {-1.0, 0.0, 0.5, 2.0})
    EXPECT_EQ(eval("u < 0 ? -1 : u < 1 && u > 0 ? u : u >= 1 ? 1 : 0", {a}), a < 0              ? -1
                                                                             : (a < 1 && a > 0) ? a
                                                                             : a >= 1           ? 1
                                                                                                : 0)
        << a;
  // Code moved or dropped by folding keeps its jumps (they are relative).
  EXPECT_EQ(eval("1 ? (u1 && u2) : (u1 || u2)", {1.0, 0.0}), 0.0);
  EXPECT_EQ(eval("0 ? (u1 && u2) : (u1 || u2)", {1.0, 0.0}), 1.0);
  EXPECT_EQ(eval("u1 ? (0 ? u2 : u3 || 0) + 1 : 4", {1.0, 5.0, 2.0}), 2.0);
  EXPECT_EQ(eval("u1 ? (0 ? u2 : u3 || 0) + 1 : 4", {0.0, 5.0, 2.0}), 4.0);
  auto two = make_fcn({{"expression", {"u1 ? u2 : -u2", "u1 || u2 ? 7 : 8"}}, {"inputs", 2}});
  BlockHarness h(*two);
  h.set_input(0, testing::vec({0.0}));
  h.set_input(1, testing::vec({3.0}));
  EXPECT_EQ(h.output(0), testing::vec({-3.0, 7.0}));
  // A known condition keeps only its side: the other may read anything.
  EXPECT_EQ(eval("1 ? u1 : u2", {3.0, kNaN}), 3.0);
  EXPECT_EQ(eval("0 && u1 || u2", {kNaN, 2.0}), 1.0);
}

TEST(Fcn, VectorInputsIndexedAndSeveralOutputs) {
  auto block = make_fcn({{"expression", {"u1[0] + u1[2] * u2", "u1[1]", "u1[1 + 1] - u3", "k[1]"}},
                         {"inputs", 3},
                         {"widths", {3, 1, 1}}},
                        {{"k", {10.0, 20.0}}});
  ASSERT_EQ(block->input_ports().size(), 3u);
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->input_ports()[1].width, 1);
  ASSERT_EQ(block->output_ports().size(), 1u);
  EXPECT_EQ(block->output_ports()[0].width, 4);
  BlockHarness h(*block);
  h.set_input(0, testing::vec({0.5, -1.5, 4.0}));
  h.set_input(1, testing::vec({0.25}));
  h.set_input(2, testing::vec({3.0}));
  const Eigen::VectorXd y = h.output(0);
  EXPECT_EQ(y, testing::vec({0.5 + 4.0 * 0.25, -1.5, 4.0 - 3.0, 20.0}));
  // A scalar input may be indexed [0]; one width for every input.
  auto all = make_fcn({{"expression", "u1[1] * u2[1] + u2[0]"}, {"inputs", 2}, {"widths", 2}});
  EXPECT_EQ(all->input_ports()[1].width, 2);
  BlockHarness h2(*all);
  h2.set_input(0, testing::vec({1.0, 2.0}));
  h2.set_input(1, testing::vec({3.0, 4.0}));
  EXPECT_EQ(h2.output(0), testing::vec({11.0}));
  EXPECT_EQ(eval("u[0] + u1", {2.0}), 4.0);
}

TEST(Fcn, DiagramParametersAreFoldedToConstants) {
  const Scope scope = {{"mu", 1000.0}, {"k", {1.0, 2.0, 3.0}}, {"K", {{1.0, 2.0}, {3.0, 4.0}}}};
  EXPECT_EQ(eval("mu * u", {0.5}, scope), 500.0);
  EXPECT_EQ(eval("k[2] * u + K[1][0]", {2.0}, scope), 9.0);
  EXPECT_EQ(eval("u1[k[1] - 2]", {7.0}, scope), 7.0);  // an index from a parameter
  // Folded: no instruction reads a parameter at run time, constant parts are one constant.
  const ParametersInScope in_scope(lookup_in(scope));
  blocks::FcnProgram program;
  blocks::compile_fcn_expression("2 * mu * k[1] + sin(0) + u", 0, {1}, program);
  ASSERT_EQ(program.code().size(), 4u);  // 4000, u, +, store
  EXPECT_EQ(program.code()[0].op, blocks::FcnOp::kConst);
  EXPECT_EQ(program.code()[0].value, 4000.0);
  EXPECT_EQ(program.code()[1].op, blocks::FcnOp::kInput);
  // Never re-associated: u * 2 * 3 is (u * 2) * 3.
  blocks::FcnProgram order;
  blocks::compile_fcn_expression("u * 2 * 3", 0, {1}, order);
  EXPECT_EQ(order.code().size(), 6u);
  // x^2 is x * x.
  blocks::FcnProgram square;
  blocks::compile_fcn_expression("u ^ (1 + 1)", 0, {1}, square);
  ASSERT_EQ(square.code().size(), 3u);
  EXPECT_EQ(square.code()[1].op, blocks::FcnOp::kSquare);
  // The stack a deep right-nested expression needs is counted.
  blocks::FcnProgram deep;
  blocks::compile_fcn_expression("u + (u + (u + (u * (u - u))))", 0, {1}, deep);
  EXPECT_EQ(deep.stack_size(), 6);
  // Inputs shadow parameters of their names.
  EXPECT_EQ(eval("u1", {3.0}, {{"u1", 5.0}}), 3.0);
}

TEST(Fcn, FeedthroughIsTheInputsTheExpressionsRead) {
  auto reads = [](const Json& expression, int inputs) {
    auto block = make_fcn({{"expression", expression}, {"inputs", inputs}});
    return testing::feedthrough(*block, 0);
  };
  EXPECT_EQ(reads({"u1", "2 * u3"}, 3), (std::vector<int>{0, 2}));
  EXPECT_EQ(reads("u3 + u2 * u3", 3), (std::vector<int>{1, 2}));
  EXPECT_EQ(reads("1 + 2", 1), std::vector<int>{});
  EXPECT_EQ(reads("0 && u1", 1), std::vector<int>{});
  EXPECT_EQ(reads("1 || u1", 1), std::vector<int>{});
  EXPECT_EQ(reads("1 ? u1 : u2", 2), std::vector<int>{0});
  EXPECT_EQ(reads("0 ? u1 : u2", 2), std::vector<int>{1});
  EXPECT_EQ(reads("u1 ? 1 : u2", 3), (std::vector<int>{0, 1}));
  auto none = make_fcn({{"expression", "pi"}});
  EXPECT_FALSE(testing::has_feedthrough(none->output_ports()[0]));
  BlockHarness h(*none);
  h.set_input(0, testing::nan_vector(1));  // not read
  EXPECT_EQ(h.output(0)[0], std::numbers::pi);
}

TEST(Fcn, LongChainsCompileWithoutRecursion) {
  // 20000 terms: the sum is a loop, not a recursion, and needs a stack of two.
  std::string text = "u";
  for (int i = 1; i < 20000; ++i) text += " + u";
  EXPECT_EQ(eval(text, {1.0}), 20000.0);
  // Parentheses nested 99 deep (100 levels with the whole expression's) are accepted.
  const std::string open(blocks::kMaxFcnNesting - 1, '(');
  EXPECT_EQ(eval(open + "u" + std::string(open.size(), ')'), {2.0}), 2.0);
}

}  // namespace
}  // namespace flotilla::fcn_test

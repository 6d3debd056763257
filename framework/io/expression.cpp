#include "framework/io/expression.hpp"

#include "framework/engine/format.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>

namespace flotilla {

namespace {

class Parser {
 public:
  Parser(const std::string& text, const NameLookup& lookup) : text_(text), lookup_(lookup) {}

  Json parse() {
    skip();
    // A lone name returns the parameter's value whatever its type.
    const std::size_t start = pos_;
    if (pos_ < text_.size() && is_name_start(text_[pos_])) {
      // Is the whole expression one name (with .fields)? Then its value may be any JSON.
      read_name();
      while (pos_ < text_.size() && text_[pos_] == '.') {
        ++pos_;
        read_name();
      }
      skip();
      const bool whole = pos_ == text_.size();
      pos_ = start;
      if (whole) {
        std::string name = read_name();
        if (name != "pi" && name != "e") {
          Json value = lookup_(name);
          while (pos_ < text_.size() && text_[pos_] == '.') {
            ++pos_;
            value = member(value, name, read_name());
          }
          return value;
        }
        pos_ = start;
      }
    }
    const double value = expression();
    skip();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw DiagramError("in expression '=" + text_ + "' at character " + std::to_string(pos_ + 1) +
                       ": " + what);
  }
  static bool is_name_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
  }
  static bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  }
  void skip() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  // value.field, for a parameter that is an object (such as an included model file).
  Json member(const Json& value, std::string& path, const std::string& field) {
    if (field.empty()) fail("expected a field name after '.'");
    if (!value.is_object() || !value.contains(field))
      fail("'" + path + "' has no field '" + field + "'" +
           (value.is_object() ? "" : " (it is not an object)"));
    path += "." + field;
    return value.at(field);
  }

  std::string read_name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  double expression() {
    double v = term();
    for (;;) {
      if (eat('+'))
        v += term();
      else if (eat('-'))
        v -= term();
      else
        return v;
    }
  }
  double term() {
    double v = unary();
    for (;;) {
      if (eat('*'))
        v *= unary();
      else if (eat('/'))
        v /= unary();
      else
        return v;
    }
  }
  // Recursion is bounded, so that no expression can exhaust the stack: each expression
  // nests at most kMaxDepth levels, and all the expressions being evaluated at once on
  // this thread (one referencing a parameter whose expression references another, ...)
  // at most kMaxExpressionNesting levels together.
  struct Depth {
    explicit Depth(Parser& p) : parser(p) {
      // Checked before counting: a constructor that throws runs no destructor.
      if (parser.depth_ >= kMaxDepth) parser.fail("nested deeper than 100 levels");
      if (g_nesting >= kMaxExpressionNesting)
        parser.fail("expressions nested deeper than " + std::to_string(kMaxExpressionNesting) +
                    " levels together, counting those of the parameters they reference");
      ++parser.depth_;
      ++g_nesting;
    }
    ~Depth() {
      --parser.depth_;
      --g_nesting;
    }
    Parser& parser;
  };
  static constexpr int kMaxDepth = 100;
  static inline thread_local int g_nesting = 0;

  double unary() {
    Depth guard(*this);
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return power();
  }
  double power() {
    const double base = primary();
    if (eat('^')) return std::pow(base, unary());
    return base;
  }
  double primary() {
    skip();
    if (pos_ >= text_.size()) fail("expected a number, a name or '('");
    if (eat('(')) {
      const double v = expression();
      if (!eat(')')) fail("expected ')'");
      return v;
    }
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (is_name_start(c)) {
      std::string name = read_name();
      if (eat('(')) return call(name);
      if (name == "pi") return std::numbers::pi;
      if (name == "e") return std::numbers::e;
      Json value = lookup_(name);
      while (pos_ < text_.size() && text_[pos_] == '.') {
        ++pos_;
        value = member(value, name, read_name());
      }
      while (eat('[')) {
        const double index = expression();
        if (!eat(']')) fail("expected ']'");
        if (!value.is_array()) fail("'" + name + "' is not an array, it cannot be indexed");
        if (index < 0 || std::floor(index) != index || index >= static_cast<double>(value.size()))
          fail("index " + format_number(index) + " out of range for '" + name + "' of size " +
               std::to_string(value.size()) + " (indices are 0-based)");
        value = Json(value[static_cast<std::size_t>(index)]);
      }
      if (!value.is_number())
        fail("'" + name + "' is not a number here (it is " + value.dump() +
             "); arithmetic is on numbers, index a vector as name[i]");
      return value.get<double>();
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }
  double number() {
    // Decimal only (std::from_chars takes no hexadecimal, infinities or NaN here).
    const char* begin = text_.data() + pos_;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(begin, text_.data() + text_.size(), v);
    if (ec != std::errc() || end == begin) fail("expected a number");
    pos_ += static_cast<std::size_t>(end - begin);
    return v;
  }
  double call(const std::string& name) {
    std::vector<double> args;
    if (!eat(')')) {
      do args.push_back(expression());
      while (eat(','));
      if (!eat(')')) fail("expected ')' after the arguments of " + name);
    }
    using F1 = double (*)(double);
    static const std::map<std::string, F1> unary_functions = {
        {"sin", std::sin},   {"cos", std::cos},   {"tan", std::tan},     {"asin", std::asin},
        {"acos", std::acos}, {"atan", std::atan}, {"sinh", std::sinh},   {"cosh", std::cosh},
        {"tanh", std::tanh}, {"exp", std::exp},   {"log", std::log},     {"log10", std::log10},
        {"sqrt", std::sqrt}, {"abs", std::fabs},  {"floor", std::floor}, {"ceil", std::ceil}};
    if (auto it = unary_functions.find(name); it != unary_functions.end()) {
      if (args.size() != 1) fail(name + " takes 1 argument, got " + std::to_string(args.size()));
      return it->second(args[0]);
    }
    auto two = [&](const char* fn) {
      if (args.size() != 2)
        fail(std::string(fn) + " takes 2 arguments, got " + std::to_string(args.size()));
    };
    if (name == "atan2") return two("atan2"), std::atan2(args[0], args[1]);
    if (name == "pow") return two("pow"), std::pow(args[0], args[1]);
    if (name == "min" || name == "max") {  // of two or more arguments
      if (args.size() < 2)
        fail(name + " takes 2 or more arguments, got " + std::to_string(args.size()));
      return name == "min" ? *std::min_element(args.begin(), args.end())
                           : *std::max_element(args.begin(), args.end());
    }
    fail("unknown function '" + name + "'");
  }

  const std::string& text_;
  const NameLookup& lookup_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

Json evaluate_expression(const std::string& text, const NameLookup& lookup) {
  Parser parser(text, lookup);
  Json result = parser.parse();
  if (result.is_number() && !std::isfinite(result.get<double>()))
    throw DiagramError("expression '=" + text + "' is not finite");
  return result;
}

}  // namespace flotilla

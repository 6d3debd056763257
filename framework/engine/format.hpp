#pragma once
// Text in messages and generated files: numbers as a user would write them (the
// shortest form that reads back to the same double: "0.02", "3", "-inf", never
// std::to_string's "0.000000"), lists of names, quoted strings.
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "framework/engine/message_text.hpp"

namespace flotilla {

inline std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end);
}

// "a, b, c" (or with another separator) for a message; "none" for an empty list. Each
// name is shown escaped and, when long, shortened, and a long list ends in "... and N more"
// (shown_list, message_text.hpp).
inline std::string join_or_none(const std::vector<std::string>& items, const char* sep = ", ") {
  return shown_list(items, sep);
}

// A double-quoted string with '"' and '\\' escaped by '\\': a Graphviz ID and a gnuplot
// string literal alike.
inline std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace flotilla

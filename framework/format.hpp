#pragma once
// Numbers in messages, as a user would write them: the shortest form that reads
// back to the same double ("0.02", "3", "-inf"), never std::to_string's "0.000000".
#include <charconv>
#include <cmath>
#include <string>

namespace flotilla {

inline std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end);
}

}  // namespace flotilla

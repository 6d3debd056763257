#include "framework/io/json_shape.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "framework/engine/format.hpp"

namespace flotilla {

std::string type_name(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

bool is_identifier(const std::string& s) {
  if (s.empty() || s.size() > 256) return false;
  auto alpha = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (!alpha(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) {
    return alpha(c) || std::isdigit(static_cast<unsigned char>(c));
  });
}

void check_object(const Json& v, const SourceLocation& at, std::string_view expected,
                  std::initializer_list<std::string_view> allowed) {
  if (!v.is_object())
    throw DiagramError(at.pointer.empty() ? SourceLocation{at.file, "/"} : at,
                       "expected " + std::string(expected) + ", got " + type_name(v));
  for (const auto& [k, value] : v.items())
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::vector<std::string> sorted(allowed.begin(), allowed.end());
      std::sort(sorted.begin(), sorted.end());
      throw DiagramError(at / ("/" + k),
                         "unknown key '" + k + "' (allowed here: " + join_or_none(sorted) + ")");
    }
}

std::string string_at(const Json& obj, const std::string& key, const SourceLocation& at) {
  const Json& v = obj.at(key);
  if (!v.is_string())
    throw DiagramError(at / ("/" + key), "expected a string, got " + type_name(v));
  return v.get<std::string>();
}

const Json& array_at(const Json& obj, const std::string& key, const SourceLocation& at) {
  const Json& v = obj.at(key);
  if (!v.is_array()) throw DiagramError(at / ("/" + key), "expected an array, got " + type_name(v));
  return v;
}

}  // namespace flotilla

#pragma once
// Parameter conversions shared by the generic blocks' registry factories (lists of
// indices, vectors whose scalars broadcast to a common width) and the
// formatting of numbers in their error messages. Used only when a block is made,
// never on the right-hand-side path.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "framework/engine/format.hpp"
#include "framework/engine/params.hpp"

namespace flotilla::blocks::detail {

using flotilla::format_number;

// A limit that does not limit: the default of the saturation and integrator limits.
inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// 1 / time_constant, after checking that the time constant is a positive number (for the
// first-order blocks, which integrate with its inverse).
inline double inverse_of_time_constant(double time_constant) {
  if (!(time_constant > 0.0) || !std::isfinite(time_constant))
    throw DiagramError("time_constant must be a positive number, got " +
                       format_number(time_constant));
  return 1.0 / time_constant;
}

// A non-empty array of 0-based indices into a signal (a single integer is a list of one):
// integers from 0 to kMaxPortWidth - 1.
inline std::vector<int> index_list(const Params& p, const std::string& key) {
  const Json& v = p.raw(key);
  const Json items = v.is_array() ? v : Json::array({v});
  if (items.empty()) throw p.error(key, "expected a non-empty array of integers, got " + v.dump());
  std::vector<int> out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string path = v.is_array() ? key + "/" + std::to_string(i) : key;
    const Json& x = items[i];
    const double d = x.is_number() ? x.get<double>() : 0.5;
    if (std::floor(d) != d || d < 0 || d >= static_cast<double>(kMaxPortWidth))
      throw p.error(path, "expected an integer >= 0, got " + x.dump());
    out.push_back(static_cast<int>(d));
  }
  return out;
}

// The common width of vector parameters whose scalars broadcast: the "width"
// parameter when given, else the longest of the arrays among `keys` (1 if none).
// Read each parameter afterwards with p.vector(key, width), which broadcasts a
// number and rejects an array of another length, naming it.
inline int broadcast_width(const Params& p, std::initializer_list<const char*> keys) {
  if (p.has("width")) return p.width("width");
  std::size_t width = 1;
  for (const char* key : keys)
    if (p.has(key) && p.raw(key).is_array()) width = std::max(width, p.raw(key).size());
  return static_cast<int>(width);
}

}  // namespace flotilla::blocks::detail

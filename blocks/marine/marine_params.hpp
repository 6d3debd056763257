#pragma once
// Checks shared by the marine blocks' constructors. Used only when a block is made,
// never on the right-hand-side path.
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"

namespace flotilla::blocks::detail {

// `value`, after checking that every entry is finite (the message names `name`).
inline Eigen::Vector3d finite_3vector(const Eigen::Vector3d& value, const std::string& name) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(value[i]))
      throw DiagramError(name + " must be finite, got " + name + "[" + std::to_string(i) +
                         "] = " + format_number(value[i]));
  return value;
}

}  // namespace flotilla::blocks::detail

#pragma once
// Reading a diagram's JSON (one generated or written by a command) in the tests.
#include <stdexcept>
#include <string>

#include "framework/engine/params.hpp"

namespace flotilla::test {

// The block of `diagram` named `name`; std::out_of_range if it has none.
inline const Json& block_named(const Json& diagram, const std::string& name) {
  for (const Json& b : diagram["blocks"])
    if (b["name"] == name) return b;
  throw std::out_of_range("no block " + name);
}

}  // namespace flotilla::test

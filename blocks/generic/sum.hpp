#pragma once
#include <string>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = s1 u1 + s2 u2 + ... + sn un, with the signs s_i given as a string such as "+-+"
// (one character per input, '+' or '-'). Inputs u1..un and y all have `width`.
class Sum final : public Block {
 public:
  Sum(const std::string& signs, int width);
  void outputs(const Context& ctx) const override;
  std::optional<SignedSum> signed_sum() const override;  // the same sum, its signs

 private:
  bool negative(std::size_t i) const { return signs_[i] == '-'; }
  // The signs as given, "+-+": a short string is stored inside the object (libstdc++
  // holds up to 15 characters), so that the simulator's loop reads them from the block's
  // own cache line.
  std::string signs_;
};

}  // namespace flotilla::blocks

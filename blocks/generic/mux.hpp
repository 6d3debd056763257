#pragma once
#include <vector>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = [u1; u2; ...; un], the concatenation of inputs of the given widths.
class Mux final : public Block {
 public:
  explicit Mux(const std::vector<int>& widths);
  void outputs(const Context& ctx) const override;
};

}  // namespace flotilla::blocks

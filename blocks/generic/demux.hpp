#pragma once
#include <vector>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// [y1; y2; ...; yn] = u: splits u into consecutive outputs of the given widths.
class Demux final : public Block {
 public:
  explicit Demux(const std::vector<int>& widths);
  void outputs(const Context& ctx) const override;
};

}  // namespace flotilla::blocks

#pragma once
#include <vector>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y[i] = u[indices[i]], indices 0-based into u of `width`; an index may repeat.
class Selector final : public Block {
 public:
  Selector(std::vector<int> indices, int width);
  void outputs(const Context& ctx) const override;

 private:
  std::vector<int> indices_;
};

}  // namespace flotilla::blocks

#pragma once
#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = ||u||_2, the Euclidean norm of the input (direct feedthrough).
class Norm final : public Block {
 public:
  explicit Norm(int width);
  void outputs(const Context& ctx) const override;
};

}  // namespace flotilla::blocks

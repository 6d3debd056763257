#pragma once
#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = u1 .* u2 .* ... .* un, element-wise. Inputs u1..un and y all have `width`.
class Product final : public Block {
 public:
  Product(int inputs, int width);
  void outputs(const Context& ctx) const override;
};

}  // namespace flotilla::blocks

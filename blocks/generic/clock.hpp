#pragma once
#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// y = t, the simulation time. No inputs, width 1.
class Clock final : public Block {
 public:
  Clock();
  void outputs(const Context& ctx) const override;
};

}  // namespace flotilla::blocks

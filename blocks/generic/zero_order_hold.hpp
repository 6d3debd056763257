#pragma once
#include "framework/engine/block.hpp"
#include "framework/engine/sample_time.hpp"

namespace flotilla::blocks {

// y(t) = u(t_k) for t in [t_k, t_{k+1}), t_k = offset + k period: u sampled at each hit
// and held. The output reads u at the hit itself (direct feedthrough); holding between
// hits is the simulator's (a discrete block's outputs() runs only at its hits), so the
// block needs no discrete state of its own.
class ZeroOrderHold final : public Block {
 public:
  ZeroOrderHold(SampleTime sample_time, int width);
  void outputs(const Context& ctx) const override;
};

}  // namespace flotilla::blocks

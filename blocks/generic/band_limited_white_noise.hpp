#pragma once
#include <Eigen/Core>
#include <cstdint>

#include "framework/engine/block.hpp"
#include "framework/engine/sample_time.hpp"

namespace flotilla::blocks {

// Band-limited white noise (docs/scenario.md, section 2): y is constant on each
// [t_k, t_{k+1}), y[c] = sigma[c] n_k[c] with n_k[c] standard normal. At sample
// k = 0, 1, 2, ... the block draws n_k[0], ..., n_k[width - 1] in that order from one
// SplitMix64 stream seeded with `seed` (framework/engine/random.hpp), so n_k[c] is the normal
// of index k * width + c of that stream.
//
// The sample counter k is the block's one discrete state (a double counts exactly up
// to 2^53); outputs() computes sample k from k alone and update() increments k. The
// block holds no mutable state, so one built diagram can serve any number of runs.
class BandLimitedWhiteNoise final : public Block {
 public:
  // sigma: the standard deviation of each held sample, one per output element (>= 0).
  BandLimitedWhiteNoise(Eigen::VectorXd sigma, SampleTime sample_time, std::uint64_t seed);
  void outputs(const Context& ctx) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;
  void update(const Context& ctx, VectorMap xd_next) const override;

  std::uint64_t seed() const { return seed_; }

 private:
  Eigen::VectorXd sigma_;
  std::uint64_t seed_;
};

}  // namespace flotilla::blocks

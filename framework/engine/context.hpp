#pragma once
// The values a block computes from: time, its states, its inputs, and where its
// outputs go. A Context is a view into buffers owned by the Simulator (one
// contiguous signal buffer, one continuous state vector handed over by the
// integrator, one discrete state vector); the Block itself holds structure only.
//
// All accessors are O(1) pointer arithmetic: nothing here allocates or looks
// anything up by name, so the right-hand-side path stays allocation-free.
#include <Eigen/Core>
#include <span>

namespace flotilla {

using ConstVectorMap = Eigen::Map<const Eigen::VectorXd>;
using VectorMap = Eigen::Map<Eigen::VectorXd>;

// A contiguous slice of doubles in one of the simulator's buffers.
struct Slice {
  double* data = nullptr;
  int size = 0;
};

// The values shared by every block's context: the current time and the base of
// the continuous state vector (which the integrator may move between calls).
struct SharedValues {
  double time = 0.0;
  const double* continuous_state = nullptr;
  const double* discrete_state = nullptr;
  const double* modes = nullptr;  // every block's modes (see Block::declare_modes)
};

class Context {
 public:
  Context() = default;
  Context(const SharedValues* shared, std::span<const Slice> inputs, std::span<const Slice> outputs,
          int state_offset, int state_size, int discrete_offset, int discrete_size,
          int mode_offset = 0, int mode_size = 0)
      : shared_(shared),
        inputs_(inputs),
        outputs_(outputs),
        state_offset_(state_offset),
        state_size_(state_size),
        discrete_offset_(discrete_offset),
        discrete_size_(discrete_size),
        mode_offset_(mode_offset),
        mode_size_(mode_size) {}

  double time() const { return shared_->time; }

  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }

  ConstVectorMap input(int i) const { return {inputs_[i].data, inputs_[i].size}; }
  VectorMap output(int i) const { return {outputs_[i].data, outputs_[i].size}; }

  ConstVectorMap state() const { return {shared_->continuous_state + state_offset_, state_size_}; }
  ConstVectorMap discrete_state() const {
    return {shared_->discrete_state + discrete_offset_, discrete_size_};
  }
  // The block's modes, set by its zero-crossing handler and held between events.
  ConstVectorMap modes() const { return {shared_->modes + mode_offset_, mode_size_}; }

 private:
  const SharedValues* shared_ = nullptr;
  std::span<const Slice> inputs_;
  std::span<const Slice> outputs_;
  int state_offset_ = 0;
  int state_size_ = 0;
  int discrete_offset_ = 0;
  int discrete_size_ = 0;
  int mode_offset_ = 0;
  int mode_size_ = 0;
};

}  // namespace flotilla

#include "framework/engine/block.hpp"

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"

namespace flotilla {

int Block::input_index(const std::string& name) const {
  for (std::size_t i = 0; i < declared_->inputs.size(); ++i)
    if (declared_->inputs[i].name == name) return static_cast<int>(i);
  return -1;
}

int Block::output_index(const std::string& name) const {
  for (std::size_t i = 0; i < declared_->outputs.size(); ++i)
    if (declared_->outputs[i].name == name) return static_cast<int>(i);
  return -1;
}

void Block::initial_conditions(const Context&, VectorMap x0, VectorMap xd0) const {
  x0.setZero();
  xd0.setZero();
}

int Block::declare_input(std::string name, int width) {
  if (width < 1) throw DiagramError("input port '" + name + "' must have width >= 1");
  declared_->inputs.push_back({std::move(name), width});
  return static_cast<int>(declared_->inputs.size()) - 1;
}

int Block::declare_output(std::string name, int width, bool direct_feedthrough) {
  std::vector<int> all;
  if (direct_feedthrough)
    for (std::size_t i = 0; i < declared_->inputs.size(); ++i) all.push_back(static_cast<int>(i));
  return declare_output(std::move(name), width, std::move(all));
}

int Block::declare_output(std::string name, int width, std::vector<int> feedthrough_inputs) {
  if (width < 1) throw DiagramError("output port '" + name + "' must have width >= 1");
  for (int i : feedthrough_inputs)
    if (i < 0 || i >= static_cast<int>(declared_->inputs.size()))
      throw std::logic_error("output '" + name + "' depends on undeclared input " +
                             std::to_string(i) + " (declare inputs before outputs)");
  declared_->outputs.push_back({std::move(name), width, std::move(feedthrough_inputs)});
  return static_cast<int>(declared_->outputs.size()) - 1;
}

void Block::outputs(const Context& ctx) const {
  if (!declared_->outputs_per_port)
    throw std::logic_error("a block must override outputs() or declare its outputs per port");
  for (int p = 0; p < static_cast<int>(declared_->outputs.size()); ++p) output(ctx, p);
}

void Block::output(const Context&, int) const {
  throw std::logic_error("a block that declares outputs per port must override output()");
}

void Block::declare_discrete_state(int size, SampleTime sample_time) {
  if (!(sample_time.period > 0.0))
    throw DiagramError("sample period must be positive, got " + format_number(sample_time.period));
  if (!(sample_time.offset >= 0.0) || !(sample_time.offset < sample_time.period))
    throw DiagramError("sample offset must be in [0, period), got " +
                       format_number(sample_time.offset));
  declared_->discrete_states = size;
  declared_->sample_time = sample_time;
}

void Block::check_declarations(const std::string& name, const SourceLocation& origin) const {
  if (is_discrete() && continuous_state_size() > 0) {
    const std::string message =
        "block '" + name + "' has a sample time and continuous state; a block is one or the other";
    throw origin.empty() ? DiagramError(message) : DiagramError(origin, message);
  }
  if (is_discrete() && zero_crossing_count() > 0) {
    const std::string message = "block '" + name +
                                "' has a sample time and zero crossings; only a continuous "
                                "block's surfaces are located";
    throw origin.empty() ? DiagramError(message) : DiagramError(origin, message);
  }
}

void Block::declare_modes(int count) {
  if (count < 0) throw DiagramError("a block's mode count must be >= 0");
  declared_->modes = count;
}

const char* to_string(CrossingDirection direction) {
  switch (direction) {
    case CrossingDirection::kRising:
      return "rising";
    case CrossingDirection::kFalling:
      return "falling";
    case CrossingDirection::kEither:
      return "either";
  }
  return "?";
}

}  // namespace flotilla

#include "framework/engine/diagram_builder.hpp"

#include <utility>

#include "framework/engine/buffer_layout.hpp"
#include "framework/engine/schedule.hpp"
#include "framework/engine/wiring.hpp"

namespace flotilla {

namespace {

// A subsystem port: a pass-through that the build removes.
class PortBlock final : public Block {
 public:
  explicit PortBlock(int width) {
    declare_input("u", width);
    declare_output("y", width, true);
  }
  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.input(0); }
};

}  // namespace

Block& DiagramBuilder::add(const std::string& name, std::unique_ptr<Block> block,
                           SourceLocation origin, std::string type, StateOptions state_options) {
  if (name.empty() || name.find('.') != std::string::npos)
    throw DiagramError(
        located_error(origin, "block name '" + name + "' must be non-empty and contain no '.'"));
  const auto [existing, inserted] = entry_index_.emplace(name, static_cast<int>(entries_.size()));
  if (!inserted)
    throw DiagramError(located_error(origin, "duplicate block name '" + name +
                                                 "' (first declared at " +
                                                 entries_[existing->second].origin.text() + ")"));
  entries_.push_back({name, std::move(origin), std::move(block), std::move(type), false, "",
                      std::move(state_options)});
  return *entries_.back().block;
}

void DiagramBuilder::add_port(const std::string& name, int width, std::string description,
                              SourceLocation origin) {
  if (width < 1)
    throw DiagramError(
        located_error(origin, description + ": width must be >= 1, got " + std::to_string(width)));
  add(name, std::make_unique<PortBlock>(width), std::move(origin));
  entries_.back().is_port = true;
  entries_.back().description = std::move(description);
}

void DiagramBuilder::connect(std::string from, std::string to, SourceLocation origin) {
  connections_.push_back({std::move(from), std::move(to), std::move(origin)});
}

System DiagramBuilder::build() && {
  const Drivers drivers = resolve_connections(entries_, entry_index_, connections_);
  check_unconnected_inputs(entries_, drivers);
  const Schedule order = schedule(entries_, drivers);
  return System(lay_out_buffers(entries_, drivers, order));
}

}  // namespace flotilla

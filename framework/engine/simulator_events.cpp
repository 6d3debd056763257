// The Simulator's state events: the blocks' zero-crossing surfaces gathered for the
// integrator's root finding, and what happens at a located crossing.
//
// At a crossing at time t (CVODE's root, in the one step that found it):
//  1. the continuous blocks' outputs at (t, x(t)), discrete outputs held;
//  2. the handlers of the blocks with a surface that crossed, in execution order (the
//     order of the blocks' first outputs; blocks without outputs after, by index), each
//     called once with all its surfaces that crossed; each sees the values of step 1,
//     whatever an earlier handler of the same event changed (its own states and modes);
//  3. one row per block in the event log (time, block, its crossings);
//  4. unless a handler asked to stop: the integrator re-initialised at (t, x) as changed,
//     and then, if t is an output time or a sample hit, that as usual (the row shows the
//     state after the event).
#include <algorithm>
#include <cmath>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla {

namespace {

int cvode_direction(CrossingDirection d) {
  switch (d) {
    case CrossingDirection::kRising:
      return 1;
    case CrossingDirection::kFalling:
      return -1;
    case CrossingDirection::kEither:
      return 0;
  }
  return 0;
}

}  // namespace

void Simulator::gather_zero_crossings() {
  const auto& blocks = system_.blocks();
  std::vector<char> with_surfaces(blocks.size(), 0);
  std::size_t widest = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = *blocks[b].block;
    crossing_offsets_.push_back(static_cast<int>(crossing_directions_.size()));
    for (const ZeroCrossingSurface& surface : block.zero_crossing_surfaces())
      crossing_directions_.push_back(cvode_direction(surface.direction));
    if (block.zero_crossing_count() == 0) continue;
    with_surfaces[b] = 1;
    widest = std::max(widest, block.zero_crossing_surfaces().size());
    const SystemBlock& sb = blocks[b];
    if (settings_.method == Method::kRk4)
      throw DiagramError(sb.origin + ": block '" + sb.name +
                         "' has zero crossings, which need a variable-step method (bdf or "
                         "adams): the fixed-step rk4 does not locate them");
    if (system_.state_size() == 0)
      throw DiagramError(sb.origin + ": block '" + sb.name +
                         "' has zero crossings, which are located only in a diagram with "
                         "continuous states");
  }
  if (crossing_directions_.empty()) return;
  crossings_.reserve(widest);
  crossing_steps_ = steps_read_by(system_, continuous_steps_, with_surfaces);
  for (const OutputStep& step : system_.execution_order())
    if (with_surfaces[step.block] != 0) {
      crossing_blocks_.push_back(step.block);
      with_surfaces[step.block] = 0;
    }
  for (std::size_t b = 0; b < blocks.size(); ++b)
    if (with_surfaces[b] != 0) crossing_blocks_.push_back(static_cast<int>(b));
}

// CVODE's root function: the outputs the surfaces read at (t, x), then every surface.
int Simulator::zero_crossings(double t, const double* x, double* g) {
  shared_.time = t;
  shared_.continuous_state = x;
  const auto& blocks = system_.blocks();
  run_steps(crossing_steps_);
  for (int b : crossing_blocks_) {
    const Block& block = *blocks[b].block;
    block.zero_crossings(contexts_[b],
                         std::span<double>(g + crossing_offsets_[b],
                                           static_cast<std::size_t>(block.zero_crossing_count())));
  }
  return 0;
}

// The event at run.t, where the integrator stopped at a zero crossing. Returns false when
// a handler asked to end the run (the result's message says which and why).
bool Simulator::zero_crossing_event(RunState& run) {
  const auto& blocks = system_.blocks();
  const std::span<const int> found = run.integrator->zero_crossings_found();
  shared_.time = run.t;
  shared_.continuous_state = x_.data();
  compute_outputs(continuous_steps_, false);
  const std::vector<double> x_at_event = x_;
  const std::vector<double> modes_at_event = modes_;
  bool stop = false;
  for (int b : crossing_blocks_) {
    const SystemBlock& sb = blocks[b];
    const Block& block = *sb.block;
    crossings_.clear();
    std::string what;
    for (int i = 0; i < block.zero_crossing_count(); ++i) {
      const int sign = found[static_cast<std::size_t>(crossing_offsets_[b] + i)];
      if (sign == 0) continue;
      const CrossingDirection d =
          sign > 0 ? CrossingDirection::kRising : CrossingDirection::kFalling;
      crossings_.push_back({i, d});
      const std::string& name = block.zero_crossing_surfaces()[i].name;
      what += (what.empty() ? "" : " ") + (name.empty() ? "" : name + ":") + to_string(d);
    }
    if (crossings_.empty()) continue;
    // The handler reads the values at the event (ctx) and writes its own part of x_ and
    // modes_: the context reads the copies taken before any handler ran.
    shared_.continuous_state = x_at_event.data();
    shared_.modes = modes_at_event.data();
    EventContext event(crossings_, x_.data() + sb.state_offset, block.continuous_state_size(),
                       modes_.data() + mode_offsets_[b], block.mode_size());
    block.on_zero_crossing(contexts_[b], event);
    shared_.continuous_state = x_.data();
    shared_.modes = modes_.data();
    ++run.result.stats.events;
    if (run.events != nullptr) run.events->event(run.t, sb.name, what);
    if (event.stop_requested() && !stop) {
      stop = true;
      run.result.message = "stopped by block '" + sb.name + "' at t = " + format_number(run.t) +
                           (event.stop_reason().empty() ? "" : ": " + event.stop_reason());
    }
  }
  if (run.events != nullptr) run.events->flush();
  for (double v : x_)
    if (!std::isfinite(v))
      throw SolverError("a zero-crossing handler left a state that is not finite", run.t);
  if (stop) return false;
  run.integrator->reset(run.t, x_);
  ++run.result.stats.reinitializations;
  return true;
}

}  // namespace flotilla

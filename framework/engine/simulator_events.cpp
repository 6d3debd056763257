// The Simulator's events: the blocks' zero-crossing surfaces (those the integrator locates
// and those only watched at the end of each step), their time events, their major steps,
// and what happens at each.
//
// At a time t where the integrator stopped, in this order:
//  1. a located zero crossing (CVODE's root, in the one step that found it): the
//     continuous outputs at (t, x(t)), then the handlers of the blocks with a surface that
//     crossed, in execution order (the order of the blocks' first outputs; blocks without
//     outputs after, by index), each called once with all its surfaces that crossed; each
//     sees the values before any handler of the event ran; one row per block in the event
//     log (time, block, its crossings);
//  2. the time events due at t (Step, Pulse, Ramp), in block order;
//  0. first, except at a located crossing, a major step with the values the integrator
//     arrived with (the end of the step that led here: RateLimiter's memory takes the
//     value before a Step's jump);
//  3. after 1 or 2, or at a sample hit (its discrete outputs computed), a major step again:
//     the watched surfaces (blocks whose detection is off) compared with their values at
//     the last major step, and the handlers of those that changed sign in their direction
//     run as in 1; then the blocks' major_step(), in execution order, with the outputs as
//     changed (a block whose input jumped at the event re-tests it there; EventContext's
//     after_event() tells this call from 0), and every block's next time event asked again;
//  4. then, if t is an output time, the row (the values after the events); at a sample hit
//     the discrete updates; the integrator re-initialised once if anything changed. A
//     block that asked to stop ends the run after that (status "stopped").
// A major step is: the end of every integrator step (for a diagram with blocks that
// declare major steps or watched surfaces), every event, every sample hit, the start.
// Without root finding (rk4, or no continuous state) every stop is one.
#include <algorithm>
#include <cmath>
#include <limits>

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

// The crossing of a watched surface between two major steps: rising from negative to
// non-negative, falling from positive to non-positive; 0 when none (in its direction).
int watched_crossing(double before, double now, CrossingDirection d) {
  if (before < 0.0 && now >= 0.0 && d != CrossingDirection::kFalling) return 1;
  if (before > 0.0 && now <= 0.0 && d != CrossingDirection::kRising) return -1;
  return 0;
}

}  // namespace

void refuse_fixed_step(const SolverSettings& settings, const SystemBlock& sb,
                       const std::string& what, const std::string& why) {
  if (settings.method != Method::kRk4) return;
  throw DiagramError(sb.origin + ": block '" + sb.name + "' has " + what +
                     ", which need a variable-step method (bdf or adams): the fixed-step rk4 " +
                     why);
}

void Simulator::gather_zero_crossings() {
  const auto& blocks = system_.blocks();
  std::vector<char> located(blocks.size(), 0);
  std::vector<char> watched(blocks.size(), 0);
  std::size_t widest = 0;
  crossing_offsets_.assign(blocks.size(), 0);
  watched_offsets_.assign(blocks.size(), 0);
  crossing_directions_.clear();
  watched_now_.clear();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const SystemBlock& sb = blocks[b];
    const Block& block = *sb.block;
    if (block.zero_crossing_count() == 0) continue;
    widest = std::max(widest, block.zero_crossing_surfaces().size());
    // rk4 and a diagram without continuous states have no root finding: every surface is
    // watched there, at each stop of the run (output times, hits, time events).
    const ZeroCrossingControl control = settings_.zero_crossing_control;
    const bool can_locate = settings_.method != Method::kRk4 && system_.state_size() > 0;
    const bool locate = can_locate && (control == ZeroCrossingControl::kEnableAll ||
                                       (control == ZeroCrossingControl::kUseLocalSettings &&
                                        sb.state_options.zero_crossing_detection));
    std::vector<int>& offsets = locate ? crossing_offsets_ : watched_offsets_;
    offsets[b] = static_cast<int>(locate ? crossing_directions_.size() : watched_now_.size());
    for (const ZeroCrossingSurface& surface : block.zero_crossing_surfaces()) {
      if (locate)
        crossing_directions_.push_back(cvode_direction(surface.direction));
      else
        watched_now_.push_back(0.0);
    }
    (locate ? located : watched)[b] = 1;
  }
  crossings_.reserve(widest);
  found_.assign(widest, 0);
  watched_before_ = watched_now_;
  consecutive_.assign(blocks.size(), {-std::numeric_limits<double>::infinity(), 0});
  crossing_steps_ = calls(steps_read_by(system_, continuous_order_, located));
  crossing_blocks_ = in_execution_order(located);
  watched_blocks_ = in_execution_order(watched);
}

void Simulator::gather_time_events_and_major_steps() {
  const auto& blocks = system_.blocks();
  std::vector<char> stepping(blocks.size(), 0);
  time_event_blocks_.clear();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = *blocks[b].block;
    if (block.has_time_events()) time_event_blocks_.push_back(static_cast<int>(b));
    if (block.has_major_steps()) stepping[b] = 1;
  }
  next_time_events_.assign(time_event_blocks_.size(), std::numeric_limits<double>::infinity());
  major_step_blocks_ = in_execution_order(stepping);
}

// The blocks marked, in execution order (by their first output); those without outputs
// after, by index.
std::vector<int> Simulator::in_execution_order(std::vector<char> marked) const {
  std::vector<int> order;
  for (const OutputStep& step : system_.execution_order())
    if (marked[step.block] != 0) {
      order.push_back(step.block);
      marked[step.block] = 0;
    }
  for (std::size_t b = 0; b < marked.size(); ++b)
    if (marked[b] != 0) order.push_back(static_cast<int>(b));
  return order;
}

// CVODE's root function: the outputs the surfaces read at (t, x), then every surface.
int Simulator::zero_crossings(double t, const double* x, double* g) {
  shared_.time = t;
  shared_.continuous_state = x;
  const auto& blocks = system_.blocks();
  run_steps(crossing_steps_);
  for (int b : crossing_blocks_) {
    const Block& block = *blocks[b].block;
    block.zero_crossings(context(b),
                         std::span<double>(g + crossing_offsets_[b],
                                           static_cast<std::size_t>(block.zero_crossing_count())));
  }
  return 0;
}

// One block's handler at run.t, for its surfaces with a non-zero entry in `signs` (1
// rising, -1 falling; one per surface). The handler reads x_at_event and modes_at_event
// and writes x_ and modes_. Counts, logs and guards the event. Returns whether any crossed.
bool Simulator::handle_crossings(RunState& run, int b, std::span<const int> signs,
                                 const std::vector<double>& x_at_event,
                                 const std::vector<double>& modes_at_event) {
  const SystemBlock& sb = system_.blocks()[b];
  const Block& block = *sb.block;
  crossings_.clear();
  std::string what;
  for (int i = 0; i < block.zero_crossing_count(); ++i) {
    if (signs[static_cast<std::size_t>(i)] == 0) continue;
    const CrossingDirection d = signs[static_cast<std::size_t>(i)] > 0
                                    ? CrossingDirection::kRising
                                    : CrossingDirection::kFalling;
    crossings_.push_back({i, d});
    const std::string& name = block.zero_crossing_surfaces()[i].name;
    what += (what.empty() ? "" : " ") + (name.empty() ? "" : name + ":") + to_string(d);
  }
  if (crossings_.empty()) return false;
  guard_against_chattering(run, b);
  shared_.continuous_state = x_at_event.data();
  shared_.modes = modes_at_event.data();
  EventContext event(crossings_, x_.data() + sb.state_offset, block.continuous_state_size(),
                     modes_.data() + mode_offsets_[b], block.mode_size());
  block.on_zero_crossing(context(b), event);
  shared_.continuous_state = x_.data();
  shared_.modes = modes_.data();
  ++run.result.stats.events;
  if (run.events != nullptr) run.events->event(run.t, sb.name, what);
  note_stop(run, sb, event);
  return true;
}

// The chattering guard: more than max_consecutive_zero_crossings events of one block, each
// within the time tolerance of the one before, fail the run naming the block.
void Simulator::guard_against_chattering(const RunState& run, int b) {
  auto& [last, count] = consecutive_[static_cast<std::size_t>(b)];
  const double window = settings_.zero_crossing_time_tolerance * std::max(1.0, std::fabs(run.t));
  count = run.t - last <= window ? count + 1 : 1;
  last = run.t;
  if (count <= settings_.max_consecutive_zero_crossings) return;
  const SystemBlock& sb = system_.blocks()[b];
  throw SolverError(
      "block '" + sb.name + "' had " + std::to_string(count) +
          " zero crossings in a row, each within " + format_number(window) +
          " s of the one before, up to t = " + format_number(run.t) +
          ": chattering or Zeno behaviour. Say in the model what happens there (e.g. a "
          "bouncing ball's velocity set to zero below a threshold), add hysteresis, turn the "
          "block's \"zero_crossing_detection\" off, or raise "
          "solver.max_consecutive_zero_crossings (" +
          std::to_string(settings_.max_consecutive_zero_crossings) + ")",
      run.t);
}

void Simulator::note_stop(RunState& run, const SystemBlock& sb, const EventContext& event) {
  if (!event.stop_requested() || run.stop) return;
  run.stop = true;
  run.result.message = "stopped by block '" + sb.name + "' at t = " + format_number(run.t) +
                       (event.stop_reason().empty() ? "" : ": " + event.stop_reason());
}

// The located crossing at run.t (the integrator stopped there).
void Simulator::zero_crossing_event(RunState& run) {
  const auto& blocks = system_.blocks();
  const std::span<const int> found = run.integrator->zero_crossings_found();
  shared_.time = run.t;
  shared_.continuous_state = x_.data();
  compute_outputs(continuous_steps_, false);
  const std::vector<double> x_at_event = x_;
  const std::vector<double> modes_at_event = modes_;
  for (int b : crossing_blocks_) {
    const auto n = static_cast<std::size_t>(blocks[b].block->zero_crossing_count());
    handle_crossings(run, b, found.subspan(static_cast<std::size_t>(crossing_offsets_[b]), n),
                     x_at_event, modes_at_event);
  }
  if (run.events != nullptr) run.events->flush();
  run.changed = true;
}

// The time events due at run.t (the integrator stopped there: it is the earliest).
void Simulator::time_events(RunState& run) {
  shared_.time = run.t;
  for (std::size_t i = 0; i < time_event_blocks_.size(); ++i) {
    if (!same_event_time(next_time_events_[i], run.t)) continue;
    const int b = time_event_blocks_[i];
    const SystemBlock& sb = system_.blocks()[b];
    EventContext event({}, nullptr, 0, modes_.data() + mode_offsets_[b], sb.block->mode_size());
    sb.block->on_time_event(context(b), event);
    ++run.result.stats.time_events;
    note_stop(run, sb, event);
    run.changed = true;
  }
  schedule_time_events(run.t);
}

// Each time-event block's next time event after t.
void Simulator::schedule_time_events(double t) {
  shared_.time = t;
  for (std::size_t i = 0; i < time_event_blocks_.size(); ++i) {
    const int b = time_event_blocks_[i];
    const double next = system_.blocks()[b].block->next_time_event(context(b));
    if (!(next > t) || (std::isfinite(next) && same_event_time(next, t)))
      throw Error("block '" + system_.blocks()[b].name + "' gave its next time event at t = " +
                  format_number(next) + ", not after t = " + format_number(t));
    next_time_events_[i] = next;
  }
}

double Simulator::next_time_event() const {
  double next = std::numeric_limits<double>::infinity();
  for (double t : next_time_events_) next = std::min(next, t);
  return next;
}

// A major step at run.t: the watched surfaces, then the blocks' major_step(). After an
// event (the time events due at run.t handled), the time events are scheduled again: a
// block's major step may have learnt of a new one (a transport delay's delayed breaking
// point at run.t + delay).
void Simulator::major_step(RunState& run, bool after_event) {
  if (watched_blocks_.empty() && major_step_blocks_.empty()) return;
  const auto& blocks = system_.blocks();
  shared_.time = run.t;
  shared_.continuous_state = x_.data();
  compute_outputs(continuous_steps_, false);
  if (!watched_blocks_.empty() && watch_surfaces(run)) compute_outputs(continuous_steps_, false);
  for (int b : major_step_blocks_) {
    const SystemBlock& sb = blocks[b];
    EventContext event({}, nullptr, 0, modes_.data() + mode_offsets_[b], sb.block->mode_size(),
                       after_event);
    try {
      sb.block->major_step(context(b), event);
    } catch (const SolverError& e) {  // a block that ends the run as a failure (FromFile)
      throw SolverError("block '" + sb.name + "' failed the run: " + e.what(), e.time());
    }
    note_stop(run, sb, event);
  }
  if (after_event) schedule_time_events(run.t);
  // The watched surfaces as the modes now are: a surface that depends on its block's mode
  // jumps when the mode changes, which is no crossing.
  if (!watched_blocks_.empty()) {
    compute_outputs(continuous_steps_, false);
    evaluate_watched(watched_before_);
  }
}

void Simulator::evaluate_watched(std::vector<double>& g) {
  const auto& blocks = system_.blocks();
  for (int b : watched_blocks_) {
    const Block& block = *blocks[b].block;
    block.zero_crossings(context(b),
                         std::span<double>(g.data() + watched_offsets_[b],
                                           static_cast<std::size_t>(block.zero_crossing_count())));
  }
}

// The watched surfaces at run.t against their values at the last major step; the handlers
// of those that crossed. Returns whether any handler ran. Allocates only when one does.
bool Simulator::watch_surfaces(RunState& run) {
  const auto& blocks = system_.blocks();
  for (int b : watched_blocks_) {
    const Block& block = *blocks[b].block;
    block.zero_crossings(context(b),
                         std::span<double>(watched_now_.data() + watched_offsets_[b],
                                           static_cast<std::size_t>(block.zero_crossing_count())));
  }
  bool any = false;
  std::vector<double> x_at_event;
  std::vector<double> modes_at_event;
  for (int b : watched_blocks_) {
    const Block& block = *blocks[b].block;
    bool crossed = false;
    for (int i = 0; i < block.zero_crossing_count(); ++i) {
      const auto k = static_cast<std::size_t>(watched_offsets_[b] + i);
      found_[static_cast<std::size_t>(i)] = watched_crossing(
          watched_before_[k], watched_now_[k], block.zero_crossing_surfaces()[i].direction);
      crossed = crossed || found_[static_cast<std::size_t>(i)] != 0;
    }
    if (!crossed) continue;
    if (!any) {
      x_at_event = x_;
      modes_at_event = modes_;
    }
    any = true;
    handle_crossings(
        run, b,
        std::span<const int>(found_.data(), static_cast<std::size_t>(block.zero_crossing_count())),
        x_at_event, modes_at_event);
  }
  watched_before_ = watched_now_;
  if (any) {
    if (run.events != nullptr) run.events->flush();
    run.changed = true;
  }
  return any;
}

// The watched surfaces' values at the start, against which the first step compares.
void Simulator::start_watching() {
  evaluate_watched(watched_before_);
  std::fill(consecutive_.begin(), consecutive_.end(),
            std::pair{-std::numeric_limits<double>::infinity(), 0L});
}

}  // namespace flotilla

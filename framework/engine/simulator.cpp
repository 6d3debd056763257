#include "framework/engine/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "framework/engine/all_finite.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/failure_diagnosis.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/jacobian_pattern.hpp"

namespace flotilla {

std::string to_string(RunResult::Status status) {
  switch (status) {
    case RunResult::Status::kCompleted:
      return "completed";
    case RunResult::Status::kFailed:
      return "failed";
    case RunResult::Status::kInterrupted:
      return "interrupted";
    case RunResult::Status::kStopped:
      return "stopped";
  }
  return "?";
}

bool ran_to_end(RunResult::Status status) {
  return status == RunResult::Status::kCompleted || status == RunResult::Status::kStopped;
}

namespace {

bool same_time(double a, double b) {
  return same_event_time(a, b);
}

}  // namespace

Simulator::Simulator(const System& system, SolverSettings settings)
    : system_(system), settings_(std::move(settings)) {
  validate(settings_);
  const auto& blocks = system_.blocks();
  signals_.assign(static_cast<std::size_t>(system_.signal_size()), 0.0);
  x_.assign(static_cast<std::size_t>(system_.state_size()), 0.0);
  xd_.assign(static_cast<std::size_t>(system_.discrete_state_size()), 0.0);
  xd_next_ = xd_;
  hitting_.assign(blocks.size(), 0);
  hit_times_.assign(system_.sample_times().size(), 0.0);
  blocks_by_rate_.resize(system_.sample_times().size());
  input_slices_.resize(blocks.size());
  output_slices_.resize(blocks.size());
  std::size_t slice_count = 0;
  for (const SystemBlock& sb : blocks)
    slice_count += sb.input_offsets.size() + sb.output_offsets.size();
  slices_.reserve(slice_count);  // the spans below point into it: no reallocation
  shared_.continuous_state = x_.data();
  shared_.discrete_state = xd_.data();
  // Slices and contexts in execution order (each block where its first output is computed),
  // the order in which the loops read them.
  const std::vector<int> layout = in_execution_order(std::vector<char>(blocks.size(), 1));
  context_storage_.reserve(blocks.size());  // contexts_ points into it: no reallocation
  contexts_.assign(blocks.size(), nullptr);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    mode_offsets_.push_back(static_cast<int>(modes_.size()));
    modes_.resize(modes_.size() + static_cast<std::size_t>(blocks[b].block->mode_size()), 0.0);
  }
  for (int b : layout) {
    const SystemBlock& sb = blocks[b];
    const Block& block = *sb.block;
    const std::size_t first_input = slices_.size();
    for (std::size_t i = 0; i < sb.input_offsets.size(); ++i)
      slices_.push_back({signals_.data() + sb.input_offsets[i], block.input_ports()[i].width});
    const std::size_t first_output = slices_.size();
    for (std::size_t i = 0; i < sb.output_offsets.size(); ++i)
      slices_.push_back({signals_.data() + sb.output_offsets[i], block.output_ports()[i].width});
    input_slices_[b] = std::span<Slice>(slices_.data() + first_input, sb.input_offsets.size());
    output_slices_[b] = std::span<Slice>(slices_.data() + first_output, sb.output_offsets.size());
    contexts_[b] = &context_storage_.emplace_back(&shared_, input_slices_[b], output_slices_[b],
                                                  sb.state_offset, block.continuous_state_size(),
                                                  sb.discrete_offset, block.discrete_state_size(),
                                                  mode_offsets_[b], block.mode_size());
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const SystemBlock& sb = blocks[b];
    if (sb.block->continuous_state_size() > 0) stateful_blocks_.push_back(static_cast<int>(b));
    if (sb.sample_time_index >= 0)
      blocks_by_rate_[sb.sample_time_index].push_back(static_cast<int>(b));
  }
  shared_.modes = modes_.data();
  for (const OutputStep& step : system_.execution_order())
    if (!blocks[step.block].block->is_discrete()) continuous_order_.push_back(step);
  std::vector<char> with_state(blocks.size(), 0);
  for (int b : stateful_blocks_) with_state[b] = 1;
  bind_signed_sums(layout);
  bind_plain_integrators(layout);
  all_steps_ = calls(system_.execution_order());
  continuous_steps_ = calls(continuous_order_);
  rhs_steps_ = calls(steps_read_by(system_, continuous_order_, with_state));
  derivatives_ = derivative_calls(system_, contexts_, stateful_blocks_);
  for (DerivativeCall& d : derivatives_)
    if (state_copy_of_[static_cast<std::size_t>(d.index)] >= 0)
      d.copied_input = &input_slices_[static_cast<std::size_t>(d.index)][0];
  read_block_options();
}

void Simulator::gather_state_options() {
  const auto& blocks = system_.blocks();
  const bool any_atol = std::any_of(blocks.begin(), blocks.end(), [](const SystemBlock& sb) {
    return !sb.state_options.absolute_tolerance.empty();
  });
  const bool any_nonnegative = std::any_of(blocks.begin(), blocks.end(), [](const SystemBlock& sb) {
    return sb.state_options.nonnegative;
  });
  const auto n = static_cast<std::size_t>(system_.state_size());
  absolute_tolerances_.clear();
  constraints_.clear();
  if (any_atol) absolute_tolerances_.assign(n, settings_.absolute_tolerance);
  if (any_nonnegative) constraints_.assign(n, 0.0);
  for (const SystemBlock& sb : blocks) {
    const int size = sb.block->continuous_state_size();
    for (int i = 0; i < size; ++i) {
      const auto k = static_cast<std::size_t>(sb.state_offset + i);
      if (any_atol)
        absolute_tolerances_[k] = sb.state_options.tolerance_of(i, settings_.absolute_tolerance);
      if (sb.state_options.nonnegative) constraints_[k] = 1.0;
    }
    if (sb.state_options.nonnegative)
      refuse_fixed_step(settings_, sb, "\"nonnegative\" states",
                        "cannot reject a step that makes a state negative");
  }
}

const SparsityPattern* Simulator::jacobian_pattern() {
  if (!pattern_) pattern_ = flotilla::jacobian_pattern(system_);
  return &*pattern_;
}

std::vector<StepCall> Simulator::calls(const std::vector<OutputStep>& steps) const {
  std::vector<StepCall> calls = step_calls(system_, contexts_, steps);
  for (StepCall& call : calls)
    if (const int k = signed_sum_of_[static_cast<std::size_t>(call.index)]; k >= 0)
      call.sum = &signed_sums_[static_cast<std::size_t>(k)];
    else if (const int c = state_copy_of_[static_cast<std::size_t>(call.index)]; c >= 0)
      call.state_copy = &state_copies_[static_cast<std::size_t>(c)];
  return calls;
}

void Simulator::compute_outputs(const std::vector<StepCall>& steps, bool at_hit) {
  const double t = shared_.time;
  for (const StepCall& step : steps) {
    if (step.discrete) {
      if (!(at_hit && hitting_[step.index])) continue;
      // A discrete block sees its own tick exactly, even when another rate's hit
      // within rounding of it was taken as the event time.
      shared_.time = hit_times_[step.rate];
    }
    step.run();
    shared_.time = t;
  }
}

// The outputs of `steps` at the current values, nothing skipped (the right-hand side's and
// the root function's: allocates nothing).
void Simulator::run_steps(const std::vector<StepCall>& steps) {
  // The block a few steps ahead is fetched early if it will be called: blocks live wherever
  // the loader allocated them, so the hardware cannot guess their addresses (a diagram of
  // 10^5 blocks misses the cache on each one otherwise). The loops' own calls (a signed
  // sum, a state copy) read arrays in execution order instead.
  constexpr std::size_t kAhead = 8;
  const std::size_t n = steps.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) {
      const StepCall& ahead = steps[i + kAhead];
      if (ahead.sum == nullptr && ahead.state_copy == nullptr) {
        __builtin_prefetch(ahead.block);
        __builtin_prefetch(ahead.context);
      }
    }
    steps[i].run();
  }
}

int Simulator::rhs(double t, const double* x, double* xdot) {
  shared_.time = t;
  shared_.continuous_state = x;
  run_steps(rhs_steps_);
  for (const DerivativeCall& d : derivatives_) d.run(xdot);
  if (all_finite(xdot, static_cast<std::size_t>(system_.state_size()))) return 0;
  note_non_finite(t, xdot);
  return 1;
}

// Records the first block of the right-hand side (in execution order) whose output is
// not finite, or else the first non-finite derivative: for the failure's message, if
// the integrator gives up. Allocates nothing (the right-hand side's path).
void Simulator::note_non_finite(double t, const double* xdot) {
  const auto& blocks = system_.blocks();
  non_finite_ = NonFiniteSource{};
  non_finite_.time = t;
  for (const StepCall& step : rhs_steps_) {
    const auto& slices = output_slices_[static_cast<std::size_t>(step.index)];
    const int first = step.port >= 0 ? step.port : 0;
    const int last = step.port >= 0 ? step.port + 1 : static_cast<int>(slices.size());
    for (int p = first; p < last; ++p)
      for (int k = 0; k < slices[p].size; ++k)
        if (!std::isfinite(slices[p].data[k])) {
          non_finite_ = {step.index, p, k, slices[p].data[k], t};
          return;
        }
  }
  for (int b : stateful_blocks_) {
    const SystemBlock& sb = blocks[b];
    for (int k = 0; k < sb.block->continuous_state_size(); ++k)
      if (!std::isfinite(xdot[sb.state_offset + k])) {
        non_finite_ = {b, -1, k, xdot[sb.state_offset + k], t};
        return;
      }
  }
}

void Simulator::initialize() {
  const auto& blocks = system_.blocks();
  shared_.time = settings_.start_time;
  shared_.continuous_state = x_.data();
  shared_.discrete_state = xd_.data();
  std::fill(modes_.begin(), modes_.end(), 0.0);
  std::vector<char> initialized(blocks.size(), 0);
  auto init_block = [&](int b) {
    if (initialized[b]) return;
    initialized[b] = 1;
    const SystemBlock& sb = blocks[b];
    const Block& block = *sb.block;
    block.initial_conditions(
        context(b), VectorMap(x_.data() + sb.state_offset, block.continuous_state_size()),
        VectorMap(xd_.data() + sb.discrete_offset, block.discrete_state_size()));
    block.initial_modes(context(b), VectorMap(modes_.data() + mode_offsets_[b], block.mode_size()));
  };
  // The outputs computed as the loops compute them (a signed sum by the simulator).
  for (const StepCall& call : calls(system_.initialization_order())) {
    init_block(call.index);
    call.run();
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) init_block(static_cast<int>(b));
  for (double v : x_)
    if (!std::isfinite(v))
      throw SolverError("the initial state is not finite", settings_.start_time);
  initial_x_ = x_;
}

void Simulator::log_row(double t, const std::vector<LogColumn>& columns, SignalSink& sink) {
  for (std::size_t i = 0; i < columns.size(); ++i) row_[i] = signals_[columns[i].offset];
  sink.row(t, row_);
}

void Simulator::begin_log(const std::vector<LogColumn>& columns, SignalSink& sink) {
  std::vector<std::string> names;
  for (const auto& c : columns) {
    if (c.offset < 0 || c.offset >= system_.signal_size())
      throw Error("log column '" + c.name + "' is outside the signal buffer");
    names.push_back(c.name);
  }
  row_.assign(columns.size(), 0.0);
  sink.begin(names);
}

std::vector<std::int64_t> Simulator::first_ticks() const {
  // Next hit of each rate: integer k with offset + k * period >= t0.
  const double t0 = settings_.start_time;
  const auto& rates = system_.sample_times();
  std::vector<std::int64_t> next_k(rates.size(), 0);
  for (std::size_t s = 0; s < rates.size(); ++s) {
    auto k = static_cast<std::int64_t>(
        std::max(0.0, std::ceil((t0 - rates[s].offset) / rates[s].period)));
    while (k > 0 && rates[s].hit(k - 1) >= t0) --k;
    while (rates[s].hit(k) < t0 && !same_time(rates[s].hit(k), t0)) ++k;
    next_k[s] = k;
  }
  return next_k;
}

double Simulator::next_hit(const RunState& run) const {
  const auto& rates = system_.sample_times();
  double t_hit = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < rates.size(); ++s)
    t_hit = std::min(t_hit, rates[s].hit(run.next_k[s]));
  return t_hit;
}

// Runs what happens at time run.t when it is a sample hit or an output time.
void Simulator::event(RunState& run, bool outputs_ready, bool major) {
  const auto& rates = system_.sample_times();
  bool any_hit = false;
  for (std::size_t s = 0; s < rates.size(); ++s) {
    const bool hit = same_time(rates[s].hit(run.next_k[s]), run.t);
    for (int b : blocks_by_rate_[s]) hitting_[b] = hit ? 1 : 0;
    any_hit = any_hit || hit;
  }
  for (std::size_t s = 0; s < rates.size(); ++s) hit_times_[s] = rates[s].hit(run.next_k[s]);
  const bool log_now = same_time(run.log_time(settings_), run.t);
  // Between output times and hits, at a step's end that no block watches: nothing to do.
  if (!log_now && !any_hit && !major && !same_time(run.t, settings_.final_time)) return;
  if (!outputs_ready) {
    shared_.time = run.t;
    shared_.continuous_state = x_.data();
    // A row alone (no hit, no major step, not the end) needs only the logged columns' steps;
    // the others are computed where they are used (the right-hand side, hits, major steps).
    const bool row_only = !any_hit && !major && !same_time(run.t, settings_.final_time);
    compute_outputs(any_hit ? all_steps_ : row_only ? log_steps_ : continuous_steps_, any_hit);
  }
  if (major || any_hit) major_step(run, true);
  if (log_now) {
    log_row(run.log_time(settings_), run.columns, run.sink);
    ++run.log_index;
    ++run.result.stats.output_rows;
  }
  if (any_hit) discrete_updates(run);
}

// At a sample hit: the updates of the discrete blocks that hit (each at its own tick
// time), then the integrator restarts from the current state.
void Simulator::discrete_updates(RunState& run) {
  const auto& rates = system_.sample_times();
  const auto& blocks = system_.blocks();
  ++run.result.stats.discrete_hits;
  xd_next_ = xd_;
  for (std::size_t s = 0; s < rates.size(); ++s) {
    if (!same_time(rates[s].hit(run.next_k[s]), run.t)) continue;
    shared_.time = hit_times_[s];
    for (int b : blocks_by_rate_[s]) {
      const SystemBlock& sb = blocks[b];
      const int n = sb.block->discrete_state_size();
      sb.block->update(context(b), VectorMap(xd_next_.data() + sb.discrete_offset, n));
    }
    ++run.next_k[s];
  }
  shared_.time = run.t;
  std::copy(xd_next_.begin(), xd_next_.end(), xd_.begin());
  std::fill(hitting_.begin(), hitting_.end(), 0);
  run.changed = true;
}

// What happens where advance() stopped (simulator_events.cpp: the order at one time).
void Simulator::after_advance(RunState& run, const Integrator::Reached& reached) {
  const bool timed = same_time(run.t, next_time_event());
  const bool hit = same_time(next_hit(run), run.t);
  // Without root finding (rk4, no continuous state) every stop is a major step.
  const bool every_stop = settings_.method == Method::kRk4 || system_.state_size() == 0;
  // The values the integrator arrived with: not at a located crossing, whose handlers take
  // it first (a block's major step re-testing its values there would pre-empt them).
  if (!reached.at_zero_crossing && (reached.at_step_end || timed || hit || every_stop))
    major_step(run);
  if (reached.at_zero_crossing) zero_crossing_event(run);
  if (timed) time_events(run);
  event(run, false, reached.at_zero_crossing || timed);
  restart_if_changed(run);
}

// The integrator re-initialised at (run.t, x) once, if an event or hit changed anything.
void Simulator::restart_if_changed(RunState& run) {
  if (!run.changed) return;
  run.changed = false;
  for (double v : x_)
    if (!std::isfinite(v))
      throw SolverError("an event handler left a state that is not finite", run.t);
  if (run.stop) return;
  run.integrator->reset(run.t, x_);
  ++run.result.stats.reinitializations;
}

RunResult Simulator::run(const std::vector<LogColumn>& columns, SignalSink& sink,
                         const RunOptions& options) {
  if (options.also_log != nullptr) {
    TeeSink both(sink, *options.also_log);
    RunOptions rest = options;
    rest.also_log = nullptr;
    return run(columns, both, rest);
  }
  if (!perturbed_inputs_.empty()) set_input_points({});
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  const double tf = settings_.final_time;
  begin_log(columns, sink);
  // An output row between hits and major steps computes only what the columns read.
  log_steps_ = calls(steps_for_columns(system_, continuous_order_, columns));
  RunState run{columns, sink, result, integrator_for_run(), first_ticks()};
  run.t = settings_.start_time;
  run.events = options.events;
  try {
    initialize();
    run.integrator->reset(run.t, x_);
    schedule_time_events(run.t);
    start_watching();
    event(run, true, true);
    restart_if_changed(run);
    while (!run.stop && run.t < tf && !same_time(run.t, tf)) {
      if (options.interrupt != nullptr && options.interrupt->load()) {
        result.status = RunResult::Status::kInterrupted;
        result.message = "interrupted at t = " + format_number(run.t);
        break;
      }
      const double t_stop = std::min({next_hit(run), next_time_event(), tf});
      double t_next = std::min(run.log_time(settings_), t_stop);
      if (same_time(t_next, t_stop)) t_next = t_stop;
      const Integrator::Reached reached = run.integrator->advance(t_next, t_stop, x_);
      run.t = reached.time;
      after_advance(run, reached);
      if (options.progress && run.t == t_next) options.progress(run.t);
    }
    if (run.stop) result.status = RunResult::Status::kStopped;
  } catch (const SolverError& e) {
    result.status = RunResult::Status::kFailed;
    result.message = e.what();
    const std::string why = explain_failure(system_, e.failed_step(), e.time(), initial_x_,
                                            settings_.start_time, non_finite_);
    if (!why.empty()) result.message += ": " + why;
    run.t = e.time();
  } catch (const Error& e) {
    result.status = RunResult::Status::kFailed;
    result.message = e.what();
  }
  sink.flush();
  result.end_time = run.t;
  run.integrator->collect(result.stats);
  kept_.integrator = std::move(run.integrator);
  result.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace flotilla

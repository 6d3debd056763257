#pragma once
// Runs a built System: one contiguous continuous state vector for the
// integrator, one contiguous signal buffer, one discrete state vector.
//
// A run:
//  1. initialisation pass at t0, in the initialisation order: each block sets its
//     initial state (reading its inputs if it declared so), then computes outputs;
//  2. integration between events with CVODE (or RK4). Events are the output grid
//     t0 + j * dt and the discrete sample hits offset + k * period (both from integer
//     counters). The integrator never steps past the next hit (stop time); CVODE's
//     steps are its own (one per call, towards that stop time) and the output grid is
//     interpolated from them (CVodeGetDky), so the output interval never changes the
//     trajectory;
//  3. at a sample hit: outputs of continuous blocks and of the discrete blocks that
//     hit, then their updates, then the integrator is re-initialised;
//  4. at a zero crossing CVODE located (the blocks' surfaces, gathered into one vector
//     for its root finding): the outputs at the crossing, then the handlers of the blocks
//     whose surfaces crossed (in execution order; each sees the values before any
//     handler of the event ran), the events logged, and the integrator re-initialised.
//     A crossing at an output time or sample hit is handled first; the row and the hit
//     then see its result (simulator_events.cpp).
//
// The right-hand side runs the sorted outputs of the continuous blocks that some state
// derivative reads (directly or through other outputs), then the derivatives, through
// precomputed contexts: no allocation, no look-up by name. Outputs that feed only logs,
// sinks or discrete blocks are computed at sample hits, major steps and the final time,
// and at an output time only if a logged column reads them (steps_for_columns).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "framework/engine/failure_diagnosis.hpp"
#include "framework/engine/integrator.hpp"
#include "framework/engine/log_columns.hpp"
#include "framework/engine/run_stats.hpp"
#include "framework/engine/signal_sink.hpp"
#include "framework/engine/solver_settings.hpp"
#include "framework/engine/step_calls.hpp"
#include "framework/engine/system.hpp"

namespace flotilla {

struct RunResult {
  enum class Status { kCompleted, kFailed, kInterrupted, kStopped };
  Status status = Status::kCompleted;
  std::string message;  // why it failed or stopped
  double end_time = 0.0;
  RunStats stats;
};

std::string to_string(RunResult::Status status);
// Completed, or ended by a block's request (kStopped): the run's output is whole.
bool ran_to_end(RunResult::Status status);

struct RunOptions {
  // Called with the current time after each step of the event loop, i.e. at every
  // output time and sample hit (for a progress bar).
  std::function<void(double)> progress;
  // Checked before each integration segment (up to the next output time or sample hit):
  // once set (e.g. by a SIGINT handler), the run stops there with status kInterrupted,
  // its log complete up to that time. An integration segment itself is not cut short.
  const std::atomic<bool>* interrupt = nullptr;
  // Where the state events go as they happen (none: they are only counted).
  EventSink* events = nullptr;
  // A second sink that receives every row the run logs, besides the one `run` is given
  // (the Python API's arrays next to a run's signals.csv).
  SignalSink* also_log = nullptr;
};

// Two event times closer than this are one event (the output grid and a sample hit
// computed from different integers may differ in the last bits).
inline bool same_event_time(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return a == b;
  return std::fabs(a - b) <= 1e-12 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

// Throws DiagramError naming the block when the settings ask for rk4, which cannot take
// what the block has (`what`, e.g. "zero crossings"), saying `why`.
void refuse_fixed_step(const SolverSettings& settings, const SystemBlock& sb,
                       const std::string& what, const std::string& why);

// The steps of `steps` (continuous blocks, in execution order) whose outputs the blocks
// marked in `readers` (one flag per block) read, directly or through other outputs.
std::vector<OutputStep> steps_read_by(const System& system, const std::vector<OutputStep>& steps,
                                      const std::vector<char>& readers);
// The steps of `steps` that the log's columns read, directly or through other outputs.
std::vector<OutputStep> steps_for_columns(const System& system,
                                          const std::vector<OutputStep>& steps,
                                          const std::vector<LogColumn>& columns);

// A linearization input point (Simulink's "input perturbation"): a perturbation added to
// `signal` as its readers see it; with block >= 0, only input `port` of that block sees it.
struct InputPoint {
  SignalSlice signal;
  int block = -1;
  int port = -1;
};

class Simulator final : private OdeSystem {
 public:
  Simulator(const System& system, SolverSettings settings);
  // Its contexts point into its own buffers: neither copied nor moved.
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Runs from settings.start_time to settings.final_time, logging `columns` into `sink`.
  // A solver failure does not throw: it is reported in the result, after the rows
  // logged up to it have been written. A later run starts afresh (as a new Simulator's
  // would) and re-uses the integrator of the last when nothing it was made from differs:
  // CVODE's memory, its linear solver's workspace and KLU's symbolic analysis.
  RunResult run(const std::vector<LogColumn>& columns, SignalSink& sink,
                const RunOptions& options = {});

  // For a sweep's next case: the System's blocks were replaced by a build with other
  // parameter values and the same structure (System::take_blocks_from), and the settings
  // may differ. Keeps the buffers, contexts, orders, call arrays and Jacobian pattern;
  // points the calls at the new blocks and reads again what blocks and settings decide
  // (state options, zero-crossing surfaces, time events, major steps). The next run's
  // numbers are those of a new Simulator of the System.
  void rebind(SolverSettings settings);

  // The right-hand side exactly as the integrator calls it: outputs of the continuous
  // blocks at (t, x), then xdot; returns 1 if xdot is not finite. For tests and
  // benchmarks (discrete outputs hold what the last run or initialisation left).
  int evaluate_rhs(double t, const double* x, double* xdot) { return rhs(t, x, xdot); }

  // For linearization and trim (simulator_analysis.cpp). The operating point is the
  // values a run left (its discrete outputs and modes are held), or the initialisation's:
  // the initialisation pass at the start time, as a run begins.
  void initialize_at_start();
  // Takes an operating point saved from a run (`flotilla run --save-state`): the time, the
  // continuous and discrete states and the modes (each of the diagram's full size), then
  // every block's outputs there, the discrete blocks' from their states. Throws
  // DiagramError if a size differs.
  void set_operating_point(double t, std::span<const double> x, std::span<const double> xd,
                           std::span<const double> modes);
  // Redirects the readers of the points' signals to private buffers: evaluate_point adds
  // its perturbations there. Replaces earlier points; a run clears them first.
  void set_input_points(const std::vector<InputPoint>& points);
  // The perturbations' total width (the points' widths, in order).
  int input_point_size() const { return input_point_size_; }
  // Every continuous block's outputs at (t, x) with the points' perturbations `u` (nullptr:
  // none), then xdot (nullptr: only the outputs). Returns 1 if xdot is not finite.
  int evaluate_point(double t, const double* x, const double* u, double* xdot);

  // The sparsity pattern of d(xdot)/dx from the diagram's structure (computed once).
  const SparsityPattern* jacobian_pattern() override;
  // Per-state atol and non-negativity from the blocks' "atol" and "nonnegative".
  std::span<const double> absolute_tolerances() const override { return absolute_tolerances_; }
  std::span<const double> state_constraints() const override { return constraints_; }
  // Every block's zero-crossing surfaces, in block order, for the integrator's root finding.
  std::span<const int> zero_crossing_directions() const override { return crossing_directions_; }
  int zero_crossings(double t, const double* x, double* g) override;
  // Whether any block has zero-crossing surfaces, located or only watched (events.csv).
  bool has_zero_crossings() const {
    return !crossing_directions_.empty() || !watched_blocks_.empty();
  }
  // Blocks with major steps or watched surfaces see the end of every integrator step.
  bool observes_steps() const override {
    return !major_step_blocks_.empty() || !watched_blocks_.empty();
  }

  const SolverSettings& settings() const { return settings_; }
  // The values after the run (or the failure): for tests. After a run that ended at an
  // output row alone (interrupted), only the logged signals are of that time.
  const std::vector<double>& signals() const { return signals_; }
  const std::vector<double>& state() const { return x_; }
  const std::vector<double>& discrete_state() const { return xd_; }
  const std::vector<double>& modes() const { return modes_; }

 private:
  int rhs(double t, const double* x, double* xdot) override;
  void compute_outputs(const std::vector<StepCall>& steps, bool at_hit);
  void run_steps(const std::vector<StepCall>& steps);
  std::vector<StepCall> calls(const std::vector<OutputStep>& steps) const;
  void bind_signed_sums(const std::vector<int>& layout);
  void bind_plain_integrators(const std::vector<int>& layout);
  void refresh_inline_calls();
  void initialize();
  void read_block_options();
  std::unique_ptr<Integrator> integrator_for_run();
  void gather_state_options();
  void note_non_finite(double t, const double* xdot);
  void log_row(double t, const std::vector<LogColumn>& columns, SignalSink& sink);
  // The state of one run: the clock, each rate's next tick, the next output row.
  struct RunState {
    const std::vector<LogColumn>& columns;
    SignalSink& sink;
    RunResult& result;
    std::unique_ptr<Integrator> integrator;
    std::vector<std::int64_t> next_k;  // per rate: the tick of its next hit
    std::int64_t log_index = 0;        // the next output row, at t0 + log_index * dt
    double t = 0.0;
    EventSink* events = nullptr;  // where state events go (RunOptions::events)
    bool changed = false;         // states or modes changed at run.t: re-initialise once
    bool stop = false;            // a block asked to end the run (result.message says why)

    double log_time(const SolverSettings& s) const {
      return s.start_time + static_cast<double>(log_index) * s.output_interval;
    }
  };
  void begin_log(const std::vector<LogColumn>& columns, SignalSink& sink);
  std::vector<std::int64_t> first_ticks() const;
  double next_hit(const RunState& run) const;
  void event(RunState& run, bool outputs_ready, bool major);
  void discrete_updates(RunState& run);
  void gather_zero_crossings();
  void gather_time_events_and_major_steps();
  std::vector<int> in_execution_order(std::vector<char> marked) const;
  void after_advance(RunState& run, const Integrator::Reached& reached);
  void restart_if_changed(RunState& run);
  void zero_crossing_event(RunState& run);
  bool handle_crossings(RunState& run, int b, std::span<const int> signs,
                        const std::vector<double>& x_at_event,
                        const std::vector<double>& modes_at_event);
  void guard_against_chattering(const RunState& run, int b);
  void note_stop(RunState& run, const SystemBlock& sb, const EventContext& event);
  void time_events(RunState& run);
  void schedule_time_events(double t);
  double next_time_event() const;
  void major_step(RunState& run, bool after_event = false);
  bool watch_surfaces(RunState& run);
  void evaluate_watched(std::vector<double>& g);
  void start_watching();

  const System& system_;
  SolverSettings settings_;
  SharedValues shared_;
  std::vector<double> signals_;
  std::vector<double> x_;
  std::vector<double> xd_;
  std::vector<double> xd_next_;
  std::vector<double> row_;
  std::vector<Slice> slices_;  // every block's input then output slices, in execution order
  std::vector<std::span<Slice>> input_slices_;   // per block, into slices_
  std::vector<std::span<Slice>> output_slices_;  // per block, into slices_
  std::vector<Context> context_storage_;         // in execution order (see the constructor)
  std::vector<const Context*> contexts_;         // per block, into context_storage_
  const Context& context(int b) const { return *contexts_[static_cast<std::size_t>(b)]; }
  // The blocks whose output the loops compute as a signed sum (signed_sum.hpp): the calls,
  // and per block its call's index (-1: the block is called).
  std::vector<SignedSumCall> signed_sums_;  // in execution order
  std::vector<int> signed_sum_of_;
  std::vector<char> signed_sum_signs_;  // the calls' signs, copied from their blocks
  // The plain integrators' outputs the loops copy from the state (step_calls.hpp), in
  // execution order, and per block its call's index (-1: none).
  std::vector<StateCopyCall> state_copies_;
  std::vector<int> state_copy_of_;
  std::vector<OutputStep> continuous_order_;  // execution order without discrete blocks
  // The loops' calls (step_calls.hpp): the whole execution order, continuous_order_, the
  // steps some derivative reads (see rhs()), those the run's log reads (an output row's).
  std::vector<StepCall> all_steps_;
  std::vector<StepCall> continuous_steps_;
  std::vector<StepCall> rhs_steps_;
  std::vector<StepCall> log_steps_;
  std::vector<DerivativeCall> derivatives_;  // of the stateful blocks, in block order
  std::optional<SparsityPattern> pattern_;
  std::vector<int> stateful_blocks_;              // blocks with continuous state
  std::vector<std::vector<int>> blocks_by_rate_;  // discrete blocks by sample time index
  std::vector<char> hitting_;                     // per block: hits at the current event
  std::vector<double> hit_times_;                 // per rate: its tick time at the current event
  std::vector<double> absolute_tolerances_;       // per state, empty if all take the solver's
  std::vector<double> constraints_;               // per state (1: >= 0), empty if none
  std::vector<double> initial_x_;                 // the state after initialisation
  NonFiniteSource non_finite_;                    // where the right-hand side last was not finite
  std::vector<double> modes_;                     // every block's modes
  std::vector<int> mode_offsets_;                 // per block: its first mode in modes_
  std::vector<int> crossing_offsets_;             // per block: its first located surface in g
  std::vector<int> crossing_directions_;          // per located surface, CVODE's convention
  std::vector<int> crossing_blocks_;              // blocks with located surfaces, in order
  std::vector<StepCall> crossing_steps_;          // the outputs the located surfaces read
  std::vector<Crossing> crossings_;               // the crossings of one block at an event
  std::vector<int> found_;                        // one block's watched crossings at a step
  std::vector<int> watched_blocks_;               // blocks whose surfaces are only watched
  std::vector<int> watched_offsets_;              // per block: its first watched surface
  std::vector<double> watched_now_;               // the watched surfaces at this major step
  std::vector<double> watched_before_;            // ... and at the one before
  std::vector<std::pair<double, long>> consecutive_;  // per block: last event, run of them
  std::vector<int> time_event_blocks_;                // blocks with time events
  std::vector<double> next_time_events_;              // per such block: its next one
  std::vector<int> major_step_blocks_;                // blocks with major steps, in execution order
  // The last run's integrator, and what it was made from (integrator_for_run).
  struct KeptIntegrator {
    std::unique_ptr<Integrator> integrator;
    SolverSettings settings;
    std::vector<double> absolute_tolerances;
    std::vector<double> constraints;
    std::vector<int> crossing_directions;
  };
  KeptIntegrator kept_;
  // Linearization input points (set_input_points): the inputs that read a perturbation.
  struct PerturbedInput {
    int block = 0;
    int port = 0;
    const double* driver = nullptr;  // where the input reads without the perturbation
    int buffer = 0;                  // its private copy in perturbed_values_
    int width = 0;
    std::vector<std::pair<int, int>> added;  // (element, index into the perturbation)
  };
  void refresh_perturbed_inputs(int block, const double* u);
  std::vector<PerturbedInput> perturbed_inputs_;
  std::vector<double> perturbed_values_;
  int input_point_size_ = 0;
  std::vector<int> perturbed_first_;  // per block: its first perturbed input (size blocks + 1)
};

}  // namespace flotilla

#pragma once
// A leaf block: const structure (ports, state sizes, sample time, feedthrough)
// declared in its constructor, and the computations on values it is handed in a
// Context it does not own (Drake's separation of structure from values).
//
// A block computes:
//   outputs(ctx)               y = g(t, x, xd, u)         every output of the block
//   derivatives(ctx, xdot)     xdot = f(t, x, xd, u)      blocks with continuous state
//   update(ctx, xd_next)       xd+ = h(t, x, xd, u)       discrete blocks, at their sample hits
//   initial_conditions(ctx, x0, xd0)                      once, before the first step
//
// Outputs of a discrete block (one with a sample time) are computed only at its
// sample hits and held in between, as in Simulink; an output declared without
// direct feedthrough must not read the inputs in outputs().
//
// Most blocks compute all their outputs together in outputs(). A block whose
// outputs differ in feedthrough (a plant that outputs its state and also a signal
// computed from its inputs) calls declare_outputs_per_port() and implements
// output(ctx, port) instead: the diagram then schedules each port on its own, so
// that wiring the state output back to the inputs is no algebraic loop.
//
// State events (zero crossings): a continuous block declares signed surfaces with
// declare_zero_crossings() and computes them in zero_crossings(ctx, g) (g(t, x, u); it
// must not allocate: CVODE's root finding calls it between steps). When one crosses zero
// in its direction, the simulator stops at the crossing and calls on_zero_crossing(),
// which may set the block's modes (declare_modes(): held between events; outputs() and
// derivatives() read them and never re-test a discontinuous condition), reset its
// continuous states, or end the run. docs/architecture.md, "State events".
//
// Time events: a block whose outputs switch at times it knows in advance (Step, Pulse,
// the start of Ramp) calls declare_time_events() and says in next_time_event(ctx) when
// its next switch after ctx.time() is. The integrator stops exactly there (never steps
// across it) and calls on_time_event(), which sets the block's modes; outputs() reads
// the modes, so that the step that ends at the switch sees the value before it.
//
// Major steps: a block that holds memory between steps (RateLimiter's last output) or
// watches a signal (Stop) calls declare_major_steps(); the simulator calls major_step()
// at the end of every integrator step and after every event and sample hit, with the
// values there. It may write the block's modes and end the run, never its states.
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/engine/context.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/event_context.hpp"
#include "framework/engine/sample_time.hpp"
#include "framework/engine/signed_sum.hpp"

namespace flotilla {

struct InputPort {
  std::string name;
  int width = 1;
};

// Which of a block's own continuous states each of its state derivatives reads: the
// block-local part of the Jacobian's sparsity pattern (the inputs' part comes from the
// wiring). Declaring less than the block reads makes the sparse solver's Jacobian wrong.
enum class StateCoupling {
  kDense,     // derivative i may read every state of the block (the default)
  kDiagonal,  // derivative i reads state i only (e.g. x_dot = -x / T + u, element-wise)
  kNone,      // the derivatives read no state of the block (x_dot = g(u): integrators)
};

struct OutputPort {
  std::string name;
  int width = 1;
  // The inputs this output reads at the same instant (its direct feedthrough), by index.
  std::vector<int> feedthrough_inputs;
  bool direct_feedthrough() const { return !feedthrough_inputs.empty(); }
};

class Block {
 public:
  virtual ~Block() = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  const std::vector<InputPort>& input_ports() const { return declared_->inputs; }
  const std::vector<OutputPort>& output_ports() const { return declared_->outputs; }
  int continuous_state_size() const { return declared_->continuous_states; }
  int discrete_state_size() const { return declared_->discrete_states; }
  const std::optional<SampleTime>& sample_time() const { return declared_->sample_time; }
  bool is_discrete() const { return declared_->sample_time.has_value(); }
  // True when initial_conditions() reads the inputs (e.g. a filter that starts at its input).
  bool initial_state_from_inputs() const { return declared_->initial_state_from_inputs; }
  StateCoupling state_coupling() const { return declared_->state_coupling; }
  const std::vector<ZeroCrossingSurface>& zero_crossing_surfaces() const {
    return declared_->surfaces;
  }
  int zero_crossing_count() const { return static_cast<int>(declared_->surfaces.size()); }
  int mode_size() const { return declared_->modes; }
  bool has_time_events() const { return declared_->time_events; }
  bool has_major_steps() const { return declared_->major_steps; }

  // Checks what the constructor declared as a whole, which no single declaration can: a
  // block has continuous state or a sample time, not both. Throws DiagramError naming the
  // block by `name`, at `origin`. DiagramBuilder::build() calls it for every leaf block.
  void check_declarations(const std::string& name, const SourceLocation& origin) const;

  // Index of a port by name, or -1.
  int input_index(const std::string& name) const;
  int output_index(const std::string& name) const;

  // Computes every output port. Per-port blocks need not override it.
  virtual void outputs(const Context& ctx) const;
  // Computes one output port; only called for blocks that declared outputs per port.
  virtual void output(const Context& ctx, int port) const;
  bool outputs_per_port() const { return declared_->outputs_per_port; }
  // The signed sum that outputs() computes, for a block whose one output is one
  // (signed_sum.hpp: a scalar Gain, a Sum): its inputs all of the output's width, no state,
  // outputs() nothing else. The simulator then computes it without calling outputs().
  // Default: none.
  virtual std::optional<SignedSum> signed_sum() const { return std::nullopt; }
  // Whether the block is a plain integrator: one output, its continuous state (y = x),
  // and the state's derivative its first input (xdot = u_1), all of the state's width,
  // outputs() and derivatives() nothing else (an Integrator without limits). The simulator
  // then copies them without calling the block. Default: no.
  virtual bool is_plain_integrator() const { return false; }
  virtual void derivatives(const Context& /*ctx*/, VectorMap /*xdot*/) const {}
  virtual void update(const Context& /*ctx*/, VectorMap /*xd_next*/) const {}
  // Default: all states start at zero. Inputs are valid here only for blocks that
  // declared initial_state_from_inputs(); the simulator orders its initialisation
  // pass so that they are.
  virtual void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const;
  // The modes at the start (default: all zero), right after initial_conditions().
  virtual void initial_modes(const Context& /*ctx*/, VectorMap /*modes*/) const {}
  // g(t, x, u) of each declared surface, into g (one per surface). Must not allocate.
  virtual void zero_crossings(const Context& /*ctx*/, std::span<double> /*g*/) const {}
  // At a located crossing of one or more of the block's surfaces (event.crossings()):
  // ctx shows the values at the crossing, before any handler of this event ran.
  virtual void on_zero_crossing(const Context& /*ctx*/, EventContext& /*event*/) const {}
  // The block's first time event strictly after ctx.time() (ctx.modes() tell which have
  // passed), or +infinity when there is none. Must not allocate.
  virtual double next_time_event(const Context& /*ctx*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // At the time next_time_event() gave (ctx.time()): set the modes for what follows.
  virtual void on_time_event(const Context& /*ctx*/, EventContext& /*event*/) const {}
  // At a major step (the end of an integrator step, an event, a sample hit, the start):
  // ctx shows the values there. Must not allocate.
  virtual void major_step(const Context& /*ctx*/, EventContext& /*event*/) const {}

 protected:
  Block() = default;
  int declare_input(std::string name, int width);
  // direct_feedthrough: the output reads all inputs (true) or none (false).
  int declare_output(std::string name, int width, bool direct_feedthrough);
  // The output reads exactly the inputs listed (by index; declare those inputs first).
  int declare_output(std::string name, int width, std::vector<int> feedthrough_inputs);
  void declare_outputs_per_port() { declared_->outputs_per_port = true; }
  void declare_continuous_state(int size) { declared_->continuous_states = size; }
  void declare_discrete_state(int size, SampleTime sample_time);
  void declare_initial_state_from_inputs() { declared_->initial_state_from_inputs = true; }
  void declare_state_coupling(StateCoupling coupling) { declared_->state_coupling = coupling; }
  void declare_zero_crossings(std::vector<ZeroCrossingSurface> surfaces) {
    declared_->surfaces = std::move(surfaces);
  }
  void declare_modes(int count);
  void declare_time_events() { declared_->time_events = true; }
  void declare_major_steps() { declared_->major_steps = true; }

 private:
  // What the constructor declared. Kept apart from the Block, so that a block's own members
  // follow its vtable pointer in the same cache line: the simulator's loops touch those, not
  // these (a diagram of 10^5 small blocks does not fit in cache).
  struct Declarations {
    std::vector<InputPort> inputs;
    std::vector<OutputPort> outputs;
    int continuous_states = 0;
    int discrete_states = 0;
    std::optional<SampleTime> sample_time;
    bool initial_state_from_inputs = false;
    StateCoupling state_coupling = StateCoupling::kDense;
    bool outputs_per_port = false;
    std::vector<ZeroCrossingSurface> surfaces;
    int modes = 0;
    bool time_events = false;
    bool major_steps = false;
  };
  std::unique_ptr<Declarations> declared_ = std::make_unique<Declarations>();
};

}  // namespace flotilla

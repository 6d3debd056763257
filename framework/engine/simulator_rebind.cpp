// What a Simulator reads from its blocks and settings beyond the structure, read again
// when a sweep's next case re-binds it (rebind), and the integrator a run re-uses.
#include <algorithm>

#include "framework/engine/simulator.hpp"

namespace flotilla {

void Simulator::rebind(SolverSettings settings) {
  validate(settings);
  settings_ = std::move(settings);
  const auto& blocks = system_.blocks();
  for (auto* calls : {&all_steps_, &continuous_steps_, &rhs_steps_, &crossing_steps_})
    for (StepCall& call : *calls) call.block = blocks[call.index].block.get();
  for (DerivativeCall& call : derivatives_) call.block = blocks[call.index].block.get();
  refresh_inline_calls();  // a swept gain's new value
  std::fill(signals_.begin(), signals_.end(), 0.0);
  std::fill(x_.begin(), x_.end(), 0.0);
  std::fill(xd_.begin(), xd_.end(), 0.0);
  std::fill(xd_next_.begin(), xd_next_.end(), 0.0);
  non_finite_ = {};
  read_block_options();
}

// What the blocks and the settings decide beyond the structure.
void Simulator::read_block_options() {
  gather_state_options();
  gather_zero_crossings();
  gather_time_events_and_major_steps();
  // Simulink's default largest step, (t_final - t_start) / 50, for a diagram with located
  // surfaces and no max_step of its own: a surface that reads only sources (a Sine into a
  // Switch) would otherwise be stepped over, crossing twice within one long step.
  if (settings_.max_step == 0.0 && !crossing_directions_.empty())
    settings_.max_step = (settings_.final_time - settings_.start_time) / 50.0;
}

// The last run's integrator if it was made from what this run's would be (the settings,
// the per-state tolerances and constraints, the surfaces' directions) and can start a run
// afresh; else a new one.
std::unique_ptr<Integrator> Simulator::integrator_for_run() {
  KeptIntegrator& k = kept_;
  const bool same = k.integrator != nullptr && k.settings == settings_ &&
                    std::ranges::equal(k.absolute_tolerances, absolute_tolerances_) &&
                    std::ranges::equal(k.constraints, constraints_) &&
                    std::ranges::equal(k.crossing_directions, crossing_directions_);
  if (same && k.integrator->start_afresh()) return std::move(k.integrator);
  k.integrator.reset();
  k.settings = settings_;
  k.absolute_tolerances = absolute_tolerances_;
  k.constraints = constraints_;
  k.crossing_directions = crossing_directions_;
  return make_integrator(settings_, *this, system_.state_size());
}

}  // namespace flotilla

#include "framework/studies/linearize_diagram.hpp"

#include <cmath>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/solver_settings.hpp"
#include "framework/studies/saved_state.hpp"

namespace flotilla {

namespace {

// Discards the rows of the runs to the operating points.
class NoRows final : public SignalSink {
 public:
  void begin(const std::vector<std::string>& /*columns*/) override {}
  void row(double /*time*/, std::span<const double> /*values*/) override {}
};

// The linearization and the spectrum of A at (t, x), the simulator's other state set.
LinearizationPoint point_at(Simulator& simulator, const System& system, double t,
                            const std::vector<double>& x, const LinearizationPorts& ports,
                            const LinearizeRequest& request) {
  LinearizationPoint point;
  point.linearization = linearize(simulator, system, t, x, ports);
  point.spectrum = spectrum(point.linearization.a, request.max_spectrum_block);
  return point;
}

LinearizationPoint linearize_at(const LoadedDiagram& diagram, SolverSettings settings, double t,
                                const LinearizationPorts& ports, const LinearizeRequest& request) {
  const System& system = diagram.system;
  if (!std::isfinite(t) || t < settings.start_time)
    throw DiagramError(request.named("at", format_number(t)) +
                       ": expected a time from the start time " +
                       format_number(settings.start_time) + " on");
  const bool at_start = t == settings.start_time;
  if (!at_start) {
    settings.final_time = t;
    // The run to the point computes its output grid (though it keeps no row): the limits
    // apply, and name the time asked for.
    try {
      check_run_limits(system, settings, 0, request.limits);
    } catch (const SolverSettingError& e) {
      throw DiagramError(request.named("at", format_number(t)) +
                         ": the run from the start to this time is refused: " + e.message());
    }
  }
  Simulator simulator(system, settings);
  if (at_start) {
    simulator.initialize_at_start();
  } else {
    NoRows rows;
    const RunResult run = simulator.run({}, rows);
    if (run.status == RunResult::Status::kFailed)
      throw SolverError(
          "the run to the operating point t = " + format_number(t) + " failed: " + run.message,
          run.end_time);
    if (!same_event_time(run.end_time, t))
      throw DiagramError("the run to the operating point t = " + format_number(t) +
                         " ended at t = " + format_number(run.end_time) + ": " + run.message);
  }
  return point_at(simulator, system, t, simulator.state(), ports, request);
}

// The operating point of a state saved by `flotilla run --save-state`.
LinearizationPoint linearize_saved(const LoadedDiagram& diagram, const SolverSettings& settings,
                                   const LinearizationPorts& ports,
                                   const LinearizeRequest& request) {
  const SavedState saved = read_saved_state(request.state_file, diagram.system);
  Simulator simulator(diagram.system, settings);
  simulator.initialize_at_start();
  simulator.set_operating_point(saved.time, saved.continuous, saved.discrete, saved.modes);
  return point_at(simulator, diagram.system, saved.time, saved.continuous, ports, request);
}

LinearizationReport linearize_points(const LoadedDiagram& diagram, const SolverSettings& settings,
                                     const LinearizeRequest& request) {
  if (request.times.size() > kMaxOperatingPoints)
    throw DiagramError(request.named("at", std::to_string(request.times.size()) + " times") +
                       ": at most " + std::to_string(kMaxOperatingPoints) +
                       " operating points (each is a run from the start)");
  const LinearizationPorts ports =
      resolve_linearization_ports(diagram.system, request.inputs, request.outputs, request.named);
  LinearizationReport report;
  report.diagram = diagram.file;
  report.states = state_names(diagram.system);
  report.inputs = ports.input_names;
  report.outputs = ports.output_names;
  if (!request.state_file.empty()) {
    if (!request.times.empty())
      throw DiagramError(request.named("state", request.state_file) +
                         ": give the operating point by a saved state or by times, not both");
    report.points.push_back(linearize_saved(diagram, settings, ports, request));
    return report;
  }
  std::vector<double> times = request.times;
  if (times.empty()) times.push_back(settings.start_time);
  for (double t : times)
    report.points.push_back(linearize_at(diagram, settings, t, ports, request));
  return report;
}

}  // namespace

LinearizationReport linearize_diagram(const LoadedDiagram& diagram, const SolverSettings& settings,
                                      const LinearizeRequest& request) {
  // Every error names the diagram's file (a reference's or an option's too).
  try {
    return linearize_points(diagram, settings, request);
  } catch (const DiagramError& e) {
    if (e.location()) throw;
    throw DiagramError(SourceLocation{diagram.file, ""}, e.message());
  } catch (const SolverError& e) {
    throw SolverError(diagram.file + ": " + e.what(), e.time(), e.failed_step());
  }
}

}  // namespace flotilla

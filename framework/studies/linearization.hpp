#pragma once
// Linearization of a diagram's continuous part about an operating point (Simulink's
// linearize with linearization input points, Drake's Linearize):
//
//   dx/dt = f(t, x, u),  y = g(t, x, u)   ->   A = df/dx, B = df/du, C = dg/dx, D = dg/du
//
// at (t, x, u = 0), time frozen, discrete states, discrete outputs and modes held at what
// the operating point left. u are perturbations added at input points (signals, or one
// block's input port), y are signals measured. Every entry comes from central differences
// (f(x + h e_j) - f(x - h e_j)) / 2h with h_j = cbrt(eps) max(1, |x_j|): A and C by the
// column groups of the Jacobian's pattern derived from the wiring (a few right-hand sides
// for a large diagram), B and D column by column. The pattern is a superset of the
// nonzeros; entries exactly 0 are not kept.
#include <Eigen/SparseCore>
#include <functional>
#include <string>
#include <vector>

#include "framework/engine/simulator.hpp"
#include "framework/engine/system.hpp"

namespace flotilla {

using SparseMatrix = Eigen::SparseMatrix<double>;

// How an error names an option and its value: "--inputs nope.y".
using RequestNaming =
    std::function<std::string(const std::string& option, const std::string& value)>;
inline std::string command_line_naming(const std::string& option, const std::string& value) {
  return "--" + option + " " + value;
}

// The inputs and outputs of a linearization, resolved against the diagram.
struct LinearizationPorts {
  std::vector<InputPoint> inputs;
  std::vector<SignalSlice> outputs;
  std::vector<std::string> input_names;   // one per element: "force.y", "mux.y[2]"
  std::vector<std::string> output_names;  // one per element
};

// Resolves "block.port" references: an input is an output signal of the diagram (every
// reader sees the perturbation; "block.port[i]" and "[i:j]" take elements) or an input port
// of a leaf block (only that input sees it); an output is a signal. Throws DiagramError
// naming the option ("inputs", "outputs") and the reference not found, as `named` says.
LinearizationPorts resolve_linearization_ports(const System& system,
                                               const std::vector<std::string>& inputs,
                                               const std::vector<std::string>& outputs,
                                               const RequestNaming& named = command_line_naming);
// The same with the options' names given ("--inputs", "--fix"): "--fix nope.y: ...".
LinearizationPorts resolve_linearization_ports(const System& system,
                                               const std::vector<std::string>& inputs,
                                               const std::vector<std::string>& outputs,
                                               const std::string& inputs_option,
                                               const std::string& outputs_option);

// The name of continuous state k: its block's name and the index within it, "plant/x[1]".
std::vector<std::string> state_names(const System& system);

// The central difference increment of a value: cbrt(eps) max(1, |value|) (linearize's
// columns, trim's Jacobian).
double central_difference_increment(double value);

struct Linearization {
  double time = 0.0;
  std::vector<double> state;  // the operating point x
  SparseMatrix a, b, c, d;
  std::vector<double> state_increments;  // h_j of each state's column
  std::vector<double> input_increments;  // h_k of each input's column
  long pattern_nonzeros = 0;             // of A's derived pattern
  int column_groups = 0;                 // groups of A's and C's columns
  long evaluations = 0;                  // of the outputs and right-hand side
};

// Linearizes at (t, x): `simulator` holds the operating point's discrete values (after a run
// to t, or initialize_at_start()); its input points are set to `ports.inputs`. Throws
// SolverError when the right-hand side is not finite at the point or a perturbed one.
Linearization linearize(Simulator& simulator, const System& system, double t,
                        const std::vector<double>& x, const LinearizationPorts& ports);

}  // namespace flotilla

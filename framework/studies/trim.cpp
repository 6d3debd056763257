#include "framework/studies/trim.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/studies/linearization.hpp"
#include "framework/studies/newton_solver.hpp"

namespace flotilla {

namespace {

constexpr const char* kFixExpected =
    "expected NAME=VALUE, NAME a state (block[i]) or an output signal (block.port, "
    "block.port[i])";
constexpr const char* kGuessExpected =
    "expected NAME=VALUE, NAME a state (block[i]) or an input element (of --inputs)";

struct Assignment {
  std::string name;
  double value = 0.0;
};

// "NAME=VALUE": throws DiagramError naming the option and what it expected.
Assignment parse_assignment(const std::string& text, const std::string& option,
                            const char* expected) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw DiagramError(option + " '" + text + "': " + expected);
  Assignment a;
  a.name = text.substr(0, equals);
  const std::string value = text.substr(equals + 1);
  char* end = nullptr;
  errno = 0;
  a.value = std::strtod(value.c_str(), &end);
  if (end != value.c_str() + value.size() || errno == ERANGE || !std::isfinite(a.value))
    throw DiagramError(option + " '" + text + "': '" + value + "' is not a finite number");
  return a;
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

struct FixedOutput {
  std::string name;
  int offset = 0;  // into the signals
  double target = 0.0;
};

// The request resolved against the diagram.
struct TrimSpec {
  std::vector<std::string> state_names;
  std::vector<double> x0;    // the starting state; fixed states at their values
  std::vector<char> fixed;   // per state
  std::vector<int> free;     // the free states, in order
  LinearizationPorts ports;  // the inputs
  std::vector<double> u0;    // the perturbations' starting values
  std::vector<FixedOutput> outputs;

  int unknowns() const { return static_cast<int>(free.size() + u0.size()); }
  int equations() const { return static_cast<int>(x0.size() + outputs.size()); }
};

FixedOutput fixed_output(const System& system, const TrimSpec& spec, const Assignment& a,
                         const std::string& text) {
  SignalSlice slice;
  try {
    slice = resolve_linearization_ports(system, {}, {a.name}, "--inputs", "--fix").outputs[0];
  } catch (const DiagramError& e) {
    std::string reason = e.message();
    if (const std::string prefix = "--fix " + a.name + ": "; reason.starts_with(prefix))
      reason.erase(0, prefix.size());
    throw DiagramError("--fix '" + text + "': '" + a.name +
                       "' names no state (the states: " + join_or_none(spec.state_names) +
                       ") and no signal (" + reason + "); " + kFixExpected);
  }
  if (slice.width != 1)
    throw DiagramError("--fix '" + text + "': the signal '" + a.name + "' has " +
                       std::to_string(slice.width) + " elements; fix one, as '" + a.name +
                       "[0]' to '" + a.name + "[" + std::to_string(slice.width - 1) + "]'");
  return {a.name, slice.offset, a.value};
}

void apply_fixes(const System& system, const std::vector<std::string>& fixes, TrimSpec& spec) {
  for (const std::string& text : fixes) {
    const Assignment a = parse_assignment(text, "--fix", kFixExpected);
    const int k = index_of(spec.state_names, a.name);
    if (k >= 0) {
      if (spec.fixed[k] != 0)
        throw DiagramError("--fix: the state '" + a.name + "' is fixed twice");
      spec.fixed[k] = 1;
      spec.x0[k] = a.value;
      continue;
    }
    FixedOutput out = fixed_output(system, spec, a, text);
    for (const FixedOutput& o : spec.outputs)
      if (o.offset == out.offset)
        throw DiagramError("--fix: the output '" + a.name + "' is fixed twice (as '" + o.name +
                           "')");
    spec.outputs.push_back(std::move(out));
  }
}

void apply_guesses(const std::vector<std::string>& guesses, TrimSpec& spec) {
  for (const std::string& text : guesses) {
    const Assignment a = parse_assignment(text, "--guess", kGuessExpected);
    if (const int k = index_of(spec.state_names, a.name); k >= 0) {
      if (spec.fixed[k] != 0)
        throw DiagramError("--guess '" + text + "': the state '" + a.name +
                           "' is fixed (--fix); guess only free states");
      spec.x0[k] = a.value;
    } else if (const int j = index_of(spec.ports.input_names, a.name); j >= 0) {
      spec.u0[j] = a.value;
    } else {
      throw DiagramError("--guess '" + text + "': '" + a.name +
                         "' is neither a state nor an element of --inputs (" +
                         join_or_none(spec.ports.input_names) + "); " + kGuessExpected);
    }
  }
}

void check_square(const TrimSpec& spec) {
  const int n = static_cast<int>(spec.x0.size());
  const int n_free = static_cast<int>(spec.free.size());
  const int m = static_cast<int>(spec.u0.size());
  const int q = static_cast<int>(spec.outputs.size());
  if (n == 0) throw DiagramError("the diagram has no continuous states: there is nothing to trim");
  const auto plural = [](int k, const char* one, const char* many) {
    return std::to_string(k) + " " + (k == 1 ? one : many);
  };
  if (spec.unknowns() != spec.equations())
    throw DiagramError(
        "the trim problem is not square: " + plural(spec.unknowns(), "unknown", "unknowns") + " (" +
        plural(n_free, "free state", "free states") + ", " + plural(m, "input", "inputs") +
        ") for " + plural(spec.equations(), "equation", "equations") + " (" +
        plural(n, "state derivative", "state derivatives") + ", " +
        plural(q, "fixed output", "fixed outputs") +
        "); each --fix (of a state or of an output) needs an input to solve for (--inputs)");
  if (spec.unknowns() > kMaxTrimUnknowns)
    throw DiagramError("the trim problem has " + std::to_string(spec.unknowns()) +
                       " unknowns, above the " + std::to_string(kMaxTrimUnknowns) +
                       " that its dense Newton solve and condition number allow");
}

TrimSpec resolve_spec(const System& system, const std::vector<double>& x0,
                      const TrimRequest& request) {
  TrimSpec spec;
  spec.state_names = state_names(system);
  spec.x0 = x0;
  spec.fixed.assign(x0.size(), 0);
  spec.ports = resolve_linearization_ports(system, request.inputs, {}, "--inputs", "--outputs");
  spec.u0.assign(spec.ports.input_names.size(), 0.0);
  apply_fixes(system, request.fixes, spec);
  for (std::size_t k = 0; k < x0.size(); ++k)
    if (spec.fixed[k] == 0) spec.free.push_back(static_cast<int>(k));
  apply_guesses(request.guesses, spec);
  check_square(spec);
  return spec;
}

// F(z) = [xdot; y_k - value_k] at x = the starting state with z's free states, u = z's rest.
class TrimProblem {
 public:
  TrimProblem(Simulator& simulator, double t, const TrimSpec& spec)
      : simulator_(simulator), t_(t), spec_(spec), x_(spec.x0), u_(spec.u0) {}

  int residual(const double* z, double* f) {
    ++evaluations_;
    place(z);
    const int n = static_cast<int>(x_.size());
    const double* u = u_.empty() ? nullptr : u_.data();
    if (simulator_.evaluate_point(t_, x_.data(), u, f) != 0) return 1;
    for (std::size_t k = 0; k < spec_.outputs.size(); ++k) {
      const FixedOutput& o = spec_.outputs[k];
      f[n + k] = simulator_.signals()[o.offset] - o.target;
      if (!std::isfinite(f[n + k])) return 1;
    }
    return 0;
  }

  // Central differences, h_j = cbrt(eps) max(1, |z_j|) (as linearize's).
  int jacobian(const double* z, Eigen::MatrixXd& j) {
    const int size = spec_.unknowns();
    std::vector<double> at(z, z + size);
    std::vector<double> plus(static_cast<std::size_t>(size));
    std::vector<double> minus(static_cast<std::size_t>(size));
    for (int c = 0; c < size; ++c) {
      const double h = central_difference_increment(z[c]);
      at[c] = z[c] + h;
      if (residual(at.data(), plus.data()) != 0) return 1;
      at[c] = z[c] - h;
      if (residual(at.data(), minus.data()) != 0) return 1;
      at[c] = z[c];
      for (int r = 0; r < size; ++r) j(r, c) = (plus[r] - minus[r]) / (2.0 * h);
    }
    return 0;
  }

  void place(const double* z) {
    for (std::size_t k = 0; k < spec_.free.size(); ++k) x_[spec_.free[k]] = z[k];
    std::copy(z + spec_.free.size(), z + spec_.unknowns(), u_.begin());
  }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& u() const { return u_; }
  long evaluations() const { return evaluations_; }

 private:
  Simulator& simulator_;
  double t_;
  const TrimSpec& spec_;
  std::vector<double> x_;
  std::vector<double> u_;
  long evaluations_ = 0;
};

double max_abs(const std::vector<double>& f) {
  double worst = 0.0;
  for (double v : f) worst = std::max(worst, std::isnan(v) ? HUGE_VAL : std::fabs(v));
  return worst;
}

std::vector<double> starting_point(const TrimSpec& spec) {
  std::vector<double> z;
  for (int k : spec.free) z.push_back(spec.x0[k]);
  z.insert(z.end(), spec.u0.begin(), spec.u0.end());
  return z;
}

[[noreturn]] void not_converged(const std::string& diagram, const NewtonOutcome& outcome,
                                double residual, double tolerance, double t) {
  std::string reason = outcome.flag_name;
  if (!outcome.message.empty()) reason += ": " + outcome.message;
  if (outcome.linear_setup_failed)
    reason += std::string(outcome.message.empty() ? ": t" : " T") +
              "he Jacobian is singular at the last iterate: no equilibrium near it, or "
              "equations that do not depend on the unknowns (--inputs, --fix)";
  const long k = outcome.iterations;
  throw SolverError("trim of " + diagram + " did not converge after " + std::to_string(k) +
                        (k == 1 ? " iteration" : " iterations") + " (KINSOL " + reason +
                        "); the residual reached max |F| = " + format_number(residual) +
                        (outcome.flag >= 0 ? ", above the tolerance " + format_number(tolerance)
                                           : std::string()) +
                        " (F: the state derivatives and the fixed outputs' errors)",
                    t);
}

double condition_number(TrimProblem& problem, const std::vector<double>& z, int size) {
  Eigen::MatrixXd j(size, size);
  if (problem.jacobian(z.data(), j) != 0) return HUGE_VAL;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
  const auto& s = svd.singularValues();
  return s(size - 1) > 0.0 ? s(0) / s(size - 1) : HUGE_VAL;
}

TrimResult result_at(const TrimSpec& spec, TrimProblem& problem, const Simulator& simulator) {
  TrimResult r;
  r.free_states = static_cast<int>(spec.free.size());
  for (std::size_t k = 0; k < spec.x0.size(); ++k)
    r.states.push_back({spec.state_names[k], problem.x()[k], spec.fixed[k] != 0});
  std::size_t e = 0;
  for (const InputPoint& point : spec.ports.inputs)
    for (int i = 0; i < point.signal.width; ++i, ++e) {
      const double signal = simulator.signals()[point.signal.offset + i];
      r.inputs.push_back({spec.ports.input_names[e], signal + problem.u()[e], problem.u()[e]});
    }
  for (const FixedOutput& o : spec.outputs)
    r.outputs.push_back({o.name, simulator.signals()[o.offset], o.target});
  return r;
}

}  // namespace

TrimResult trim(const LoadedDiagram& diagram, const SolverSettings& settings,
                const TrimRequest& request) {
  if (!(request.ftol > 0.0) || !std::isfinite(request.ftol))
    throw DiagramError("--ftol " + format_number(request.ftol) + ": expected a positive number");
  if (request.max_iterations < 1)
    throw DiagramError("--max-iterations " + std::to_string(request.max_iterations) +
                       ": expected a positive number");
  const System& system = diagram.system;
  Simulator simulator(system, settings);
  simulator.initialize_at_start();
  const TrimSpec spec = [&] {
    try {
      return resolve_spec(system, simulator.state(), request);
    } catch (const DiagramError& e) {
      if (e.location()) throw;
      throw DiagramError(SourceLocation{diagram.file, ""}, e.message());  // names the file
    }
  }();
  simulator.set_input_points(spec.ports.inputs);
  const double t0 = settings.start_time;
  TrimProblem problem(simulator, t0, spec);
  const int size = spec.unknowns();
  SquareSystem square;
  square.size = size;
  square.residual = [&problem](const double* z, double* f) { return problem.residual(z, f); };
  square.jacobian = [&problem](const double* z, Eigen::MatrixXd& j) {
    return problem.jacobian(z, j);
  };
  std::vector<double> z = starting_point(spec);
  const NewtonOutcome outcome = solve_newton(square, z, {request.ftol, request.max_iterations});
  std::vector<double> f(static_cast<std::size_t>(size));
  const double residual = problem.residual(z.data(), f.data()) == 0 ? max_abs(f) : HUGE_VAL;
  const double tolerance = kTrimResidualSlack * request.ftol;
  if (outcome.flag < 0 || !(residual <= tolerance))
    not_converged(diagram.file, outcome, residual, tolerance, t0);
  const double condition = condition_number(problem, z, size);
  problem.residual(z.data(), f.data());  // leaves the signals at the solution
  TrimResult r = result_at(spec, problem, simulator);
  r.diagram = diagram.file;
  r.time = t0;
  r.iterations = outcome.iterations;
  r.evaluations = problem.evaluations();
  r.residual_norm = residual;
  r.condition_number = condition;
  return r;
}

}  // namespace flotilla

#include "framework/studies/linearization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/jacobian_pattern.hpp"
#include "framework/engine/sparsity_pattern.hpp"

namespace flotilla {

namespace {

std::vector<std::string> element_names(const std::string& reference, int width) {
  if (width == 1) return {reference};
  std::vector<std::string> names;
  for (int k = 0; k < width; ++k) names.push_back(reference + "[" + std::to_string(k) + "]");
  return names;
}

// "block.port" naming an input port of a leaf block: that input alone (-1 if it names none).
InputPoint leaf_input(const System& system, const std::string& reference) {
  const auto dot = reference.rfind('.');
  if (dot == std::string::npos || reference.find('[') != std::string::npos) return {};
  const int b = system.find_block(reference.substr(0, dot));
  if (b < 0) return {};
  const SystemBlock& sb = system.blocks()[b];
  const auto& ports = sb.block->input_ports();
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == reference.substr(dot + 1))
      return {{sb.input_offsets[i], ports[i].width}, b, static_cast<int>(i)};
  return {};
}

// A signal by "block.port", or a subsystem's port "subsystem.port" as the loader flattens
// it ("subsystem/port.y": the signal that drives or leaves it).
SignalSlice signal_or_subsystem_port(const System& system, const std::string& reference) {
  try {
    return system.signal(reference);
  } catch (const DiagramError&) {
    const auto open = reference.find('[');
    const std::string base = reference.substr(0, open);
    const std::string index = open == std::string::npos ? "" : reference.substr(open);
    const auto dot = base.rfind('.');
    if (dot == std::string::npos) throw;
    const std::string port = base.substr(0, dot) + "/" + base.substr(dot + 1) + ".y";
    if (system.find_block(base.substr(0, dot)) >= 0) throw;
    bool port_exists = false;
    try {
      system.signal(port);
      port_exists = true;
    } catch (const DiagramError&) {
    }
    if (!port_exists) throw;             // no such subsystem port either: the first error
    return system.signal(port + index);  // the port exists: its error is about the index
  }
}

// Whether some block input reads part of the point's signal (the one input, for a port).
bool is_read(const System& system, const InputPoint& point) {
  if (point.block >= 0) return true;
  for (const SystemBlock& sb : system.blocks())
    for (std::size_t i = 0; i < sb.input_offsets.size(); ++i) {
      const int first = sb.input_offsets[i];
      const int last = first + sb.block->input_ports()[i].width;
      if (first < point.signal.offset + point.signal.width && point.signal.offset < last)
        return true;
    }
  return false;
}

// Evaluates the outputs and derivatives at (t, x, u) and gathers y; throws SolverError
// when xdot is not finite.
class PointEvaluator {
 public:
  PointEvaluator(Simulator& simulator, const System& system, double t,
                 const std::vector<SignalSlice>& outputs)
      : simulator_(simulator), t_(t), outputs_(outputs) {
    xdot_.resize(static_cast<std::size_t>(system.state_size()));
    for (const SignalSlice& s : outputs) y_.resize(y_.size() + static_cast<std::size_t>(s.width));
  }

  void operator()(const std::vector<double>& x, const std::vector<double>& u,
                  const std::string& where) {
    ++evaluations_;
    const double* uu = u.empty() ? nullptr : u.data();
    if (simulator_.evaluate_point(t_, x.data(), uu, xdot_.data()) != 0)
      throw SolverError(
          "the right-hand side is not finite at " + where + " (t = " + format_number(t_) + ")", t_);
    std::size_t k = 0;
    for (const SignalSlice& s : outputs_)
      for (int e = 0; e < s.width; ++e) y_[k++] = simulator_.signals()[s.offset + e];
  }
  const std::vector<double>& xdot() const { return xdot_; }
  const std::vector<double>& y() const { return y_; }
  long evaluations() const { return evaluations_; }

 private:
  Simulator& simulator_;
  double t_;
  const std::vector<SignalSlice>& outputs_;
  std::vector<double> xdot_;
  std::vector<double> y_;
  long evaluations_ = 0;
};

// A's pattern with C's rows appended (rows n.. of a square pattern of size n + p whose
// last p columns are empty), so that one grouping serves both.
SparsityPattern with_output_rows(const SparsityPattern& a,
                                 const std::vector<std::vector<int>>& output_states) {
  const int n = a.size;
  const int p = static_cast<int>(output_states.size());
  std::vector<std::vector<int>> columns(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    columns[j].assign(a.rows.begin() + a.column_starts[j], a.rows.begin() + a.column_starts[j + 1]);
  for (int r = 0; r < p; ++r)
    for (int j : output_states[r]) columns[j].push_back(n + r);
  SparsityPattern out;
  out.size = n + p;
  out.column_starts.assign(static_cast<std::size_t>(n + p + 1), 0);
  for (int j = 0; j < n; ++j) {
    out.rows.insert(out.rows.end(), columns[j].begin(), columns[j].end());
    out.column_starts[j + 1] = static_cast<int>(out.rows.size());
  }
  for (int j = n; j < n + p; ++j) out.column_starts[j + 1] = out.column_starts[j];
  return out;
}

using Triplets = std::vector<Eigen::Triplet<double>>;

SparseMatrix from_triplets(int rows, int columns, const Triplets& entries) {
  SparseMatrix m(rows, columns);
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  return m;
}

void keep(Triplets& into, int row, int column, double value) {
  if (value != 0.0) into.emplace_back(row, column, value);
}

// A's and C's columns by the groups: every column of a group perturbed at once, +h and -h.
void state_columns(PointEvaluator& evaluate, const SparsityPattern& pattern,
                   const ColumnGroups& groups, const std::vector<double>& x0,
                   const std::vector<double>& h, int inputs, Triplets& a, Triplets& c) {
  const int n = static_cast<int>(x0.size());
  std::vector<double> x = x0;
  const std::vector<double> u(static_cast<std::size_t>(inputs), 0.0);
  std::vector<double> f_plus;
  std::vector<double> y_plus;
  for (int g = 0; g < groups.count; ++g) {
    const auto first = groups.columns.begin() + groups.group_starts[g];
    const auto last = groups.columns.begin() + groups.group_starts[g + 1];
    if (std::none_of(first, last, [n](int j) { return j < n; })) continue;  // C's padding
    for (auto it = first; it != last; ++it)
      if (*it < n) x[*it] = x0[*it] + h[*it];
    evaluate(x, u, "a perturbed state");
    f_plus = evaluate.xdot();
    y_plus = evaluate.y();
    for (auto it = first; it != last; ++it)
      if (*it < n) x[*it] = x0[*it] - h[*it];
    evaluate(x, u, "a perturbed state");
    for (auto it = first; it != last; ++it) {
      const int j = *it;
      if (j >= n) continue;
      x[j] = x0[j];
      for (int k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k) {
        const int r = pattern.rows[k];
        if (r < n)
          keep(a, r, j, (f_plus[r] - evaluate.xdot()[r]) / (2.0 * h[j]));
        else
          keep(c, r - n, j, (y_plus[r - n] - evaluate.y()[r - n]) / (2.0 * h[j]));
      }
    }
  }
}

// B's and D's columns, one input element at a time.
void input_columns(PointEvaluator& evaluate, const std::vector<double>& x0,
                   const std::vector<double>& h, Triplets& b, Triplets& d) {
  std::vector<double> u(h.size(), 0.0);
  std::vector<double> f_plus;
  std::vector<double> y_plus;
  for (std::size_t k = 0; k < h.size(); ++k) {
    const int column = static_cast<int>(k);
    u[k] = h[k];
    evaluate(x0, u, "a perturbed input");
    f_plus = evaluate.xdot();
    y_plus = evaluate.y();
    u[k] = -h[k];
    evaluate(x0, u, "a perturbed input");
    u[k] = 0.0;
    for (std::size_t r = 0; r < f_plus.size(); ++r)
      keep(b, static_cast<int>(r), column, (f_plus[r] - evaluate.xdot()[r]) / (2 * h[k]));
    for (std::size_t r = 0; r < y_plus.size(); ++r)
      keep(d, static_cast<int>(r), column, (y_plus[r] - evaluate.y()[r]) / (2 * h[k]));
  }
}

}  // namespace

double central_difference_increment(double value) {
  static const double base = std::cbrt(std::numeric_limits<double>::epsilon());
  return base * std::max(1.0, std::fabs(value));
}

LinearizationPorts resolve_linearization_ports(const System& system,
                                               const std::vector<std::string>& inputs,
                                               const std::vector<std::string>& outputs,
                                               const RequestNaming& named) {
  LinearizationPorts ports;
  for (const std::string& reference : inputs) {
    InputPoint point = leaf_input(system, reference);
    if (point.block < 0) {
      try {
        point.signal = signal_or_subsystem_port(system, reference);
      } catch (const DiagramError& e) {
        throw DiagramError(named("inputs", reference) + ": " + e.what() +
                           "; name an output signal or an input port of a block");
      }
    }
    if (!is_read(system, point))
      throw DiagramError(named("inputs", reference) +
                         ": no block input reads this signal, so a perturbation there changes "
                         "nothing; name a signal that feeds a block");
    ports.inputs.push_back(point);
    for (auto& name : element_names(reference, point.signal.width))
      ports.input_names.push_back(std::move(name));
  }
  for (const std::string& reference : outputs) {
    try {
      ports.outputs.push_back(signal_or_subsystem_port(system, reference));
    } catch (const DiagramError& e) {
      throw DiagramError(named("outputs", reference) + ": " + e.what());
    }
    for (auto& name : element_names(reference, ports.outputs.back().width))
      ports.output_names.push_back(std::move(name));
  }
  return ports;
}

LinearizationPorts resolve_linearization_ports(const System& system,
                                               const std::vector<std::string>& inputs,
                                               const std::vector<std::string>& outputs,
                                               const std::string& inputs_option,
                                               const std::string& outputs_option) {
  return resolve_linearization_ports(
      system, inputs, outputs, [&](const std::string& option, const std::string& value) {
        return (option == "inputs" ? inputs_option : outputs_option) + " " + value;
      });
}

std::vector<std::string> state_names(const System& system) {
  std::vector<std::string> names(static_cast<std::size_t>(system.state_size()));
  for (const SystemBlock& sb : system.blocks())
    for (int i = 0; i < sb.block->continuous_state_size(); ++i)
      names[sb.state_offset + i] = sb.name + "[" + std::to_string(i) + "]";
  return names;
}

Linearization linearize(Simulator& simulator, const System& system, double t,
                        const std::vector<double>& x0, const LinearizationPorts& ports) {
  simulator.set_input_points(ports.inputs);
  const int n = system.state_size();
  const int m = simulator.input_point_size();
  const int p = static_cast<int>(ports.output_names.size());
  PointEvaluator evaluate(simulator, system, t, ports.outputs);
  evaluate(x0, std::vector<double>(static_cast<std::size_t>(m), 0.0), "the operating point");

  Linearization lin;
  lin.time = t;
  lin.state = x0;
  // The inputs' increments scale with the signals they perturb, at the point.
  for (const InputPoint& point : ports.inputs)
    for (int e = 0; e < point.signal.width; ++e)
      lin.input_increments.push_back(
          central_difference_increment(simulator.signals()[point.signal.offset + e]));
  lin.state_increments.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) lin.state_increments[j] = central_difference_increment(x0[j]);
  const SparsityPattern& a_pattern = *simulator.jacobian_pattern();
  lin.pattern_nonzeros = a_pattern.nonzeros();
  const SparsityPattern pattern =
      with_output_rows(a_pattern, signal_state_dependencies(system, ports.outputs));
  const ColumnGroups groups = group_columns(pattern);
  lin.column_groups = groups.count;
  Triplets a_entries, b_entries, c_entries, d_entries;
  state_columns(evaluate, pattern, groups, x0, lin.state_increments, m, a_entries, c_entries);
  input_columns(evaluate, x0, lin.input_increments, b_entries, d_entries);
  evaluate(x0, std::vector<double>(static_cast<std::size_t>(m), 0.0),
           "the operating point");  // leaves the signals at the point
  lin.evaluations = evaluate.evaluations();
  lin.a = from_triplets(n, n, a_entries);
  lin.b = from_triplets(n, m, b_entries);
  lin.c = from_triplets(p, n, c_entries);
  lin.d = from_triplets(p, m, d_entries);
  return lin;
}

}  // namespace flotilla

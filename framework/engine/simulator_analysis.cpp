// The Simulator's evaluations for linearization and trim: the outputs and derivatives at
// a given point, with perturbations added at linearization input points.
#include <algorithm>

#include "framework/engine/all_finite.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla {

void Simulator::initialize_at_start() {
  initialize();
  shared_.continuous_state = x_.data();
}

void Simulator::set_operating_point(double t, std::span<const double> x, std::span<const double> xd,
                                    std::span<const double> modes) {
  const auto check = [](const char* what, std::size_t given, std::size_t size) {
    if (given != size)
      throw DiagramError(std::string("the operating point has ") + std::to_string(given) + " " +
                         what + ", the diagram " + std::to_string(size));
  };
  check("continuous states", x.size(), x_.size());
  check("discrete states", xd.size(), xd_.size());
  check("modes", modes.size(), modes_.size());
  std::copy(x.begin(), x.end(), x_.begin());
  std::copy(xd.begin(), xd.end(), xd_.begin());
  std::copy(modes.begin(), modes.end(), modes_.begin());
  shared_.time = t;
  shared_.continuous_state = x_.data();
  run_steps(all_steps_);
}

void Simulator::set_input_points(const std::vector<InputPoint>& points) {
  for (const PerturbedInput& p : perturbed_inputs_)
    input_slices_[p.block][p.port].data = const_cast<double*>(p.driver);
  perturbed_inputs_.clear();
  const auto& blocks = system_.blocks();
  std::vector<int> first_element;  // per point: its first index into the perturbation
  input_point_size_ = 0;
  for (const InputPoint& point : points) {
    first_element.push_back(input_point_size_);
    input_point_size_ += point.signal.width;
  }
  std::vector<char> reached(points.size(), 0);
  perturbed_first_.assign(blocks.size() + 1, 0);
  int buffer = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    perturbed_first_[b] = static_cast<int>(perturbed_inputs_.size());
    const SystemBlock& sb = blocks[b];
    for (std::size_t i = 0; i < sb.input_offsets.size(); ++i) {
      PerturbedInput in;
      in.block = static_cast<int>(b);
      in.port = static_cast<int>(i);
      in.width = sb.block->input_ports()[i].width;
      in.driver = signals_.data() + sb.input_offsets[i];
      for (std::size_t k = 0; k < points.size(); ++k) {
        const InputPoint& point = points[k];
        if (point.block >= 0 && (point.block != in.block || point.port != in.port)) continue;
        for (int e = 0; e < in.width; ++e) {
          const int at = sb.input_offsets[i] + e - point.signal.offset;
          if (at < 0 || at >= point.signal.width) continue;
          in.added.emplace_back(e, first_element[k] + at);
          reached[k] = 1;
        }
      }
      if (in.added.empty()) continue;
      in.buffer = buffer;
      buffer += in.width;
      perturbed_inputs_.push_back(std::move(in));
    }
  }
  perturbed_first_[blocks.size()] = static_cast<int>(perturbed_inputs_.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    if (reached[k] == 0)
      throw DiagramError("linearization input " + std::to_string(k + 1) +
                         ": no block input reads that signal");
  perturbed_values_.assign(static_cast<std::size_t>(buffer), 0.0);
  for (const PerturbedInput& p : perturbed_inputs_)
    input_slices_[p.block][p.port].data = perturbed_values_.data() + p.buffer;
}

void Simulator::refresh_perturbed_inputs(int block, const double* u) {
  for (int k = perturbed_first_[block]; k < perturbed_first_[block + 1]; ++k) {
    const PerturbedInput& p = perturbed_inputs_[k];
    double* into = perturbed_values_.data() + p.buffer;
    std::copy(p.driver, p.driver + p.width, into);
    if (u != nullptr)
      for (const auto& [element, index] : p.added) into[element] += u[index];
  }
}

int Simulator::evaluate_point(double t, const double* x, const double* u, double* xdot) {
  const bool perturbed = !perturbed_inputs_.empty();
  shared_.time = t;
  shared_.continuous_state = x;
  for (const StepCall& step : continuous_steps_) {
    if (perturbed) refresh_perturbed_inputs(step.index, u);
    step.run();
  }
  int status = 0;
  if (xdot != nullptr) {
    for (const DerivativeCall& d : derivatives_) {
      if (perturbed) refresh_perturbed_inputs(d.index, u);
      d.run(xdot);
    }
    status = all_finite(xdot, static_cast<std::size_t>(system_.state_size())) ? 0 : 1;
  }
  shared_.continuous_state = x_.data();
  return status;
}

}  // namespace flotilla

#include "framework/engine/failure_diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <vector>

#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

const SystemBlock* block_of_state(const System& system, int state) {
  for (const SystemBlock& sb : system.blocks()) {
    const int n = sb.block->continuous_state_size();
    if (n > 0 && state >= sb.state_offset && state < sb.state_offset + n) return &sb;
  }
  return nullptr;
}

// A state counts as growing without bound when it is this many times its initial size
// (or 1, when it started smaller) as the step collapses.
constexpr double kGrowthFactor = 1e6;
constexpr std::size_t kStatesNamed = 3;

// 4 significant digits: enough to say how far from its tolerance or its start a state is.
std::string brief(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// Names states, giving each block's origin at its first mention only.
class StateNamer {
 public:
  explicit StateNamer(const System& system) : system_(system) {}
  std::string operator()(int state) {
    const SystemBlock* sb = block_of_state(system_, state);
    if (sb == nullptr) return "state " + std::to_string(state);
    const int n = sb->block->continuous_state_size();
    std::string out = n > 1 ? "state " + std::to_string(state - sb->state_offset) + " of " : "";
    out += "'" + sb->name + "'";
    if (!sb->origin.empty() && named_.insert(sb).second) out += " (" + sb->origin + ")";
    return out;
  }

 private:
  const System& system_;
  std::set<const SystemBlock*> named_;
};

std::string where(const SystemBlock& sb) {
  return sb.origin.empty() ? "" : " (" + sb.origin + ")";
}

std::string non_finite_sentence(const System& system, const NonFiniteSource& source) {
  const SystemBlock& sb = system.blocks()[static_cast<std::size_t>(source.block)];
  if (source.port < 0)
    return "the derivative of " + StateNamer(system)(sb.state_offset + source.element) +
           " is not finite (" + format_number(source.value) +
           ") at t = " + format_number(source.time) + ", while every output it reads is finite";
  const auto& port = sb.block->output_ports()[static_cast<std::size_t>(source.port)];
  std::string element = port.width > 1 ? "[" + std::to_string(source.element) + "]" : "";
  return "the first block whose output is not finite is '" + sb.name + "'" + where(sb) +
         ": its output " + port.name + element + " is " + format_number(source.value) +
         " at t = " + format_number(source.time) + ", while every output it reads is finite";
}

// The states (most grown first) that are kGrowthFactor times their initial size.
std::vector<int> grown_states(const FailedStep& failed, std::span<const double> initial) {
  std::vector<int> grown;
  for (std::size_t i = 0; i < failed.state.size() && i < initial.size(); ++i) {
    const double scale = std::max(1.0, std::fabs(initial[i]));
    if (!(std::fabs(failed.state[i]) < kGrowthFactor * scale)) grown.push_back(static_cast<int>(i));
  }
  auto growth = [&](int i) {
    return std::fabs(failed.state[i]) / std::max(1.0, std::fabs(initial[i]));
  };
  std::stable_sort(grown.begin(), grown.end(), [&](int a, int b) { return growth(a) > growth(b); });
  return grown;
}

std::string growth_sentence(const System& system, const FailedStep& failed,
                            std::span<const double> initial, double start_time,
                            const std::vector<int>& grown, double time) {
  std::string out = "the solution grows without bound near t = " + format_number(time) + ": ";
  StateNamer name(system);
  for (std::size_t k = 0; k < grown.size() && k < kStatesNamed; ++k) {
    const int i = grown[k];
    out += (k > 0 ? "; " : "") + name(i) + " is " +
           brief(failed.state[static_cast<std::size_t>(i)]) + " (" +
           format_number(initial[static_cast<std::size_t>(i)]) +
           " at t = " + format_number(start_time) + ")";
  }
  if (grown.size() > kStatesNamed)
    out += "; and " + std::to_string(grown.size() - kStatesNamed) + " more states";
  return out;
}

std::string error_sentence(const System& system, const FailedStep& failed) {
  std::vector<int> order(failed.weighted_errors.size());
  std::iota(order.begin(), order.end(), 0);
  auto error = [&](int i) {
    return std::fabs(failed.weighted_errors[static_cast<std::size_t>(i)]);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return error(a) > error(b); });
  std::string out;
  StateNamer name(system);
  for (std::size_t k = 0; k < order.size() && k < kStatesNamed; ++k) {
    if (!(error(order[k]) > 0.0)) break;
    out += (k > 0 ? "; " : "") + name(order[k]) + ", " + brief(error(order[k])) +
           " times its tolerance";
  }
  return out.empty() ? "" : "the states whose error estimates limit the step: " + out;
}

}  // namespace

std::string explain_failure(const System& system, const FailedStep& failed, double time,
                            std::span<const double> initial_state, double start_time,
                            const NonFiniteSource& non_finite) {
  if (failed.rhs_not_finite && non_finite.block >= 0)
    return non_finite_sentence(system, non_finite);
  const std::vector<int> grown = grown_states(failed, initial_state);
  if (!grown.empty() && (failed.step_too_small || failed.rhs_not_finite))
    return growth_sentence(system, failed, initial_state, start_time, grown, time);
  return error_sentence(system, failed);
}

}  // namespace flotilla

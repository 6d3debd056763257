#include "blocks/generic/integrator.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "blocks/generic/param_helpers.hpp"
#include "blocks/generic/switching_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {}  // namespace

Integrator::Integrator(Eigen::VectorXd initial_condition)
    : Integrator(std::move(initial_condition), IntegratorOptions{}) {}

Integrator::Integrator(Eigen::VectorXd initial_condition, IntegratorOptions options)
    : initial_condition_(std::move(initial_condition)), reset_(options.reset.has_value()) {
  const int n = static_cast<int>(initial_condition_.size());
  declare_input("u", n);
  declare_output("y", n, false);
  declare_continuous_state(n);
  declare_state_coupling(StateCoupling::kNone);
  std::vector<ZeroCrossingSurface> surfaces;
  if (reset_) {
    declare_input("reset", 1);
    declare_input("value", n);
    surfaces.push_back({"reset", *options.reset});
  }
  lower_ = options.lower_limit.size() == 0 ? Eigen::VectorXd::Constant(n, -detail::kNoLimit)
                                           : std::move(options.lower_limit);
  upper_ = options.upper_limit.size() == 0 ? Eigen::VectorXd::Constant(n, detail::kNoLimit)
                                           : std::move(options.upper_limit);
  declare_limits(surfaces);
  if (surfaces.size() == 1) surfaces[0].name = "";
  declare_zero_crossings(std::move(surfaces));
}

// Checks the limits and declares, for each element with a finite limit, its surfaces (and
// the modes and major steps of a limited integrator).
void Integrator::declare_limits(std::vector<ZeroCrossingSurface>& surfaces) {
  const int n = static_cast<int>(initial_condition_.size());
  if (lower_.size() != n || upper_.size() != n)
    throw DiagramError("lower_limit and upper_limit must have " + std::to_string(n) +
                       " entries (the width), got " + std::to_string(lower_.size()) + " and " +
                       std::to_string(upper_.size()));
  upper_surface_.assign(static_cast<std::size_t>(n), -1);
  lower_surface_.assign(static_cast<std::size_t>(n), -1);
  release_surface_.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (!(lower_[i] < upper_[i]))
      throw DiagramError("expected lower_limit < upper_limit, got lower_limit[" +
                         std::to_string(i) + "] = " + detail::format_number(lower_[i]) +
                         " and upper_limit[" + std::to_string(i) +
                         "] = " + detail::format_number(upper_[i]));
    const auto k = static_cast<std::size_t>(i);
    if (std::isfinite(upper_[i])) {
      upper_surface_[k] = static_cast<int>(surfaces.size());
      surfaces.push_back({detail::element_name("upper", i, n), CrossingDirection::kRising});
    }
    if (std::isfinite(lower_[i])) {
      lower_surface_[k] = static_cast<int>(surfaces.size());
      surfaces.push_back({detail::element_name("lower", i, n), CrossingDirection::kFalling});
    }
    if (upper_surface_[k] >= 0 || lower_surface_[k] >= 0) {
      release_surface_[k] = static_cast<int>(surfaces.size());
      surfaces.push_back({detail::element_name("release", i, n), CrossingDirection::kEither});
      limited_ = true;
    }
  }
  initial_condition_ = initial_condition_.cwiseMax(lower_).cwiseMin(upper_);
  if (!limited_) return;
  declare_modes(n);
  declare_major_steps();
}

void Integrator::outputs(const Context& ctx) const {
  VectorMap y = ctx.output(0);
  y = ctx.state();
  if (!limited_) return;
  const ConstVectorMap modes = ctx.modes();
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (modes[i] > 0.0) y[i] = upper_[i];
    if (modes[i] < 0.0) y[i] = lower_[i];
  }
}

void Integrator::derivatives(const Context& ctx, VectorMap xdot) const {
  xdot = ctx.input(0);
  if (!limited_) return;
  const ConstVectorMap modes = ctx.modes();
  for (Eigen::Index i = 0; i < xdot.size(); ++i)
    if (modes[i] != 0.0) xdot[i] = 0.0;
}

void Integrator::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0 = initial_condition_;
}

// The reset input; per limited element, while free x - upper (rising: hold at upper) and
// x - lower (falling: hold at lower), while held u (release), else constants (a surface
// that cannot cross: 0 for the limit held, 1 for the release while free).
void Integrator::zero_crossings(const Context& ctx, std::span<double> g) const {
  if (reset_) g[0] = ctx.input(1)[0];
  if (!limited_) return;
  const ConstVectorMap x = ctx.state();
  const ConstVectorMap u = ctx.input(0);
  const ConstVectorMap modes = ctx.modes();
  for (std::size_t k = 0; k < upper_surface_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    if (upper_surface_[k] >= 0) g[upper_surface_[k]] = modes[i] > 0.0 ? 0.0 : x[i] - upper_[i];
    if (lower_surface_[k] >= 0) g[lower_surface_[k]] = modes[i] < 0.0 ? 0.0 : x[i] - lower_[i];
    if (release_surface_[k] >= 0) g[release_surface_[k]] = modes[i] == 0.0 ? 1.0 : u[i];
  }
}

double Integrator::hold(int i, double& x, double u, bool reached_upper, bool reached_lower) const {
  if (x >= upper_[i] || (reached_upper && !(x <= lower_[i]))) {
    x = upper_[i];
    return u > 0.0 ? 1.0 : 0.0;
  }
  if (x <= lower_[i] || reached_lower) {
    x = lower_[i];
    return u < 0.0 ? -1.0 : 0.0;
  }
  return 0.0;
}

// A reset sets x to the value input, clamped to the limits, and frees every element (held
// again where the value is at a limit and u points outward). Otherwise an element held at
// a limit whose release surface crossed is freed, and a free one that reached (or, with
// detection off, passed) a limit is clamped to it and held if u points outward.
void Integrator::on_zero_crossing(const Context& ctx, EventContext& event) const {
  VectorMap x = event.state();
  const bool reset = reset_ && event.crossed(0);
  if (reset) x = ctx.input(2).cwiseMax(lower_).cwiseMin(upper_);
  if (!limited_) return;
  VectorMap modes = event.modes();
  const ConstVectorMap u = ctx.input(0);
  for (std::size_t k = 0; k < upper_surface_.size(); ++k) {
    const int i = static_cast<int>(k);
    const double m = reset ? 0.0 : ctx.modes()[i];
    if (m != 0.0) {
      x[i] = m > 0.0 ? upper_[i] : lower_[i];
      if (crossed(event, release_surface_[k])) modes[i] = 0.0;
      continue;
    }
    const bool upper = !reset && crossed(event, upper_surface_[k]);
    const bool lower = !reset && crossed(event, lower_surface_[k]);
    modes[i] = hold(i, x[i], u[i], upper, lower);
  }
}

// A free element exactly at a limit with u pointing outward (x(0) at a limit: no surface
// crossed there) is held; a held element whose u points inward is released (u jumped at
// an event of another block, e.g. a bounce's velocity reset: the release surface never
// crossed zero).
void Integrator::major_step(const Context& ctx, EventContext& event) const {
  const ConstVectorMap x = ctx.state();
  const ConstVectorMap u = ctx.input(0);
  VectorMap modes = event.modes();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double m = ctx.modes()[i];
    if ((m > 0.0 && u[i] < 0.0) || (m < 0.0 && u[i] > 0.0)) {
      modes[i] = 0.0;
      continue;
    }
    if (m != 0.0) continue;
    if (x[i] >= upper_[i] && u[i] > 0.0) modes[i] = 1.0;
    if (x[i] <= lower_[i] && u[i] < 0.0) modes[i] = -1.0;
  }
}

namespace {

std::optional<CrossingDirection> reset_direction(const Params& p) {
  const std::string reset = p.string("reset", "none");
  if (reset == "none") return std::nullopt;
  if (reset == "rising") return CrossingDirection::kRising;
  if (reset == "falling") return CrossingDirection::kFalling;
  if (reset == "either") return CrossingDirection::kEither;
  throw p.error("reset",
                "expected \"none\", \"rising\", \"falling\" or \"either\", got \"" + reset + "\"");
}

std::unique_ptr<Block> make_integrator(const Params& p) {
  const int width = detail::broadcast_width(p, {"upper_limit", "lower_limit"});
  Eigen::VectorXd x0;
  if (!p.has("initial_condition"))
    x0 = Eigen::VectorXd::Zero(width);
  else if (p.raw("initial_condition").is_number() || p.has("width"))
    x0 = p.vector("initial_condition", width);
  else
    x0 = p.vector("initial_condition");
  const int n = static_cast<int>(x0.size());
  IntegratorOptions options;
  options.reset = reset_direction(p);
  options.lower_limit = p.has("lower_limit") ? p.vector("lower_limit", n)
                                             : Eigen::VectorXd::Constant(n, -detail::kNoLimit);
  options.upper_limit = p.has("upper_limit") ? p.vector("upper_limit", n)
                                             : Eigen::VectorXd::Constant(n, detail::kNoLimit);
  return std::make_unique<Integrator>(std::move(x0), std::move(options));
}

}  // namespace

// clang-format off
FLOTILLA_REGISTER_BLOCK(integrator, {
  .name = "Integrator",
  .category = "continuous",
  .summary = "x_dot = u, y = x; optionally reset to the input value when the input reset "
             "crosses zero, and held at lower_limit / upper_limit (anti-windup: element i "
             "stays at a limit it reaches, x_dot_i = 0 and y_i the limit, while u_i points "
             "outward, and leaves when u_i crosses zero)",
  .params = {{"initial_condition", "vector", "0",
              "x(0); its length sets the width; clamped to the limits"},
             {"width", "integer", "1", "width when initial_condition is a number or absent"},
             {"reset", "string", "none",
              "none, rising, falling or either: the crossing of zero of the input reset "
              "that sets x to the input value (clamped to the limits); not none adds "
              "those inputs"},
             {"lower_limit", "vector", "-infinity", "the least x (omit for none)"},
             {"upper_limit", "vector", "+infinity", "the greatest x (omit for none)"}},
  .inputs = {{"u", "width", "the derivative"},
             {"reset", "1", "only with reset: the signal whose crossing of zero resets x"},
             {"value", "width", "only with reset: x after a reset, read at the event"}},
  .outputs = {{"y", "width", "the state x, or the limit it is held at (no feedthrough)"}},
  .make = make_integrator,
})
// clang-format on

}  // namespace flotilla::blocks

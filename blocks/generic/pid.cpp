#include "blocks/generic/pid.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "blocks/generic/choice_param.hpp"
#include "blocks/generic/param_helpers.hpp"
#include "blocks/generic/switching_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

namespace {

// Modes: the saturation's (-1 lower, 0 linear, +1 upper), then the time of the last crossing
// its handler took (switching_helpers.hpp); with clamping, the mode clamped (-1 / 0 / +1), the
// time of the last integrand crossing and the time of the last exit from saturation.
constexpr int kSaturation = 0;
constexpr int kSwitched = 1;
constexpr int kClamped = 2;
constexpr int kIntegrandSwitched = 3;
constexpr int kExited = 4;
// Surfaces.
constexpr int kUpper = 0;
constexpr int kLower = 1;
constexpr int kIntegrand = 2;

double sign(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

void check_finite(double x, const char* name) {
  if (!std::isfinite(x))
    throw DiagramError(std::string(name) + " must be a finite number, got " +
                       detail::format_number(x));
}

}  // namespace

Pid::Pid(const PidSettings& settings) : s_(settings) {
  for (auto [x, name] : {std::pair{s_.P, "P"},
                         {s_.I, "I"},
                         {s_.D, "D"},
                         {s_.Kb, "Kb"},
                         {s_.initial_condition_integrator, "initial_condition_integrator"},
                         {s_.initial_condition_filter, "initial_condition_filter"}})
    check_finite(x, name);
  if (s_.D != 0.0 && (!(s_.N > 0.0) || !std::isfinite(s_.N)))
    throw DiagramError("N (the derivative filter coefficient) must be a positive number, got " +
                       detail::format_number(s_.N));
  if (!(s_.lower_saturation_limit < s_.upper_saturation_limit))
    throw DiagramError("expected lower_saturation_limit < upper_saturation_limit, got " +
                       detail::format_number(s_.lower_saturation_limit) + " and " +
                       detail::format_number(s_.upper_saturation_limit));
  kp_ = s_.P;
  ki_ = s_.ideal ? s_.P * s_.I : s_.I;
  kd_ = s_.ideal ? s_.P * s_.D : s_.D;
  filter_ = s_.D != 0.0;
  limited_ = std::isfinite(s_.upper_saturation_limit) || std::isfinite(s_.lower_saturation_limit);
  clamping_ = s_.anti_windup == AntiWindup::kClamping;
  if (!limited_ && s_.anti_windup != AntiWindup::kNone)
    throw DiagramError(
        "anti_windup_method needs a saturation: give upper_saturation_limit or "
        "lower_saturation_limit");
  declare_input("e", 1);
  declare_output("u", 1, kp_ != 0.0 || filter_);
  declare_continuous_state(filter_ ? 2 : 1);
  // x_i_dot reads v (both states) only with back-calculation; x_f_dot reads x_f.
  if (s_.anti_windup == AntiWindup::kBackCalculation)
    declare_state_coupling(StateCoupling::kDense);
  else
    declare_state_coupling(filter_ ? StateCoupling::kDiagonal : StateCoupling::kNone);
  if (!limited_) return;
  std::vector<ZeroCrossingSurface> surfaces = {{"upper", CrossingDirection::kEither},
                                               {"lower", CrossingDirection::kEither}};
  if (clamping_) surfaces.push_back({"integrand", CrossingDirection::kEither});
  declare_zero_crossings(std::move(surfaces));
  declare_modes(clamping_ ? 5 : 2);
  declare_major_steps();
}

double Pid::presaturation(const Context& ctx, double* d) const {
  const double e = ctx.input(0)[0];
  const ConstVectorMap x = ctx.state();
  *d = filter_ ? s_.N * (kd_ * e - x[1]) : 0.0;
  return kp_ * e + x[0] + *d;
}

double Pid::saturation_mode(double v) const {
  if (v >= s_.upper_saturation_limit) return 1.0;
  return v <= s_.lower_saturation_limit ? -1.0 : 0.0;
}

// Clamps at a limit where the output is saturated and ki e (sign w) points outward; releases
// when ki e points inward; otherwise (desaturation included) keeps the mode.
double Pid::clamp_mode(double clamped, double sat, double w) {
  if (sat != 0.0 && w == sat) return sat;
  if (clamped != 0.0 && w == -clamped) return 0.0;
  return clamped;
}

void Pid::outputs(const Context& ctx) const {
  double d = 0.0;
  const double v = presaturation(ctx, &d);
  double u = v;
  if (limited_) {
    const double m = ctx.modes()[kSaturation];
    if (m > 0.0) u = s_.upper_saturation_limit;
    if (m < 0.0) u = s_.lower_saturation_limit;
  }
  ctx.output(0)[0] = u;
}

void Pid::derivatives(const Context& ctx, VectorMap xdot) const {
  double d = 0.0;
  const double v = presaturation(ctx, &d);
  const double integrand = ki_ * ctx.input(0)[0];
  xdot[0] = clamping_ && ctx.modes()[kClamped] != 0.0 ? 0.0 : integrand;
  if (filter_) xdot[1] = d;
  if (!limited_) return;
  const double m = ctx.modes()[kSaturation];
  if (m == 0.0) return;
  if (s_.anti_windup == AntiWindup::kBackCalculation) {
    const double u = m > 0.0 ? s_.upper_saturation_limit : s_.lower_saturation_limit;
    xdot[0] += s_.Kb * (u - v);
  }
}

void Pid::initial_conditions(const Context&, VectorMap x0, VectorMap) const {
  x0[0] = s_.initial_condition_integrator;
  if (filter_) x0[1] = s_.initial_condition_filter;
}

void Pid::initial_modes(const Context& ctx, VectorMap modes) const {
  if (!limited_) return;
  double d = 0.0;
  modes[kSaturation] = saturation_mode(presaturation(ctx, &d));
  modes[kSwitched + kSaturation] = detail::kNoCrossing;
  if (!clamping_) return;
  modes[kClamped] = clamp_mode(0.0, modes[kSaturation], sign(ki_ * ctx.input(0)[0]));
  modes[kIntegrandSwitched] = detail::kNoCrossing;
  modes[kExited] = detail::kNoCrossing;
}

// v - upper and v - lower (a constant of its sign for an infinite limit).
void Pid::zero_crossings(const Context& ctx, std::span<double> g) const {
  double d = 0.0;
  const double v = presaturation(ctx, &d);
  g[kUpper] = std::isfinite(s_.upper_saturation_limit) ? v - s_.upper_saturation_limit : -1.0;
  g[kLower] = std::isfinite(s_.lower_saturation_limit) ? v - s_.lower_saturation_limit : 1.0;
  if (clamping_) g[kIntegrand] = ki_ * ctx.input(0)[0];
}

// The direction of a crossing sets the mode (the values lie on the surface, on either side
// within the root tolerance); when both limits crossed in one step (detection off), v does.
// The sign of ki e: the direction of an integrand crossing (at the end of a step that crossed,
// detection off, the values have that sign too), else the values.
void Pid::on_zero_crossing(const Context& ctx, EventContext& event) const {
  VectorMap modes = event.modes();
  const bool upper = event.crossed(kUpper);
  const bool lower = event.crossed(kLower);
  double d = 0.0;
  double m = upper || lower ? saturation_mode(presaturation(ctx, &d)) : modes[kSaturation];
  for (const Crossing& c : event.crossings()) {
    const bool rising = c.direction == CrossingDirection::kRising;
    if (upper != lower && c.surface == kUpper) m = rising ? 1.0 : 0.0;
    if (upper != lower && c.surface == kLower) m = rising ? 0.0 : -1.0;
  }
  const bool exited = modes[kSaturation] != 0.0 && m == 0.0;
  modes[kSaturation] = m;
  if (upper || lower) detail::mark_crossing(ctx, modes, kSwitched, kSaturation);
  if (!clamping_) return;
  if (exited) modes[kExited] = ctx.time();
  double w = sign(ki_ * ctx.input(0)[0]);
  for (const Crossing& c : event.crossings())
    if (c.surface == kIntegrand) w = c.direction == CrossingDirection::kRising ? 1.0 : -1.0;
  if (event.crossed(kIntegrand)) modes[kIntegrandSwitched] = ctx.time();
  modes[kClamped] = clamp_mode(modes[kClamped], m, w);
}

// The modes follow the values except right after a crossing (e jumped at another block's
// event, or the run started on a limit). With clamping, a major step strictly after the last
// exit from saturation, the output still inside the limits, releases: the integrator stays
// frozen for the one integrator step after the exit and resumes at its end. (CVODE is not
// reinitialised at a mode change in a major step: x_i_dot jumps there.)
void Pid::major_step(const Context& ctx, EventContext& event) const {
  VectorMap modes = event.modes();
  double d = 0.0;
  if (detail::mode_follows_values(ctx, kSwitched, kSaturation)) {
    const double m = saturation_mode(presaturation(ctx, &d));
    if (clamping_ && modes[kSaturation] != 0.0 && m == 0.0) modes[kExited] = ctx.time();
    modes[kSaturation] = m;
  }
  if (!clamping_) return;
  if (modes[kIntegrandSwitched] != ctx.time())
    modes[kClamped] = clamp_mode(modes[kClamped], modes[kSaturation], sign(ki_ * ctx.input(0)[0]));
  if (modes[kSaturation] == 0.0 && ctx.time() > modes[kExited]) modes[kClamped] = 0.0;
}

namespace {

std::unique_ptr<Block> make_pid(const Params& p) {
  PidSettings s;
  s.ideal = detail::choice(p, "form", "parallel", {"parallel", "ideal"}) == 1;
  s.P = p.scalar("P", 1.0);
  s.I = p.scalar("I", 1.0);
  s.D = p.scalar("D", 0.0);
  s.N = p.scalar("N", 100.0);
  s.initial_condition_integrator = p.scalar("initial_condition_integrator", 0.0);
  s.initial_condition_filter = p.scalar("initial_condition_filter", 0.0);
  if (p.has("initial_condition_filter") && s.D == 0.0)
    throw p.error("initial_condition_filter", "not allowed with D = 0 (no derivative filter)");
  s.upper_saturation_limit = p.scalar("upper_saturation_limit", detail::kNoLimit);
  s.lower_saturation_limit = p.scalar("lower_saturation_limit", -detail::kNoLimit);
  s.anti_windup = static_cast<AntiWindup>(
      detail::choice(p, "anti_windup_method", "none", {"none", "back_calculation", "clamping"}));
  s.Kb = p.scalar("Kb", 1.0);
  if (p.has("Kb") && s.anti_windup != AntiWindup::kBackCalculation)
    throw p.error("Kb", "only with anti_windup_method \"back_calculation\"");
  return std::make_unique<Pid>(s);
}

}  // namespace

// clang-format off
FLOTILLA_REGISTER_BLOCK(pid, {
  .name = "PID",
  .category = "continuous",
  .summary = "Simulink's PID Controller (continuous): u = sat(v), v = C(s) e with C(s) = "
             "P + I / s + D N / (1 + N / s) (parallel) or P (1 + I / s + D N / (1 + N / s)) "
             "(ideal); states x_i (integrator) and, when D != 0, x_f (filter): d = N (kd e - "
             "x_f), x_f_dot = d, v = kp e + x_i + d, x_i_dot = ki e (+ Kb (u - v) with "
             "back_calculation; 0 with clamping while the mode clamped is set: at a limit's crossing "
             "into saturation or an integrand crossing of ki e while saturated, when ki e points "
             "outward; released at the integrand crossing where ki e turns inward, or at a major "
             "step with the output inside the limits strictly after the last exit from saturation: "
             "frozen for one integrator step after the exit; a sliding mode along the limit is "
             "followed step by step, a crossing a step (tiny steps: slow); a mode change in a major step does not "
             "reinitialise CVODE); kp, ki, kd = P, I, D (parallel) or P, P I, P D (ideal); zero crossings upper, "
             "lower at the limits (mode -1 lower, 0 linear, +1 upper), integrand (ki e, with clamping)",
  .params = {{"form", "string", "parallel", "parallel or ideal"},
             {"P", "number", "1", "proportional gain"},
             {"I", "number", "1", "integral gain"},
             {"D", "number", "0", "derivative gain (0: no derivative filter state)"},
             {"N", "number", "100", "derivative filter coefficient N > 0 (pole at s = -N)"},
             {"initial_condition_integrator", "number", "0", "x_i(0)"},
             {"initial_condition_filter", "number", "0", "x_f(0) (only with D != 0)"},
             {"upper_saturation_limit", "number", "+infinity", "the greatest u (omit for none)"},
             {"lower_saturation_limit", "number", "-infinity", "the least u (omit for none)"},
             {"anti_windup_method", "string", "none",
              "none, back_calculation or clamping (conditional integration, released when ki e "
              "turns inward or one integrator step after the output leaves saturation; both need "
              "a limit)"},
             {"Kb", "number", "1", "back-calculation gain (only with back_calculation)"}},
  .inputs = {{"e", "1", "the error"}},
  .outputs = {{"u", "1", "the control, saturated (direct feedthrough unless P = D = 0)"}},
  .make = make_pid,
})
// clang-format on

}  // namespace flotilla::blocks

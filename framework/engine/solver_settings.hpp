#pragma once
// How a diagram is integrated: method, tolerances, horizon and output grid.
#include <string>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"

namespace flotilla {

enum class Method {
  kBdf,    // CVODE, variable-order BDF (stiff problems)
  kAdams,  // CVODE, variable-order Adams-Moulton (non-stiff problems)
  kRk4,    // classical fixed-step Runge-Kutta, for cross-checks
};

enum class LinearSolver {
  kAutomatic,  // Adams: fixed point; BDF: dense for small systems, else sparse (KLU)
  kDense,      // Newton with a dense direct solver and a difference-quotient Jacobian
  kSparse,     // Newton with KLU (sparse LU) and a Jacobian by grouped differences over the
               // sparsity pattern that the diagram's wiring gives ("klu" in files)
  kKrylov,     // Newton with matrix-free GMRES (SPGMR), Jacobian-vector products by differences
  kNone,       // fixed-point (functional) iteration, no linear solver
};

// Which zero-crossing surfaces the integrator locates (Simulink's "Zero-crossing control"):
// those of the blocks that do not turn it off ("zero_crossing_detection": false), all, or
// none. A surface that is not located is still watched: at the end of each step where it
// changed sign its block's handler runs there, as a step past the event.
enum class ZeroCrossingControl { kUseLocalSettings, kEnableAll, kDisableAll };

struct SolverSettings {
  Method method = Method::kBdf;
  LinearSolver linear_solver = LinearSolver::kAutomatic;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  double max_step = 0.0;      // 0: no limit
  double initial_step = 0.0;  // 0: CVODE's estimate
  double min_step = 0.0;      // 0: kMinStepUlps units of roundoff of the time (minimum_step())
  long max_steps = 500000;    // the most steps between two output times (or sample hits)
  double rk4_step = 1e-3;     // step of the fixed-step method
  double start_time = 0.0;
  double final_time = 10.0;
  double output_interval = 0.01;  // the logging grid: start_time + k * output_interval
  ZeroCrossingControl zero_crossing_control = ZeroCrossingControl::kUseLocalSettings;
  // The chattering guard: a block whose zero crossings follow each other, each within
  // zero_crossing_time_tolerance * max(1, |t|) of the previous one, more than this many
  // times in a row, fails the run (Simulink's "Number of consecutive zero crossings").
  long max_consecutive_zero_crossings = 1000;
  double zero_crossing_time_tolerance = 1e-10;

  bool operator==(const SolverSettings&) const = default;
};

std::string to_string(Method method);
std::string to_string(LinearSolver solver);
// Parse the names used in files and on the command line ("bdf", "adams", "rk4";
// "auto", "dense", "klu", "krylov", "none"); throw DiagramError naming the accepted names.
Method parse_method(const std::string& name);
LinearSolver parse_linear_solver(const std::string& name);
// "use_local_settings", "enable_all", "disable_all".
std::string to_string(ZeroCrossingControl control);
ZeroCrossingControl parse_zero_crossing_control(const std::string& name);
// A solver setting out of range; key() is its name in files ("rtol", "t_final", ...).
class SolverSettingError : public DiagramError {
 public:
  SolverSettingError(std::string key, const std::string& message)
      : DiagramError(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The most rk4 steps a run may take over [t_start, t_final]: (t_final - t_start) / rk4_step
// above this is refused (a smaller step would take days, or overflow the step count).
inline constexpr double kMaxRk4Steps = 1e9;

// The smallest step CVODE may take at time t when min_step is 0: kMinStepUlps units of
// roundoff of t (2.2e-13 |t|; none at t = 0), so that t + h still carries h to three
// digits. A solution that needs smaller steps is singular there (it grows without bound,
// or jumps where the diagram declares no event), and the run fails saying so instead of
// creeping on at steps of 1e-150 that no longer move t. It is relative to the time, not to
// the horizon: a fast transition late in a long run (Van der Pol over 1e7 s) is legitimate.
// Never above max_step.
inline constexpr double kMinStepUlps = 1000.0;
double minimum_step(const SolverSettings& settings, double t);

// Throws SolverSettingError when a value is out of range (non-positive tolerance, ...).
void validate(const SolverSettings& settings);

// The settings a diagram's "solver" object gives (its values resolved: plain numbers and
// strings; keys method, linear_solver, rtol, atol, max_step, initial_step, min_step, max_steps,
// rk4_step, t_start, t_final, output_interval, zero_crossing_control,
// max_consecutive_zero_crossings, zero_crossing_time_tolerance), the others at their
// defaults, validated.
// Errors name the setting: p.error(key, ...), "<p.where()>/rtol: rtol must be ...".
SolverSettings solver_settings_from(const Params& p);

}  // namespace flotilla

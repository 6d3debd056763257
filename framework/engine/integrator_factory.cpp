#include "framework/engine/cvode_integrator.hpp"
#include "framework/engine/integrator.hpp"
#include "framework/engine/rk4_integrator.hpp"

namespace flotilla {

namespace {

// Integrates a diagram without continuous states: only time advances.
class NoStateIntegrator final : public Integrator {
 public:
  void reset(double, std::span<const double>) override {}
  Reached advance(double tout, double, std::span<double>) override { return {tout, false}; }
  void collect(RunStats&) const override {}
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(const SolverSettings& settings, OdeSystem& system,
                                            int size) {
  if (size == 0) return std::make_unique<NoStateIntegrator>();
  if (settings.method == Method::kRk4)
    return std::make_unique<Rk4Integrator>(settings.rk4_step, system, size);
  return std::make_unique<CvodeIntegrator>(settings, system, size);
}

}  // namespace flotilla

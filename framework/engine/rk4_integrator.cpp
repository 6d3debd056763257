#include "framework/engine/rk4_integrator.hpp"

#include <algorithm>
#include <cmath>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"

namespace flotilla {

Rk4Integrator::Rk4Integrator(double step, OdeSystem& system, int size)
    : step_(step),
      system_(system),
      x_(static_cast<std::size_t>(size)),
      k1_(x_.size()),
      k2_(x_.size()),
      k3_(x_.size()),
      k4_(x_.size()),
      tmp_(x_.size()) {}

void Rk4Integrator::reset(double t, std::span<const double> x) {
  t_ = t;
  std::copy(x.begin(), x.end(), x_.begin());
}

void Rk4Integrator::call(double t, const double* x, double* xdot) {
  ++evaluations_;
  if (system_.rhs(t, x, xdot) != 0) {
    FailedStep failed;
    failed.state = x_;
    failed.rhs_not_finite = true;
    throw SolverError("rk4: the right-hand side is not finite at t = " + format_number(t), t,
                      std::move(failed));
  }
}

Integrator::Reached Rk4Integrator::advance(double tout, double /*tstop*/, std::span<double> x) {
  const double span = tout - t_;
  if (span > 0.0) {
    const double ratio = span / step_;
    const double nearest = std::round(ratio);
    const long n = std::max(
        1L, static_cast<long>(std::fabs(ratio - nearest) <= 1e-9 * nearest ? nearest
                                                                           : std::ceil(ratio)));
    const double h = span / static_cast<double>(n);
    const std::size_t m = x_.size();
    const double t0 = t_;
    for (long i = 0; i < n; ++i) {
      const double t = t0 + static_cast<double>(i) * h;
      call(t, x_.data(), k1_.data());
      for (std::size_t j = 0; j < m; ++j) tmp_[j] = x_[j] + 0.5 * h * k1_[j];
      call(t + 0.5 * h, tmp_.data(), k2_.data());
      for (std::size_t j = 0; j < m; ++j) tmp_[j] = x_[j] + 0.5 * h * k2_[j];
      call(t + 0.5 * h, tmp_.data(), k3_.data());
      for (std::size_t j = 0; j < m; ++j) tmp_[j] = x_[j] + h * k3_[j];
      call(t + h, tmp_.data(), k4_.data());
      for (std::size_t j = 0; j < m; ++j)
        x_[j] += h / 6.0 * (k1_[j] + 2.0 * k2_[j] + 2.0 * k3_[j] + k4_[j]);
      ++steps_;
    }
    t_ = tout;
  }
  std::copy(x_.begin(), x_.end(), x.begin());
  return {tout, false};
}

void Rk4Integrator::collect(RunStats& stats) const {
  stats.steps += steps_;
  stats.rhs_evaluations += evaluations_;
}

}  // namespace flotilla

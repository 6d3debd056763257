// The ocean disturbance of docs/scenario.md section 2, assembled as in the vessel diagram
// (BandLimitedWhiteNoise -> GaussMarkov), against its stationary statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/generic/band_limited_white_noise.hpp"
#include "blocks/marine/gauss_markov.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"
#include "models/gauss_markov.hpp"

namespace flotilla::disturbance_statistics_test {
namespace {

TEST(OceanDisturbance, StationaryStatisticsOfB) {
  models::GaussMarkovSpec spec{10.0, Eigen::Vector3d(1.0, 1.0, 0.5), 0.1};
  DiagramBuilder b;
  b.add("noise", std::make_unique<blocks::BandLimitedWhiteNoise>(
                     spec.sigma_w(), SampleTime{spec.sample_period, 0.0}, 1));
  b.add("b", std::make_unique<blocks::GaussMarkov>(spec.time_constant, Eigen::VectorXd::Zero(3)));
  b.connect("noise.y", "b.w");
  System system = std::move(b).build();
  SolverSettings s;
  s.method = Method::kRk4;  // steps of 0.05 land on every hit; the step error is ~1e-9
  s.rk4_step = 0.05;
  s.final_time = 20000.0;  // 2000 correlation times
  s.output_interval = 0.1;
  Simulator sim(system, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(system, {{"b", "b.b"}}), sink);
  ASSERT_EQ(r.status, RunResult::Status::kCompleted) << r.message;

  // Between hits w is constant, so b[k+1] = a b[k] + T (1 - a) w[k] with a = e^{-Ts/T};
  // the stationary variance is sigma_w^2 T^2 (1 - a) / (1 + a) = sigma_b^2 (1 + O((Ts/T)^2)),
  // and the lag-one autocorrelation is a.
  const double a = std::exp(-spec.sample_period / spec.time_constant);
  for (int c = 0; c < 3; ++c) {
    const auto x = sink.column("b[" + std::to_string(c) + "]");
    const std::size_t start = 1000;  // skip 10 time constants of transient from b(0) = 0
    double mean = 0.0;
    for (std::size_t k = start; k < x.size(); ++k) mean += x[k];
    mean /= static_cast<double>(x.size() - start);
    double var = 0.0, lag = 0.0;
    for (std::size_t k = start; k < x.size(); ++k) var += (x[k] - mean) * (x[k] - mean);
    for (std::size_t k = start + 1; k < x.size(); ++k) lag += (x[k] - mean) * (x[k - 1] - mean);
    var /= static_cast<double>(x.size() - start);
    lag /= static_cast<double>(x.size() - start - 1) * var;
    const double sigma_b = spec.sigma_b[c];
    // About 2000 independent stretches: the standard deviation's standard error is
    // about 1.6 %, the mean's about 2.2 % of sigma_b; tolerances are 5 standard errors.
    EXPECT_NEAR(std::sqrt(var), sigma_b, 0.08 * sigma_b) << "component " << c;
    EXPECT_NEAR(mean, 0.0, 0.11 * sigma_b) << "component " << c;
    EXPECT_NEAR(lag, a, 0.005) << "component " << c;
  }
}

}  // namespace
}  // namespace flotilla::disturbance_statistics_test

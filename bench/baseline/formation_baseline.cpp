#include "bench/baseline/formation_baseline.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

#include "framework/engine/random.hpp"
#include "models/gauss_markov.hpp"

namespace flotilla::bench {

namespace {

using Eigen::Vector3d;
using Basis = Eigen::Matrix<double, FormationBaseline::kBasisSize, 1>;
using Weights = Eigen::Matrix<double, FormationBaseline::kBasisSize, 3>;  // W_hat, s x n

// The parameters of diagrams/paper/formation.json and subsystems/vessel.json (docs/scenario.md).
constexpr double kLeaderRadius = 4.0;    // section 4: a circle of radius 4 m
constexpr double kLeaderRate = 0.1;      // at 0.1 rad/s
const Vector3d kK1(2.0, 2.0, 2.0);       // k_i1, (11)
const Vector3d kK2(119.0, 169.0, 13.8);  // k_i2, (17) and (19)
const Vector3d kH1(516.0, 676.0, 55.2);  // h_i1, (19)
constexpr double kGamma = 10000.0;       // Gamma, (20)
constexpr double kLeakage = 0.001;       // k_W, (20)
constexpr double kFilterGamma = 0.02;    // gamma_i1, (12)
constexpr double kBasisWidth = 1.0;      // w of the Gaussians
constexpr double kNoisePeriod = 0.1;     // Ts of the band-limited noise (section 2)
constexpr double kNoiseOffset = 0.0;
constexpr double kDisturbanceTimeConstant = 10.0;  // T of the Gauss-Markov process

// Derived constants, computed as the blocks compute them.
const double kInverseFilterGamma = 1.0 / kFilterGamma;
const double kInverseTimeConstant = 1.0 / kDisturbanceTimeConstant;
const double kInverseWidthSquared = 1.0 / (kBasisWidth * kBasisWidth);
const Vector3d kInjection = kH1 + kK2;  // h_i1 + k_i2 of (19)

// Two event times closer than this are one event: Simulator::run's comparison.
bool same_time(double a, double b) {
  return std::fabs(a - b) <= 1e-12 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

double noise_hit(std::int64_t k) {
  return kNoiseOffset + static_cast<double>(k) * kNoisePeriod;
}

}  // namespace

FormationBaseline::FormationBaseline(const std::string& model_file, std::uint64_t seed)
    : model_(models::load_vessel_model(model_file)) {
  M_inverse_ = Eigen::LLT<Eigen::Matrix3d>(model_.M).solve(Eigen::Matrix3d::Identity());

  // Section 4: the formation offsets P_i and the initial poses eta_i(0) = P_i + delta_i.
  constexpr double pi = std::numbers::pi;
  const std::array<Vector3d, kVessels> P = {
      Vector3d(-1.0, 0.0, 0.0),
      Vector3d(-std::cos(2 * pi / 5), std::sin(2 * pi / 5), 0.0),
      Vector3d(-std::cos(2 * pi / 5), -std::sin(2 * pi / 5), 0.0),
      Vector3d(std::cos(pi / 5), std::sin(pi / 5), 0.0),
      Vector3d(std::cos(pi / 5), -std::sin(pi / 5), 0.0),
  };
  const std::array<Vector3d, kVessels> delta = {Vector3d(-0.6, 0.4, 0.2), Vector3d(0.5, -0.3, -0.2),
                                                Vector3d(0.3, 0.6, 0.1), Vector3d(-0.4, -0.5, -0.3),
                                                Vector3d(0.6, 0.2, 0.25)};
  // Section 3: leader -> 2, 2 -> 1, 2 -> 3, 1 -> 4, 3 -> 5 (0-based: -1 is the leader).
  constexpr std::array<int, kVessels> kSource = {1, -1, 1, 0, 2};
  for (int i = 0; i < kVessels; ++i) {
    Vessel& v = vessels_[i];
    v.neighbor = kSource[i];
    v.a_neighbor = v.neighbor >= 0 ? 1.0 : 0.0;
    v.a0 = v.neighbor >= 0 ? 0.0 : 1.0;
    v.inverse_a_d = 1.0 / (v.a_neighbor + v.a0);  // a_id = d_i + a_i0 = 1
    v.k1_over_a_d = kK1 * v.inverse_a_d;
    v.P = P[i];
    if (v.neighbor >= 0) v.P_neighbor = P[v.neighbor];
    v.eta_initial = P[i] + delta[i];
    v.seed = seed + static_cast<std::uint64_t>(i);  // seed + index - 1
  }

  // Centre k of the basis: the base-3 digits of k over the grid {-1, 0, 1}, u slowest.
  constexpr std::array<double, 3> kGrid = {-1.0, 0.0, 1.0};
  for (int k = 0; k < kBasisSize - 1; ++k)
    centres_[k] = Vector3d(kGrid[k / 9], kGrid[(k / 3) % 3], kGrid[k % 3]);

  models::GaussMarkovSpec disturbance;
  disturbance.time_constant = kDisturbanceTimeConstant;
  disturbance.sample_period = kNoisePeriod;
  sigma_w_ = disturbance.sigma_w();  // sigma_b sqrt(2 / (T Ts))

  for (Vector3d& tau : tau_) tau.setZero();
  scratch_.assign(static_cast<std::size_t>(state_size()), 0.0);
  hold_noise(0);
}

void FormationBaseline::hold_noise(std::uint64_t k) {
  // Section 2: w_k[c] = sigma_w[c] n_k[c], the normals drawn in the order c = 0, 1, 2.
  for (int i = 0; i < kVessels; ++i)
    for (std::uint64_t c = 0; c < 3; ++c)
      noise_[i][static_cast<Eigen::Index>(c)] =
          sigma_w_[static_cast<Eigen::Index>(c)] * normal_at(vessels_[i].seed, 3 * k + c);
}

FormationBaseline::Leader FormationBaseline::leader(double t) const {
  // Section 4: eta_0 = [R sin(w t), R - R cos(w t), w t] and its derivative.
  const double phase = kLeaderRate * t;
  const double s = std::sin(phase);
  const double c = std::cos(phase);
  return {Vector3d(kLeaderRadius * s, kLeaderRadius - kLeaderRadius * c, phase),
          Vector3d(kLeaderRadius * kLeaderRate * c, kLeaderRadius * kLeaderRate * s, kLeaderRate)};
}

FormationBaseline::Pose FormationBaseline::pose(const double* xi) {
  const double psi = xi[kEta + 2];
  const double u = xi[kNu];
  const double v = xi[kNu + 1];
  Pose p;
  p.c = std::cos(psi);
  p.s = std::sin(psi);
  p.earth_velocity = Vector3d(p.c * u - p.s * v, p.s * u + p.c * v, xi[kNu + 2]);  // R(psi) nu
  return p;
}

Vector3d FormationBaseline::virtual_law(int i, const Leader& lead, const double* x,
                                        const std::array<Pose, kVessels>& poses) const {
  const Vessel& v = vessels_[i];
  const Pose& p = poses[i];
  const Eigen::Map<const Vector3d> eta(x + offset(i, kEta));
  // (6), the bracket in the earth-fixed frame, and the feed-forward of (11) likewise.
  Vector3d error = Vector3d::Zero();
  Vector3d feedforward = Vector3d::Zero();
  if (v.a0 != 0.0) {
    error = v.a0 * (eta - v.P - lead.eta0);
    feedforward = v.a0 * lead.eta0_dot;
  }
  if (v.neighbor >= 0) {
    const Eigen::Map<const Vector3d> eta_j(x + offset(v.neighbor, kEta));
    error += v.a_neighbor * (eta - v.P - eta_j + v.P_neighbor);
    feedforward += v.a_neighbor * poses[v.neighbor].earth_velocity;  // a_ij R_j nu_j
  }
  // R_i^T of both: z_i1 of (6) and the body-frame feed-forward.
  const Vector3d z1(p.c * error[0] + p.s * error[1], p.c * error[1] - p.s * error[0], error[2]);
  const Vector3d ff(p.c * feedforward[0] + p.s * feedforward[1],
                    p.c * feedforward[1] - p.s * feedforward[0], feedforward[2]);
  // (11): alpha_i1 = (-k_i1 z_i1 + feed-forward) / a_id
  return v.inverse_a_d * ff - v.k1_over_a_d.cwiseProduct(z1);
}

void FormationBaseline::vessel_rhs(int i, const Leader& lead, const double* x,
                                   const std::array<Pose, kVessels>& poses, double* xdot) {
  const double* xi = x + offset(i, kB);
  double* dxi = xdot + offset(i, kB);
  const Eigen::Map<const Vector3d> b(xi + kB);
  const Eigen::Map<const Vector3d> nu(xi + kNu);
  const Eigen::Map<const Vector3d> nu_r(xi + kNuR);
  const Eigen::Map<const Weights> W(xi + kW);
  const Eigen::Map<const Vector3d> nu_hat(xi + kNuHat);
  const Pose& p = poses[i];

  // (11) and the DSC filter (12): nu_r_dot = (alpha_i1 - nu_r) / gamma_i1.
  const Vector3d nu_r_dot = kInverseFilterGamma * (virtual_law(i, lead, x, poses) - nu_r);
  const Vector3d z2 = nu - nu_r;  // (13)

  // The basis phi(nu) = [1, exp(-||nu - c_k||^2 / w^2)] and the estimate W_hat^T phi.
  Basis phi;
  phi[0] = 1.0;
  for (int k = 0; k < kBasisSize - 1; ++k)
    phi[k + 1] = std::exp(-(nu - centres_[k]).squaredNorm() * kInverseWidthSquared);
  Vector3d estimate;
  estimate.noalias() = W.transpose() * phi;

  // (17): tau_i = -k_i2 z_i2 + M nu_ir_dot + W_hat^T phi.
  Vector3d tau;
  tau.noalias() = model_.M * nu_r_dot;
  tau += estimate - kK2.cwiseProduct(z2);
  tau_[i] = tau;

  // (19): M nu_hat_dot = -W_hat^T phi + tau - (h_i1 + k_i2) nu_tilde, nu_tilde = nu_hat - nu.
  const Vector3d nu_tilde = nu_hat - nu;
  Eigen::Map<Vector3d>(dxi + kNuHat).noalias() =
      M_inverse_ * (tau - estimate - kInjection.cwiseProduct(nu_tilde));

  // (20): W_hat_dot = Gamma (phi nu_tilde^T - k_W W_hat).
  Eigen::Map<Weights> W_dot(dxi + kW);
  W_dot = kGamma * (phi * nu_tilde.transpose() - kLeakage * W);

  // (14): f = C(nu) nu + D(nu) nu - R(psi)^T tau_w, with C and D of (2) written out.
  const double u = nu[0], v = nu[1], r = nu[2];
  const double au = std::abs(u), av = std::abs(v), ar = std::abs(r);
  const double c13 = -model_.m22 * v - model_.m23 * r;
  const double c23 = model_.m11 * u;
  const double d11 = model_.d11.a + model_.d11.b * au + model_.d11.c * u * u;
  const double d22 = model_.d22.a + model_.d22.b * av + model_.d22.c * ar;
  const double d23 = model_.d23.a + model_.d23.b * av + model_.d23.c * ar;
  const double d32 = model_.d32.a + model_.d32.b * av + model_.d32.c * ar;
  const double d33 = model_.d33.a + model_.d33.b * av + model_.d33.c * ar;
  const Vector3d f(d11 * u + c13 * r - (p.c * b[0] + p.s * b[1]),
                   d22 * v + (c23 + d23) * r - (p.c * b[1] - p.s * b[0]),
                   (-c13) * u + (d32 - c23) * v + d33 * r - b[2]);
  // (2): M nu_dot = tau - f.
  Eigen::Map<Vector3d>(dxi + kNu).noalias() = M_inverse_ * (tau - f);
  // (1): eta_dot = R(psi) nu.
  Eigen::Map<Vector3d>(dxi + kEta) = p.earth_velocity;
  Eigen::Map<Vector3d>(dxi + kNuR) = nu_r_dot;
  // Section 2: b_dot = -b / T + w_k.
  Eigen::Map<Vector3d>(dxi + kB) = noise_[i] - kInverseTimeConstant * b;
  // Section 8: the integrands of the truncated L2 norms.
  dxi[kWdotL2] = W_dot.squaredNorm();
  dxi[kNutL2] = nu_tilde.squaredNorm();
  dxi[kZ2L2] = z2.squaredNorm();
  dxi[kTauL2] = tau.squaredNorm();
}

int FormationBaseline::rhs(double t, const double* x, double* xdot) {
  const Leader lead = leader(t);
  // First R(psi_i) and R_i nu_i of every vessel, which its neighbours' feed-forward reads,
  // then each vessel's layers, in one pass over its state.
  std::array<Pose, kVessels> poses;
  for (int i = 0; i < kVessels; ++i) poses[i] = pose(x + offset(i, kB));
  for (int i = 0; i < kVessels; ++i) vessel_rhs(i, lead, x, poses, xdot);
  const int n = state_size();
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(xdot[k])) return 1;
  return 0;
}

std::vector<double> FormationBaseline::initial_state_at(double t0) const {
  std::vector<double> x(static_cast<std::size_t>(state_size()), 0.0);  // b, nu, W_hat, L2: 0
  for (int i = 0; i < kVessels; ++i)
    Eigen::Map<Vector3d>(x.data() + offset(i, kEta)) = vessels_[i].eta_initial;
  std::array<Pose, kVessels> poses;
  for (int i = 0; i < kVessels; ++i) poses[i] = pose(x.data() + offset(i, kB));
  const Leader lead = leader(t0);
  for (int i = 0; i < kVessels; ++i) {
    Eigen::Map<Vector3d>(x.data() + offset(i, kNuR)) = virtual_law(i, lead, x.data(), poses);
    Eigen::Map<Vector3d>(x.data() + offset(i, kNuHat)) =
        Eigen::Map<const Vector3d>(x.data() + offset(i, kNu));
  }
  return x;
}

void FormationBaseline::record(double t, const double* x, BaselineSample& sample) {
  rhs(t, x, scratch_.data());  // sets tau_
  for (int i = 0; i < kVessels; ++i) {
    sample.eta[i] = Eigen::Map<const Vector3d>(x + offset(i, kEta));
    sample.nu[i] = Eigen::Map<const Vector3d>(x + offset(i, kNu));
    sample.tau[i] = tau_[i];
    sample.wdot_l2[i] = std::sqrt(std::max(x[offset(i, kWdotL2)], 0.0));
  }
}

RunStats FormationBaseline::run(const SolverSettings& settings,
                                std::vector<BaselineSample>* samples) {
  // Simulator::run's event loop, for the one rate of the five noise blocks.
  const auto wall_start = std::chrono::steady_clock::now();
  validate(settings);
  RunStats stats;
  const double t0 = settings.start_time;
  const double tf = settings.final_time;
  const double dt = settings.output_interval;

  // The next hit: the first integer k with offset + k * period >= t0 (as Simulator::run).
  auto next_k =
      static_cast<std::int64_t>(std::max(0.0, std::ceil((t0 - kNoiseOffset) / kNoisePeriod)));
  while (next_k > 0 && noise_hit(next_k - 1) >= t0) --next_k;
  while (noise_hit(next_k) < t0 && !same_time(noise_hit(next_k), t0)) ++next_k;
  // The noise blocks' sample counter (BandLimitedWhiteNoise::initial_conditions).
  auto noise_k = static_cast<std::uint64_t>(
      std::max(0.0, std::ceil((t0 - kNoiseOffset) / kNoisePeriod - 1e-9)));
  std::int64_t log_index = 0;
  auto log_time = [&] { return t0 + static_cast<double>(log_index) * dt; };

  if (samples != nullptr)
    samples->reserve(samples->size() + static_cast<std::size_t>((tf - t0) / dt) + 2);
  std::vector<double> x = initial_state_at(t0);
  hold_noise(noise_k);
  std::unique_ptr<Integrator> integrator = make_integrator(settings, *this, state_size());
  double t = t0;

  // What happens at t when it is a noise hit or an output time.
  auto event = [&](bool outputs_ready) {
    const bool hit = same_time(noise_hit(next_k), t);
    if (hit && !outputs_ready) hold_noise(noise_k);  // the noise blocks' outputs at the hit
    if (same_time(log_time(), t)) {
      if (samples != nullptr) {
        samples->emplace_back();
        record(t, x.data(), samples->back());
        samples->back().t = log_time();
      }
      ++log_index;
      ++stats.output_rows;
    }
    if (!hit) return;
    ++stats.discrete_hits;
    ++noise_k;  // the counters' update
    ++next_k;
    integrator->reset(t, x);
    ++stats.reinitializations;
  };

  integrator->reset(t, x);
  event(true);
  while (t < tf && !same_time(t, tf)) {
    const double t_stop = std::min(noise_hit(next_k), tf);
    double t_next = std::min(log_time(), t_stop);
    if (same_time(t_next, t_stop)) t_next = t_stop;
    integrator->advance(t_next, t_stop, x);
    t = t_next;
    event(false);
  }
  integrator->collect(stats);
  stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return stats;
}

}  // namespace flotilla::bench

#pragma once
// The hand-fused baseline of the five-vessel PNDSC formation (issue 6, item 1).
//
// The same system as diagrams/paper/formation.json with its default variants
// (adaptation = pndsc, information = velocity, the neighbours as wired there), written as
// one C++ right-hand side the way an expert would hand-code it: no blocks, no diagram,
// no Context, fixed-size Eigen types, one flat state vector, no allocation and no
// look-up by name in rhs(). It exists to measure the block framework's overhead, so it
// integrates with the framework's own integrator (make_integrator) and mirrors
// Simulator::run's event loop (noise hits, stop times, re-initialisation, output grid).
//
// Equation numbers (n) are the paper's, as docs/scenario.md cites them.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/engine/integrator.hpp"
#include "framework/engine/run_stats.hpp"
#include "framework/engine/solver_settings.hpp"
#include "models/cybership2.hpp"

namespace flotilla::bench {

// One output row of a run: the poses, velocities, control forces and ||W_hat_dot||_L2
// (over [t0, t]) of the five vessels.
struct BaselineSample {
  double t = 0.0;
  std::array<Eigen::Vector3d, 5> eta, nu, tau;
  std::array<double, 5> wdot_l2{};
};

class FormationBaseline final : public OdeSystem {
 public:
  static constexpr int kVessels = 5;
  static constexpr int kBasisSize = 28;  // phi = [1, g_1 .. g_27], centres {-1, 0, 1}^3

  // The state of vessel i (0-based) starts at i * kStatesPerVessel; within it, the
  // diagram's own order (the vessel subsystem's blocks in file order), so that CVODE's
  // norms and dot products sum over the state in the same order as for the diagram.
  enum Field : int {
    kB = 0,        // Gauss-Markov disturbance b = tau_w (section 2), earth-fixed
    kEta = 3,      // pose eta = [x, y, psi], kinematics (1)
    kNu = 6,       // velocity nu = [u, v, r], kinetics (2)
    kNuR = 9,      // DSC filter nu_r (12)
    kW = 12,       // adaptive weights W_hat (20), 28 x 3, column-major
    kNuHat = 96,   // state predictor nu_hat (19)
    kWdotL2 = 99,  // integral of ||W_hat_dot||_F^2 (section 8)
    kNutL2 = 100,  // integral of ||nu_tilde||^2
    kZ2L2 = 101,   // integral of ||z_2||^2
    kTauL2 = 102,  // integral of ||tau||^2
    kStatesPerVessel = 103,
  };
  static constexpr int offset(int vessel, Field field) { return vessel * kStatesPerVessel + field; }

  // The parameters of diagrams/paper/formation.json (docs/scenario.md sections 1 to 5, the
  // paper's values) with noise seed `seed` (vessel i draws from seed + i - 1); the vessel
  // model read from `model_file` (models/cybership2.json), as the diagram's $include does.
  explicit FormationBaseline(const std::string& model_file, std::uint64_t seed = 1);

  int state_size() const { return kVessels * kStatesPerVessel; }

  // x(t0) for t0 = 0, as the diagram's initialisation computes it: eta_i(0) = P_i +
  // delta_i, nu_i(0) = 0, b_i(0) = 0, W_hat_i(0) = 0, the filters at their input
  // (nu_ir(0) = alpha_i1(0), (12)), the predictors at nu (nu_hat_i(0) = nu_i(0), Remark 8),
  // the quadratures at 0.
  std::vector<double> initial_state() const { return initial_state_at(0.0); }
  std::vector<double> initial_state_at(double t0) const;

  // Holds the noise samples w_k of every vessel (what the diagram's noise blocks output
  // on [t_k, t_k+1)). The constructor holds k = 0, the diagram's initialisation at t0 = 0,
  // so that rhs(0, initial_state()) is the diagram's first right-hand side; run() holds
  // the samples its own event loop reaches.
  void hold_noise(std::uint64_t k);

  // The hand-fused right-hand side: every vessel's layers in one pass over the state.
  // Returns 1 when xdot is not finite (CVODE then retries with a smaller step).
  int rhs(double t, const double* x, double* xdot) override;

  // Runs settings.start_time .. settings.final_time with Simulator::run's event loop: the
  // noise hits k * 0.1 s stop the integrator and re-initialise it; the rows t0 + j *
  // output_interval are sampled with the integrator's interpolation. `samples` (if not
  // null) gets one entry per output row. Throws SolverError if the integrator fails.
  RunStats run(const SolverSettings& settings, std::vector<BaselineSample>* samples = nullptr);

 private:
  struct Vessel {
    int neighbor = -1;         // j with a_ij = 1 (0-based), -1 for none
    double a_neighbor = 0.0;   // a_ij
    double a0 = 0.0;           // a_i0, 1 when the vessel receives the leader
    double inverse_a_d = 1.0;  // 1 / a_id, a_id = d_i + a_i0
    Eigen::Vector3d k1_over_a_d = Eigen::Vector3d::Zero();  // k_i1 / a_id, (11)
    Eigen::Vector3d P = Eigen::Vector3d::Zero();            // formation offset P_i
    Eigen::Vector3d P_neighbor = Eigen::Vector3d::Zero();   // P_j
    Eigen::Vector3d eta_initial = Eigen::Vector3d::Zero();
    std::uint64_t seed = 0;  // of its noise generator
  };
  struct Leader {
    Eigen::Vector3d eta0, eta0_dot;
  };
  // What the vessel layers need of every vessel before any is computed: R(psi_i) and
  // R_i nu_i (the kinematics (1), and the neighbours' feed-forward term of (11)).
  struct Pose {
    double c = 1.0;                                            // cos psi_i
    double s = 0.0;                                            // sin psi_i
    Eigen::Vector3d earth_velocity = Eigen::Vector3d::Zero();  // R(psi_i) nu_i
  };

  Leader leader(double t) const;
  static Pose pose(const double* xi);
  Eigen::Vector3d virtual_law(int i, const Leader& leader, const double* x,
                              const std::array<Pose, kVessels>& poses) const;
  void vessel_rhs(int i, const Leader& leader, const double* x,
                  const std::array<Pose, kVessels>& poses, double* xdot);
  void record(double t, const double* x, BaselineSample& sample);

  models::VesselModel model_;
  Eigen::Matrix3d M_inverse_;
  std::array<Vessel, kVessels> vessels_;
  std::array<Eigen::Vector3d, kBasisSize - 1> centres_;
  Eigen::Vector3d sigma_w_;  // standard deviation of each held noise sample (section 2)
  std::array<Eigen::Vector3d, kVessels> noise_;  // the held samples w_k
  std::array<Eigen::Vector3d, kVessels> tau_;    // the last rhs's tau_i, for the samples
  std::vector<double> scratch_;                  // an xdot for record()
};

}  // namespace flotilla::bench

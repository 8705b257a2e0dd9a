#pragma once
// Consensus ADMM over the subsystems' base twists (docs/admm.md, Boyd et al. 2011 in scaled
// form): the consensus variable z_k, the scaled duals y_ik, residuals and the stopping test,
// adaptive rho, and the targets of the interface wrenches F_ik: either the formula (from the free
// twists and mobilities) or, with sharing coupling, the ADMM of the constraint sum_i F_ik = 0
// (Boyd et al. 2011, 7.3) with one multiplier per stage whatever each subsystem's weight rho_F,i,
// or with the scaled dual shared (AdmmConfig::SharingDual; docs/admm.md). Stages: consensus on k
// = 1..N (stage 0 is the measured state), wrenches on k = 0..N-1.

#include <string>
#include <vector>

#include "common/config/scenario.hpp"
#include "common/control/subsystem_io.hpp"
#include "common/rbd/spatial.hpp"

namespace concord::coordinator {

using rbd::Matrix6;
using rbd::Vector6;

using control::SubsystemSolution;

class Admm {
 public:
  /// subsystems: the solvers' names in answer order (their rho_F: config.wrench_weight_of);
  /// stage_dt: the N stage durations.
  Admm(const config::AdmmConfig& config, const std::vector<std::string>& subsystems,
       const std::vector<double>& stage_dt);
  /// Forgets everything (cold start): z, y, F zero, rho back to its configured value.
  void reset();
  /// The coordinator's step after every subsystem answered iteration n: z, y, F, residuals.
  void update(const std::vector<SubsystemSolution>& answers);
  bool converged() const { return converged_; }
  double primal_residual() const { return primal_; }
  double dual_residual() const { return dual_; }
  double rho() const { return rho_; }
  const Vector6& z(int k) const { return z_[k]; }
  /// Moves the consensus twist of stage k (a warm start; the duals stay).
  void shift_z(int k, const Vector6& delta) { z_[k] += delta; }
  const Vector6& y(int i, int k) const { return y_[i][k]; }
  /// The target of subsystem i's interface wrench at stage k (its weight: AdmmConfig).
  const Vector6& wrench(int i, int k) const { return wrench_[i][k]; }
  /// Subsystem i's weight rho_F,i of ||F_ik - target||^2.
  double wrench_weight(int i) const { return wrench_weight_[i]; }
  /// What subsystem i's next solve takes from the coordinator's state: rho, z_k and y_ik for the
  /// N + 1 stages, the wrench targets F_ik for the N stages and their weight rho_F,i (the rest of
  /// `a` is left as it is).
  void inputs(int i, control::AdmmInputs& a) const;
  /// The impulse imbalance sqrt(n) ||mean_i F_ik dt_k|| over the stages (N s; sharing only).
  double wrench_residual() const { return wrench_residual_; }
  int num_subsystems() const { return n_; }
  int num_stages() const { return N_; }

 private:
  config::AdmmConfig config_;
  int n_, N_;
  std::vector<double> dt_;
  Vector6 weight_;
  double rho_;
  std::vector<Vector6> z_;
  std::vector<std::vector<Vector6>> y_, wrench_;
  std::vector<double> wrench_weight_;  ///< rho_F,i
  std::vector<double> share_;          ///< s_i: wrench_weight / rho_F,i (kCommon) or 1 (kScaled)
  /// The multiplier of sum_i F_ik = 0 divided by the scenario's wrench_weight (sharing): one per
  /// stage for all subsystems (kCommon: unequal rho_F,i leave the fixed point the centralized
  /// optimum; kScaled: subsystem i sees rho_F,i u_k).
  std::vector<Vector6> u_;
  bool have_wrenches_ = false;  ///< the subsystems' wrenches are iterates (not cold zeros)
  double primal_ = 0, dual_ = 0, wrench_residual_ = 0;
  bool converged_ = false;
};

}  // namespace concord::coordinator

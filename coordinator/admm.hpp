#pragma once
// Consensus ADMM over the subsystems' base twists (DESIGN.md section 2, Boyd et al. 2011 in scaled
// form): the consensus variable z_k, the scaled duals y_ik, residuals and the stopping test,
// adaptive rho, and the interface wrenches F_ik from the subsystems' free twists and mobilities.
// Stages: consensus on k = 1..N (stage 0 is the measured state), wrenches on k = 0..N-1.

#include <vector>

#include "common/config/scenario.hpp"
#include "common/rbd/spatial.hpp"

namespace concord::coordinator {

using rbd::Matrix6;
using rbd::Vector6;

/// One subsystem's answer to one ADMM iteration.
struct SubsystemAnswer {
  bool usable = false;
  std::vector<Vector6> base_twist;  ///< N + 1, base frame
  std::vector<Vector6> free_twist;  ///< N, the stage k+1 twist without the wrench
  std::vector<Matrix6> mobility;    ///< N, J_F M^-1 J_F^T
};

class Admm {
 public:
  /// stage_dt: the N stage durations.
  Admm(const config::AdmmConfig& config, int num_subsystems, const std::vector<double>& stage_dt);
  /// Forgets everything (cold start): z, y, F zero, rho back to its configured value.
  void reset();
  /// The coordinator's step after every subsystem answered iteration n: z, y, F, residuals.
  void update(const std::vector<SubsystemAnswer>& answers);
  bool converged() const { return converged_; }
  double primal_residual() const { return primal_; }
  double dual_residual() const { return dual_; }
  double rho() const { return rho_; }
  const Vector6& z(int k) const { return z_[k]; }
  const Vector6& y(int i, int k) const { return y_[i][k]; }
  const Vector6& wrench(int i, int k) const { return wrench_[i][k]; }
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
  double primal_ = 0, dual_ = 0;
  bool converged_ = false;
};

}  // namespace concord::coordinator

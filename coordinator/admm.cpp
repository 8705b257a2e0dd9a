#include "coordinator/admm.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

namespace concord::coordinator {

namespace {
/// The change of the interface twist over stage k without the wrench: w_k - J_F v_k. Matching the
/// increments (not the end velocities w_k) keeps each stage's wrench to its own stage: a mismatch
/// already present at v_k is the consensus's business, and correcting it in every later stage's
/// wrench as well overshoots by the number of stages (the iteration then diverges).
Vector6 free_increment(const SubsystemSolution& a, int k) {
  return a.free_twist[k] - a.base_twist[k];
}
}  // namespace

Admm::Admm(const config::AdmmConfig& config, const std::vector<std::string>& subsystems,
           const std::vector<double>& stage_dt)
    : config_(config),
      n_(static_cast<int>(subsystems.size())),
      N_(static_cast<int>(stage_dt.size())),
      dt_(stage_dt) {
  for (int d = 0; d < 6; ++d) weight_[d] = config.twist_weight[d];
  const bool common = config.sharing_dual == config::AdmmConfig::SharingDual::kCommon;
  for (const std::string& name : subsystems) {
    wrench_weight_.push_back(config.wrench_weight_of(name));
    share_.push_back(common ? config.wrench_weight / wrench_weight_.back() : 1.0);
  }
  reset();
}

void Admm::reset() {
  rho_ = config_.rho;
  z_.assign(N_ + 1, Vector6::Zero());
  y_.assign(n_, std::vector<Vector6>(N_ + 1, Vector6::Zero()));
  wrench_.assign(n_, std::vector<Vector6>(N_ + 1, Vector6::Zero()));
  u_.assign(N_ + 1, Vector6::Zero());
  have_wrenches_ = false;
  primal_ = dual_ = wrench_residual_ = 0;
  converged_ = false;
}

void Admm::update(const std::vector<SubsystemSolution>& answers) {
  if (static_cast<int>(answers.size()) != n_)
    throw std::invalid_argument("Admm::update: one answer per subsystem");
  if (n_ == 1) {  // the centralized problem: nothing to agree on, no interface
    for (int k = 0; k <= N_; ++k) z_[k] = answers[0].base_twist[k];
    primal_ = dual_ = 0;
    converged_ = true;
    return;
  }
  const Vector6 sw = weight_.cwiseSqrt();
  double r2 = 0, s2 = 0, u2 = 0, z2 = 0, y2 = 0;
  const double alpha = config_.over_relaxation;
  for (int k = 1; k <= N_; ++k) {
    const Vector6 z_prev = z_[k];
    // Over-relaxed iterates (Boyd 3.4.3; alpha = 1: the answers themselves).
    auto relaxed = [&](int i) -> Vector6 {
      return alpha * answers[i].base_twist[k] + (1 - alpha) * z_prev;
    };
    Vector6 sum = Vector6::Zero();
    for (int i = 0; i < n_; ++i) sum += relaxed(i) + y_[i][k];
    z_[k] = sum / n_;
    for (int i = 0; i < n_; ++i) {
      y_[i][k] += relaxed(i) - z_[k];
      const Vector6 r = answers[i].base_twist[k] - z_[k];
      r2 += sw.cwiseProduct(r).squaredNorm();
      u2 += sw.cwiseProduct(answers[i].base_twist[k]).squaredNorm();
    }
    s2 += sw.cwiseProduct(z_[k] - z_prev).squaredNorm();
    z2 += sw.cwiseProduct(z_[k]).squaredNorm();
  }
  for (int i = 0; i < n_; ++i) {
    for (int k = 1; k <= N_; ++k) y2 += sw.cwiseProduct(rho_ * y_[i][k]).squaredNorm();
  }
  // Sharing: the constraint sum_i F_ik = 0. Boyd's sharing ADMM with copies G_i of F_i (sum G_i =
  // 0) and penalties rho_F,i: its G-step gives every subsystem the same multiplier lambda_k, which
  // grows by sum_i F_ik / sum_j (1 / rho_F,j); subsystem i's target is then F_ik - (that growth +
  // lambda_k) / rho_F,i. Kept as u_k = lambda_k / wrench_weight and the shares s_i =
  // wrench_weight / rho_F,i. With the scaled dual shared instead (kScaled) every s_i is 1. Equal
  // weights (s_i = 1 in both): u_k += mean_i F_ik, target F_ik - mean - u_k.
  double f2 = 0;
  const bool sharing = config_.coupling == config::AdmmConfig::Coupling::kSharing;
  if (sharing && have_wrenches_) {
    double shares = 0;
    for (int i = 0; i < n_; ++i) shares += share_[i];
    for (int k = 0; k < N_; ++k) {
      Vector6 sum = Vector6::Zero();
      for (int i = 0; i < n_; ++i) sum += answers[i].wrench[k];
      const Vector6 step = sum / shares;
      u_[k] += step;
      for (int i = 0; i < n_; ++i)
        wrench_[i][k] = answers[i].wrench[k] - share_[i] * step - share_[i] * u_[k];
      f2 += n_ * (sum / n_ * dt_[k]).squaredNorm();
    }
  }
  wrench_residual_ = std::sqrt(f2);
  primal_ = std::sqrt(r2 + f2);
  dual_ = rho_ * std::sqrt(static_cast<double>(n_) * s2);
  const double p = 6.0 * N_ * n_;
  const double eps_pri = std::sqrt(p) * config_.eps_abs +
                         config_.eps_rel * std::max(std::sqrt(u2), std::sqrt(n_ * z2));
  const double eps_dual = std::sqrt(p) * config_.eps_abs + config_.eps_rel * std::sqrt(y2);
  converged_ = primal_ <= eps_pri && dual_ <= eps_dual;
  if (config_.adaptive_rho) {  // residual balancing; the scaled duals scale with 1/rho
    double factor = 1.0;
    if (primal_ > 10.0 * dual_) factor = 2.0;
    if (dual_ > 10.0 * primal_) factor = 0.5;
    if (factor != 1.0) {
      rho_ *= factor;
      for (auto& yi : y_) {
        for (auto& yk : yi) yk /= factor;
      }
    }
  }
  if (sharing && have_wrenches_) return;
  have_wrenches_ = true;  // from now on the answers carry F as iterates
  // Interface wrenches: the impulses that make every interface velocity the same V, summing to
  // zero.
  for (int k = 0; k < N_; ++k) {
    Matrix6 sum_inv = Matrix6::Zero();
    Vector6 sum_w = Vector6::Zero();
    std::vector<Eigen::LDLT<Matrix6>> inv;
    inv.reserve(n_);
    for (int i = 0; i < n_; ++i) {
      inv.emplace_back(answers[i].mobility[k]);
      const Matrix6 Ai_inv = inv.back().solve(Matrix6::Identity());
      sum_inv += Ai_inv;
      sum_w += Ai_inv * free_increment(answers[i], k);
    }
    const Vector6 V = sum_inv.ldlt().solve(sum_w);
    const double a = config_.wrench_relaxation;
    for (int i = 0; i < n_; ++i) {
      wrench_[i][k] =
          a * inv[i].solve(V - free_increment(answers[i], k)) / dt_[k] + (1 - a) * wrench_[i][k];
    }
  }
}

void Admm::inputs(int i, control::AdmmInputs& a) const {
  const int S = N_ + 1;
  a.rho = rho_;
  a.wrench_weight = wrench_weight_[i];
  a.z.resize(S);
  a.y.resize(S);
  a.wrench.resize(S - 1);
  for (int k = 0; k < S; ++k) {
    a.z[k] = z(k);
    a.y[k] = y(i, k);
    if (k < S - 1) a.wrench[k] = wrench(i, k);
  }
}

}  // namespace concord::coordinator

// The coordinator's ADMM step on synthetic answers: consensus is the mean of twist plus dual, the
// duals accumulate the disagreement, residuals follow Boyd's definitions, adaptive rho rescales the
// scaled duals, the interface wrenches equalize the free increments and cancel, and sharing with
// unequal weights (one multiplier) reaches the joint optimum.
#include <gtest/gtest.h>

#include <random>

#include "coordinator/admm.hpp"

namespace concord::coordinator {
namespace {

SubsystemSolution random_answer(std::mt19937& rng, int N, double mobility_scale) {
  std::uniform_real_distribution<double> u(-1, 1);
  SubsystemSolution a;
  a.usable = true;
  for (int k = 0; k <= N; ++k) a.base_twist.push_back(Vector6::NullaryExpr([&] { return u(rng); }));
  for (int k = 0; k < N; ++k) {
    a.free_twist.push_back(a.base_twist[k] + Vector6::NullaryExpr([&] { return 0.1 * u(rng); }));
    const Matrix6 B = Matrix6::NullaryExpr([&] { return u(rng); });
    a.mobility.push_back(mobility_scale * (B * B.transpose() + Matrix6::Identity()));
  }
  return a;
}

/// n subsystem names ("s0", "s1", ...): their rho_F is the config's wrench_weight unless its
/// subsystem_wrench_weight names them.
std::vector<std::string> subsystems(int n) {
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back("s" + std::to_string(i));
  return names;
}

TEST(AdmmUpdate, OverRelaxationAndTheConsensusShift) {
  // z = mean(alpha x_i + (1 - alpha) z_old + y_i), y_i += alpha x_i + (1 - alpha) z_old - z
  // (Boyd 3.4.3); shift_z moves z and leaves the duals.
  std::mt19937 rng(5);
  const std::vector<double> dt = {0.01, 0.03};
  config::AdmmConfig c;
  c.rho = 1.0;
  c.over_relaxation = 1.6;
  Admm admm(c, subsystems(2), dt);
  const std::vector<SubsystemSolution> first = {random_answer(rng, 2, 1.0),
                                                random_answer(rng, 2, 1.0)};
  admm.update(first);  // z_old = 0, y = 0: z = alpha mean(x)
  const Vector6 mean1 = (first[0].base_twist[1] + first[1].base_twist[1]) / 2;
  EXPECT_LT((admm.z(1) - 1.6 * mean1).norm(), 1e-12);
  const Vector6 delta = Vector6::Constant(0.3);
  admm.shift_z(1, delta);
  EXPECT_LT((admm.z(1) - (1.6 * mean1 + delta)).norm(), 1e-12);
  const Vector6 y0 = admm.y(0, 1), y1 = admm.y(1, 1), z_old = admm.z(1);
  const std::vector<SubsystemSolution> second = {random_answer(rng, 2, 1.0),
                                                 random_answer(rng, 2, 1.0)};
  admm.update(second);
  const Vector6 h0 = 1.6 * second[0].base_twist[1] - 0.6 * z_old;
  const Vector6 h1 = 1.6 * second[1].base_twist[1] - 0.6 * z_old;
  const Vector6 z = (h0 + y0 + h1 + y1) / 2;
  EXPECT_LT((admm.z(1) - z).norm(), 1e-12);
  EXPECT_LT((admm.y(0, 1) - (y0 + h0 - z)).norm(), 1e-12);
}

TEST(AdmmUpdate, ConsensusDualsAndResiduals) {
  std::mt19937 rng(3);
  const std::vector<double> dt = {0.01, 0.01, 0.03};
  config::AdmmConfig c;
  c.rho = 2.0;
  Admm admm(c, subsystems(3), dt);
  std::vector<SubsystemSolution> answers = {random_answer(rng, 3, 1.0), random_answer(rng, 3, 0.5),
                                            random_answer(rng, 3, 2.0)};
  admm.update(answers);
  double r2 = 0;
  for (int k = 1; k <= 3; ++k) {
    const Vector6 mean =
        (answers[0].base_twist[k] + answers[1].base_twist[k] + answers[2].base_twist[k]) / 3;
    EXPECT_LT((admm.z(k) - mean).norm(), 1e-12);  // the duals start at zero
    Vector6 y_sum = Vector6::Zero();
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT((admm.y(i, k) - (answers[i].base_twist[k] - mean)).norm(), 1e-12);
      y_sum += admm.y(i, k);
      r2 += (answers[i].base_twist[k] - mean).squaredNorm();
    }
    EXPECT_LT(y_sum.norm(), 1e-12);  // scaled duals of a consensus sum to zero
  }
  EXPECT_NEAR(admm.primal_residual(), std::sqrt(r2), 1e-12);
  // The dual residual is rho sqrt(n) ||z - z_prev||; z_prev was zero.
  double z2 = 0;
  for (int k = 1; k <= 3; ++k) z2 += admm.z(k).squaredNorm();
  EXPECT_NEAR(admm.dual_residual(), 2.0 * std::sqrt(3.0 * z2), 1e-12);
  EXPECT_FALSE(admm.converged());
  // When every subsystem agrees, the next update leaves z unchanged and the primal residual is
  // zero.
  for (auto& a : answers) a.base_twist = answers[0].base_twist;
  Admm agree(c, subsystems(3), dt);
  agree.update(answers);
  EXPECT_NEAR(agree.primal_residual(), 0.0, 1e-12);
  agree.update(answers);
  EXPECT_NEAR(agree.dual_residual(), 0.0, 1e-12);
  EXPECT_TRUE(agree.converged());
}

TEST(AdmmUpdate, WrenchesEqualizeTheFreeIncrementsAndCancel) {
  std::mt19937 rng(5);
  const std::vector<double> dt = {0.01, 0.03};
  config::AdmmConfig c;
  c.rho = 1.0;
  Admm admm(c, subsystems(3), dt);
  const std::vector<SubsystemSolution> answers = {
      random_answer(rng, 2, 1.0), random_answer(rng, 2, 0.3), random_answer(rng, 2, 3.0)};
  admm.update(answers);
  for (int k = 0; k < 2; ++k) {
    Vector6 sum = Vector6::Zero();
    Vector6 increment0;
    for (int i = 0; i < 3; ++i) {
      sum += admm.wrench(i, k);
      // With its wrench, each subsystem's velocity increment over the stage is the same.
      const Vector6 increment = answers[i].free_twist[k] - answers[i].base_twist[k] +
                                answers[i].mobility[k] * admm.wrench(i, k) * dt[k];
      if (i == 0) increment0 = increment;
      EXPECT_LT((increment - increment0).norm(), 1e-9) << "stage " << k << " subsystem " << i;
    }
    EXPECT_LT(sum.norm(), 1e-9) << "Newton's third law at stage " << k;
  }
}

TEST(AdmmUpdate, AdaptiveRhoRescalesTheScaledDuals) {
  std::mt19937 rng(9);
  const std::vector<double> dt = {0.01};
  config::AdmmConfig c;
  c.rho = 1.0;
  Admm fixed(c, subsystems(2), dt);
  c.adaptive_rho = true;
  Admm adaptive(c, subsystems(2), dt);
  // Opposite twists: z stays 0 (dual residual 0) while the primal residual is large.
  std::vector<SubsystemSolution> answers = {random_answer(rng, 1, 1.0), random_answer(rng, 1, 1.0)};
  answers[1].base_twist[1] = -answers[0].base_twist[1];
  fixed.update(answers);
  adaptive.update(answers);
  EXPECT_GT(adaptive.primal_residual(), 10 * adaptive.dual_residual());
  EXPECT_DOUBLE_EQ(fixed.rho(), 1.0);
  EXPECT_DOUBLE_EQ(adaptive.rho(), 2.0);  // residual balancing doubles rho ...
  for (int i = 0; i < 2; ++i) {           // ... and halves the scaled duals: rho y is unchanged
    EXPECT_LT((adaptive.rho() * adaptive.y(i, 1) - fixed.rho() * fixed.y(i, 1)).norm(), 1e-12);
  }
}

TEST(AdmmUpdate, SharingWithUnequalWeightsReachesTheJointOptimum) {
  // Three subsystems whose wrench is their only choice: subsystem i answers a target t with
  // argmin_F 1/2 (F - a_i)^T H_i (F - a_i) + rho_F,i/2 ||F - t||^2. The joint problem (the sum of
  // the three costs, sum_i F_i = 0) has F_i = a_i - H_i^-1 lambda with lambda = (sum_j H_j^-1)^-1
  // sum_j a_j. With one multiplier for all, the sharing ADMM reaches it whatever the weights; a
  // scaled dual shared by unequal weights would leave H_i (a_i - F_i) = rho_F,i u, not the same
  // for every i.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<double> dt = {0.02, 0.03};
  const int n = 3, N = static_cast<int>(dt.size());
  config::AdmmConfig c;
  c.coupling = config::AdmmConfig::Coupling::kSharing;
  c.wrench_weight = 1.0;
  c.subsystem_wrench_weight = {{"s1", 4.0}, {"s2", 0.2}};
  Admm admm(c, subsystems(n), dt);
  std::vector<Matrix6> H(n);
  std::vector<std::vector<Vector6>> a(n, std::vector<Vector6>(N));
  std::vector<SubsystemSolution> answers;
  for (int i = 0; i < n; ++i) {
    const Matrix6 B = Matrix6::NullaryExpr([&] { return u(rng); });
    H[i] = B * B.transpose() + 0.5 * Matrix6::Identity();
    for (auto& ak : a[i]) ak = Vector6::NullaryExpr([&] { return 10 * u(rng); });
    answers.push_back(random_answer(rng, N, 1.0));
    answers[i].wrench.assign(N, Vector6::Zero());
  }
  EXPECT_DOUBLE_EQ(admm.wrench_weight(1), 4.0);
  for (int iteration = 0; iteration < 300; ++iteration) {
    admm.update(answers);
    for (int i = 0; i < n; ++i) {
      control::AdmmInputs in;
      admm.inputs(i, in);
      const Matrix6 K = H[i] + in.wrench_weight * Matrix6::Identity();
      for (int k = 0; k < N; ++k)
        answers[i].wrench[k] = K.ldlt().solve(H[i] * a[i][k] + in.wrench_weight * in.wrench[k]);
    }
  }
  for (int k = 0; k < N; ++k) {
    Matrix6 sum_inv = Matrix6::Zero();
    Vector6 sum_a = Vector6::Zero();
    for (int i = 0; i < n; ++i) {
      sum_inv += H[i].inverse();
      sum_a += a[i][k];
    }
    const Vector6 lambda = sum_inv.ldlt().solve(sum_a);
    for (int i = 0; i < n; ++i) {
      const Vector6 optimum = a[i][k] - H[i].ldlt().solve(lambda);
      EXPECT_LT((answers[i].wrench[k] - optimum).norm(), 1e-8 * optimum.norm())
          << "stage " << k << " subsystem " << i;
    }
  }
}

}  // namespace
}  // namespace concord::coordinator

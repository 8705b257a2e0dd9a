// Equivalence: on a fixed problem (same initial state and references), ADMM over the front and hind
// halves, one warm-started Ipopt iteration per subsystem and ADMM iteration, reaches the
// centralized optimum at the same barrier parameter (the paper's Fig. 3, left): first-stage torques
// within 1 %, consensus residual below 1e-6 and 100 times below its first value. On two feet the
// same holds for the torques, with a residual that falls far more slowly (the last test).
#include <gtest/gtest.h>

#include <map>

#include <algorithm>

#include "../solver/ocp_fixtures.hpp"
#include "common/rbd/algorithms.hpp"
#include "coordinator/admm.hpp"
#include "solver/solver_core.hpp"

namespace concord {
namespace {

using solver::VectorX;

struct AdmmRun {
  std::vector<double> residual;
  VectorX tau;  // stitched first-stage torques
};

AdmmRun run_admm(const config::Config& cfg, const VectorX& q, const VectorX& v,
                 const std::vector<control::StageReference>& ref, const config::AdmmConfig& ac,
                 int iterations, int nj, const solver::OcpProblem* whole = nullptr,
                 const VectorX* xc = nullptr) {
  std::vector<std::unique_ptr<solver::OcpProblem>> probs;
  std::vector<std::unique_ptr<solver::SubsystemSolver>> solvers;
  for (const char* name : {"front", "hind"}) {
    probs.push_back(std::make_unique<solver::OcpProblem>(cfg, name));
    auto& p = *probs.back();
    VectorX qs, vs;
    p.state_from_robot(q.data(), v.data(), qs, vs);
    p.set_initial_state(qs, vs);
    p.set_reference(ref);
    solvers.push_back(std::make_unique<solver::SubsystemSolver>(p, solver::SolverOptions{}));
    if (xc) solvers.back()->warm_start_from(solver::restrict_from(p, *whole, *xc, {}));
  }
  coordinator::Admm admm(ac, {"front", "hind"}, cfg.ocp.stage_dt);
  AdmmRun run;
  run.tau.setZero(nj);
  std::vector<coordinator::SubsystemSolution> answers(2);
  for (int it = 0; it < iterations; ++it) {
    for (int i = 0; i < 2; ++i) {
      auto& p = *probs[i];
      auto& a = solvers[i]->admm();
      a.rho = admm.rho();
      a.sigma = ac.sigma;
      a.wrench_weight = admm.wrench_weight(i);
      for (int k = 0; k <= p.num_stages(); ++k) {
        a.z[k] = admm.z(k);
        a.y[k] = admm.y(i, k);
        if (k < p.num_stages()) a.wrench[k] = admm.wrench(i, k);
      }
      if (solvers[i]->has_solution()) a.x_prev = solvers[i]->x();
      // Iteration 0 only evaluates the initial guess: the coordinator gets the interface terms
      // (and so a consistent wrench) before anyone takes a step.
      solvers[i]->set_max_iterations(it == 0 ? 0 : 1);
      const auto r = solvers[i]->solve();
      EXPECT_TRUE(r.usable) << r.status_text;
      const VectorX& x = solvers[i]->x();
      p.evaluate(x.data());
      solver::solution_terms(p, x, answers[i]);
      answers[i].usable = true;
      for (std::size_t j = 0; j < p.robot_joint_index().size(); ++j) {
        run.tau[p.robot_joint_index()[j]] = x[p.idx_tau(0) + j];
      }
    }
    admm.update(answers);
    run.residual.push_back(admm.primal_residual());
  }
  return run;
}

/// Sharing ADMM from a cold start (every stage at the measured state, no duals) with the settings
/// of config/controllers/quadruped_distributed.yaml, the halves' rho_F overridden by
/// wrench_weights; prints the residual every iterations / 10.
struct ColdSharing {
  double first_residual, final_residual, torque_error;
};
ColdSharing sharing_from_cold(const config::Config& cfg, const VectorX& q, const VectorX& v,
                              const std::vector<control::StageReference>& ref, int iterations,
                              const VectorX& tau_c,
                              const std::map<std::string, double>& wrench_weights = {}) {
  config::AdmmConfig ac;
  ac.coupling = config::AdmmConfig::Coupling::kSharing;
  ac.rho = 10.0;
  ac.wrench_weight = 1e-3;
  ac.subsystem_wrench_weight = wrench_weights;
  const AdmmRun run = run_admm(cfg, q, v, ref, ac, iterations, static_cast<int>(tau_c.size()));
  // Iteration 0 only evaluates the cold start (both halves at rest: no residual yet).
  const ColdSharing c{run.residual[1], run.residual.back(),
                      (run.tau - tau_c).norm() / tau_c.norm()};
  for (std::size_t i = 1; i < run.residual.size(); i += iterations / 10)
    std::printf("iteration %3zu residual %.3e\n", i, run.residual[i]);
  std::printf("first residual %.3e, final %.3e, torque error %.3e\n", c.first_residual,
              c.final_residual, c.torque_error);
  return c;
}

/// The first-stage torques of the centralized solution at the barrier parameter that one-iteration
/// calls keep (solved to tolerance, then 50 one-iteration calls).
VectorX centralized_torques(const solver::OcpProblem& whole, solver::SubsystemSolver& central) {
  central.set_max_iterations(300);
  EXPECT_TRUE(central.solve().usable);
  central.set_max_iterations(1);
  for (int i = 0; i < 50; ++i) central.solve();
  return central.x().segment(whole.idx_tau(0), whole.model().num_joints());
}

/// The standing problem and its centralized solution at the barrier parameter that one-iteration
/// calls keep (solved to tolerance, then 50 one-iteration calls).
class AdmmEquivalence : public ::testing::Test {
 protected:
  void SetUp() override {
    solver::testing::standing_state(whole, q, v);
    whole.set_initial_state(q, v);
    ref = solver::testing::standing_reference(whole);
    whole.set_reference(ref);
    nj = whole.model().num_joints();
    tau_c = centralized_torques(whole, central);
  }
  const config::Config cfg = solver::testing::aliengo_config();
  solver::OcpProblem whole{cfg, "whole"};
  solver::SubsystemSolver central{whole, solver::SolverOptions{}};
  VectorX q, v, tau_c;
  std::vector<control::StageReference> ref;
  int nj = 0;
};

TEST_F(AdmmEquivalence, TheCentralizedOptimumIsAnAttractingFixedPoint) {
  // Local convergence: each half starts from its part of the centralized solution (at the barrier
  // parameter the one-iteration calls keep), perturbed by its own first Ipopt step; ADMM with one
  // Ipopt iteration per subsystem and iteration must come back to the centralized optimum.
  // (Formula coupling: the wrench pinned to the coordinator's formula.)
  const VectorX xc = central.x();

  config::AdmmConfig ac;
  ac.rho = 1.0;
  const AdmmRun run = run_admm(cfg, q, v, ref, ac, /*iterations=*/40, nj, &whole, &xc);
  const double peak = *std::max_element(run.residual.begin(), run.residual.end());
  const double tau_err = (run.tau - tau_c).norm() / tau_c.norm();
  std::printf("peak residual %.3e, final %.3e, torque error %.3e\n", peak, run.residual.back(),
              tau_err);
  EXPECT_LT(tau_err, 0.01);
  EXPECT_LT(run.residual.back(), 1e-6);
  EXPECT_LT(run.residual.back(), 0.01 * peak);
}

// From a cold start (every stage at the measured state, no duals): with the wrench shared by ADMM
// (F_i variables, sum_i F_i = 0 as a constraint with its own dual) the halves reach the
// centralized optimum. The formula coupling does not (docs/admm.md).
TEST_F(AdmmEquivalence, SharingFromColdReachesTheCentralizedOptimum) {
  const ColdSharing c = sharing_from_cold(cfg, q, v, ref, /*iterations=*/300, tau_c);
  EXPECT_LT(c.torque_error, 0.01);
  EXPECT_LT(c.final_residual, 1e-6);
  EXPECT_LT(c.final_residual, 0.01 * c.first_residual);
}

// With unequal weights (the hind half's rho_F ten times the front's) the fixed point is still the
// centralized optimum: one multiplier of sum_i F_i = 0 for both halves (docs/admm.md).
TEST_F(AdmmEquivalence, SharingWithUnequalWeightsReachesTheCentralizedOptimum) {
  const ColdSharing c =
      sharing_from_cold(cfg, q, v, ref, /*iterations=*/300, tau_c, {{"hind", 3e-3}});
  EXPECT_LT(c.torque_error, 1e-3);
  EXPECT_LT(c.final_residual, 1e-5);
}

// On two feet (the stance of quadruped_two_foot_stand: trunk pitched 40 degrees nose-up, only the
// hind feet down) the front half has no contact at all: its base is held by its interface wrench
// alone. Sharing ADMM from cold still goes to the centralized optimum (the torques within 1 %),
// but slowly: after 400 iterations the residual is about 1e-3, where the four-foot stand above
// reaches 1e-6 in 300. So the split and the coupling are exact without contacts, and what limits
// the distributed two-foot stand in closed loop is the speed of convergence (docs/motions.md).
TEST(AdmmEquivalenceOnTwoFeet, SharingFromColdReachesTheCentralizedOptimum) {
  const config::Config cfg =
      config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo_two_foot.yaml");
  solver::OcpProblem whole{cfg, "whole"};
  // The stance a centralized launched run holds (joints FL, FR, RL, RR: hip, thigh, calf), at rest.
  const double pitch = -0.703;
  VectorX q = whole.model().neutral();
  const Eigen::Quaterniond R(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  q.head<7>() << -0.265, 0, 0.495, R.w(), R.x(), R.y(), R.z();
  q.tail(12) << 0.003, 0.782, -1.598, 0.004, 0.783, -1.601, 0.010, 0.900, -1.486, -0.001, 0.900,
      -1.489;
  const VectorX v = VectorX::Zero(whole.model().nv);
  rbd::Data data(whole.model());
  rbd::forward_kinematics(whole.model(), data, q);
  const auto& feet = cfg.robot.feet;
  std::vector<control::StageReference> ref(whole.num_stages() + 1);
  for (auto& r : ref) {
    r.base_position = q.head<3>();
    r.base_orientation = R;
    for (const auto& foot : feet) {
      Eigen::Matrix3d Rf;
      Eigen::Vector3d pf;
      rbd::frame_placement(whole.model(), data, whole.model().frame_id(foot), Rf, pf);
      r.foot_position.push_back(pf);  // the front feet held where they are, the hind ones down
      r.contact.push_back(foot == "RL_foot" || foot == "RR_foot");
    }
    r.nominal_force = whole.model().total_mass() * 9.81 / 2;
  }
  whole.set_initial_state(q, v);
  whole.set_reference(ref);
  solver::SubsystemSolver central{whole, solver::SolverOptions{}};
  const VectorX tau_c = centralized_torques(whole, central);
  const ColdSharing c = sharing_from_cold(cfg, q, v, ref, /*iterations=*/400, tau_c);
  EXPECT_LT(c.torque_error, 0.01);
  EXPECT_LT(c.final_residual, 1e-3 * c.first_residual);
}

}  // namespace
}  // namespace concord

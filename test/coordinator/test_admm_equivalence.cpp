// Equivalence: on a fixed problem (same initial state and references), ADMM over the front and hind
// halves, one warm-started Ipopt iteration per subsystem and ADMM iteration, reaches the
// centralized optimum at the same barrier parameter (the paper's Fig. 3, left): first-stage torques
// within 1 %, consensus residual below 1e-6 and 100 times below its first value.
#include <gtest/gtest.h>

#include <algorithm>

#include "../solver/ocp_fixtures.hpp"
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
  coordinator::Admm admm(ac, 2, cfg.ocp.stage_dt);
  AdmmRun run;
  run.tau.setZero(nj);
  std::vector<coordinator::SubsystemSolution> answers(2);
  for (int it = 0; it < iterations; ++it) {
    for (int i = 0; i < 2; ++i) {
      auto& p = *probs[i];
      auto& a = solvers[i]->admm();
      a.rho = admm.rho();
      a.sigma = ac.sigma;
      a.wrench_weight = ac.wrench_weight_of(p.subsystem().name);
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

/// The standing problem and its centralized solution at the barrier parameter that one-iteration
/// calls keep (solved to tolerance, then 50 one-iteration calls).
class AdmmEquivalence : public ::testing::Test {
 protected:
  void SetUp() override {
    solver::testing::standing_state(whole, q, v);
    whole.set_initial_state(q, v);
    ref = solver::testing::standing_reference(whole);
    whole.set_reference(ref);
    central.set_max_iterations(300);
    ASSERT_TRUE(central.solve().usable);
    central.set_max_iterations(1);
    for (int i = 0; i < 50; ++i) central.solve();
    nj = whole.model().num_joints();
    tau_c = central.x().segment(whole.idx_tau(0), nj);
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
  // The settings of config/scenarios/quadruped_trot_distributed.yaml.
  config::AdmmConfig ac;
  ac.coupling = config::AdmmConfig::Coupling::kSharing;
  ac.rho = 10.0;
  ac.wrench_weight = 1e-3;
  const AdmmRun run = run_admm(cfg, q, v, ref, ac, /*iterations=*/300, nj);
  // Iteration 0 only evaluates the cold start (both halves at rest: no residual yet).
  const double first = run.residual[1];
  const double tau_err = (run.tau - tau_c).norm() / tau_c.norm();
  for (std::size_t i = 1; i < run.residual.size(); i += 30)
    std::printf("iteration %3zu residual %.3e\n", i, run.residual[i]);
  std::printf("first residual %.3e, final %.3e, torque error %.3e\n", first, run.residual.back(),
              tau_err);
  EXPECT_LT(tau_err, 0.01);
  EXPECT_LT(run.residual.back(), 1e-6);
  EXPECT_LT(run.residual.back(), 0.01 * first);
}

}  // namespace
}  // namespace concord

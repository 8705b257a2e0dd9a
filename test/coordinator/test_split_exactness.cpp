// Exactness of the split (docs/admm.md): with the centralized optimal trajectory as input,
// every subsystem's dynamics residual vanishes when its interface wrench F is computed from that
// trajectory with the coordinator's formula.
#include <gtest/gtest.h>

#include "../solver/ocp_fixtures.hpp"
#include "coordinator/admm.hpp"
#include "solver/solver_core.hpp"

namespace concord {
namespace {

using solver::VectorX;

TEST(SplitExactness, SubsystemDynamicsVanishAtTheCentralizedOptimum) {
  const auto cfg = solver::testing::aliengo_config();
  solver::OcpProblem whole(cfg, "whole");
  VectorX q, v;
  solver::testing::standing_state(whole, q, v);
  v[0] = 0.2;  // moving, with a swing pair, so the wrench is not trivial
  v[6 + 1] = 0.5;
  whole.set_initial_state(q, v);
  const auto ref = solver::testing::standing_reference(whole, {0, 3}, 3, 9);
  whole.set_reference(ref);
  solver::SolverOptions o;
  o.max_iterations = 300;
  solver::SubsystemSolver s(whole, o);
  ASSERT_TRUE(s.solve().usable);
  const VectorX xc = s.x();
  whole.evaluate(xc.data());
  ASSERT_LT(whole.max_dynamics_residual(), 1e-8);

  std::vector<std::unique_ptr<solver::OcpProblem>> subs;
  std::vector<VectorX> xs;
  std::vector<coordinator::SubsystemSolution> answers;
  for (const char* name : {"front", "hind"}) {
    subs.push_back(std::make_unique<solver::OcpProblem>(cfg, name));
    auto& p = *subs.back();
    VectorX qs, vs;
    p.state_from_robot(q.data(), v.data(), qs, vs);
    p.set_initial_state(qs, vs);
    p.set_reference(ref);
    xs.push_back(solver::restrict_from(p, whole, xc, {}));
    p.evaluate(xs.back().data());
    answers.emplace_back();
    solver::solution_terms(p, xs.back(), answers.back());
    answers.back().usable = true;
  }
  config::AdmmConfig ac;
  ac.rho = 1.0;
  coordinator::Admm admm(ac, {"front", "hind"}, cfg.ocp.stage_dt);
  admm.update(answers);
  for (int i = 0; i < 2; ++i) {
    auto& p = *subs[i];
    for (int k = 0; k < p.num_stages(); ++k) xs[i].segment<6>(p.idx_wrench(k)) = admm.wrench(i, k);
    p.evaluate(xs[i].data());
    EXPECT_LT(p.max_dynamics_residual(), 1e-8) << p.subsystem().name;
  }
  // Newton's third law: the two wrenches cancel.
  for (int k = 0; k < whole.num_stages(); ++k)
    EXPECT_LT((admm.wrench(0, k) + admm.wrench(1, k)).norm(), 1e-6);
  EXPECT_LT(admm.primal_residual(), 1e-12);  // the same base twist everywhere
}

}  // namespace
}  // namespace concord

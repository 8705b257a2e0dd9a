// The standing problem: all four feet in stance, the nominal posture at rest, zero velocity
// references. A solve to tolerance satisfies every constraint; warm-started one-iteration calls
// on the same problem converge to that solution.
#include <gtest/gtest.h>

#include <IpReturnCodes.hpp>

#include "ocp_fixtures.hpp"
#include "solver/ipopt_solver.hpp"

namespace concord::solver {
namespace {

using testing::aliengo_config;
using testing::standing_reference;
using testing::standing_state;

struct Violations {
  double dynamics = 0, friction = 0, slip = 0, torque = 0, bounds = 0;
};

Violations violations(OcpProblem& p, const VectorX& x) {
  p.evaluate(x.data());
  const VectorX& g = p.constraints();
  VectorX xl(p.num_variables()), xu(p.num_variables()), gl(p.num_constraints()),
      gu(p.num_constraints());
  p.bounds(xl.data(), xu.data(), gl.data(), gu.data());
  Violations v;
  v.dynamics = p.max_dynamics_residual();
  for (int k = 0; k < p.num_stages(); ++k) {
    for (int i = 0; i < p.num_feet(); ++i) {
      for (int r = p.friction_row(k, i); r < p.friction_row(k, i) + 4; ++r)
        v.friction = std::max(v.friction, g[r] - gu[r]);
      for (int r = p.no_slip_row(k, i); r < p.no_slip_row(k, i) + 3; ++r)
        v.slip = std::max(v.slip, std::max(gl[r] - g[r], g[r] - gu[r]));
    }
    for (int j = 0; j < p.model().num_joints(); ++j) {
      const int i = p.idx_tau(k) + j;
      v.torque = std::max(v.torque, std::max(xl[i] - x[i], x[i] - xu[i]));
    }
  }
  v.bounds = std::max((xl - x).maxCoeff(), (x - xu).maxCoeff());
  return v;
}

class Standing : public ::testing::Test {
 protected:
  void SetUp() override {
    VectorX q, v;
    standing_state(problem, q, v);
    problem.set_initial_state(q, v);
    problem.set_reference(standing_reference(problem));
  }
  config::Config config = aliengo_config();
  OcpProblem problem{config, "whole"};
};

TEST_F(Standing, SolveToToleranceSatisfiesEveryConstraint) {
  SolverOptions o;
  o.max_iterations = 200;
  SubsystemSolver solver(problem, o);
  const SolveResult r = solver.solve();
  ASSERT_EQ(r.status, Ipopt::Solve_Succeeded) << r.status_text;
  const Violations v = violations(problem, solver.x());
  EXPECT_LT(v.dynamics, 1e-6);
  EXPECT_LT(v.friction, 1e-6);
  EXPECT_LT(v.slip, 1e-6);
  EXPECT_LT(v.torque, 1e-6);
  EXPECT_LT(v.bounds, 1e-6);
  // Standing still: the forces carry the weight, the trunk stays at its height.
  double fz = 0;
  for (int i = 0; i < 4; ++i) fz += solver.x()[problem.idx_lambda(0) + 3 * i + 2];
  EXPECT_NEAR(fz, 24.937 * 9.81, 0.05 * 24.937 * 9.81);
  const int N = problem.num_stages();
  EXPECT_NEAR(solver.x()[problem.idx_q(N) + 2], 0.3748, 0.01);
}

TEST_F(Standing, WarmStartedOneIterationCallsConvergeToTheSolution) {
  SolverOptions full;
  full.max_iterations = 200;
  SubsystemSolver reference(problem, full);
  ASSERT_EQ(reference.solve().status, Ipopt::Solve_Succeeded);
  const VectorX x_star = reference.x();

  SubsystemSolver rti(problem, SolverOptions{});  // one iteration per call
  double first_error = 0, error = 0;
  const int nj = problem.model().num_joints();
  const VectorX tau_star = x_star.segment(problem.idx_tau(0), nj);
  for (int call = 0; call < 60; ++call) {
    const SolveResult r = rti.solve();
    ASSERT_TRUE(r.usable) << "call " << call << ": " << r.status_text;
    // One iteration ends in Maximum_Iterations_Exceeded until the start point itself passes tol.
    EXPECT_TRUE(r.status == Ipopt::Maximum_Iterations_Exceeded ||
                r.status == Ipopt::Solve_Succeeded);
    error = (rti.x() - x_star).cwiseAbs().maxCoeff();
    if (call == 0) first_error = error;
  }
  const VectorX tau = rti.x().segment(problem.idx_tau(0), nj);
  // Each call restarts at mu_init = 1e-4, so the chain converges to that barrier problem's
  // solution.
  EXPECT_LT((tau - tau_star).norm(), 0.01 * tau_star.norm());
  EXPECT_LT(error, 0.05 * first_error);
  EXPECT_LT(violations(problem, rti.x()).dynamics, 1e-6);
}

}  // namespace
}  // namespace concord::solver

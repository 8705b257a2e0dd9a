// ocp.swing_clearance (solver/ocp.hpp): a swing foot's height has a lower bound, the floor plus a
// share of its reference's lift, so the MPC cannot plan a swing foot that stays on the floor at
// zero force (which the cost alone allowed, and the plant then dragged: docs/motions.md). A solve
// to tolerance keeps every swing foot above its bound; the row's values are the feet's heights.
#include <gtest/gtest.h>

#include <IpReturnCodes.hpp>
#include <cmath>

#include "ocp_fixtures.hpp"
#include "solver/ipopt_solver.hpp"

namespace concord::solver {
namespace {

using testing::aliengo_config;
using testing::standing_reference;
using testing::standing_state;

/// A trot swing of FL and RR over stages [from, to), a bump of `lift` (m) above the floor.
std::vector<StageReference> trot_swing(const OcpProblem& p, int from, int to, double lift) {
  std::vector<StageReference> ref = standing_reference(p, {0, 3}, from, to);
  for (int k = from; k < to; ++k) {
    const double bump = std::sin(M_PI * (k - from + 0.5) / (to - from));
    for (int f : {0, 3}) ref[k].foot_position[f].z() = p.config().robot.foot_radius + lift * bump;
  }
  return ref;
}

TEST(SwingClearance, ASwingFootStaysAboveItsShareOfTheLift) {
  config::Config c = aliengo_config();
  c.ocp.swing_clearance = 0.5;
  OcpProblem p(c, "whole");
  ASSERT_TRUE(p.has_clearance_rows());
  EXPECT_EQ(p.num_constraints(), aliengo_config().ocp.stage_dt.size() *
                                     (p.num_dynamics_rows() + p.num_integration_rows() + 8 * 4));
  VectorX q, v;
  standing_state(p, q, v);
  p.set_initial_state(q, v);
  const int from = 3, to = 12;
  const double lift = 0.05, radius = c.robot.foot_radius;
  p.set_reference(trot_swing(p, from, to, lift));
  // The bounds, on the end of each stage: in swing the floor plus half the reference's lift
  // there (the last swing stage ends on the floor: inactive), all else inactive.
  for (int k = 0; k < p.num_stages(); ++k) {
    for (int i = 0; i < 4; ++i) {
      const double lifted = p.reference()[k + 1].foot_position[i].z() - radius;
      const bool swing = (i == 0 || i == 3) && k >= from && k < to && lifted > 0;
      EXPECT_NEAR(p.swing_floor(k, i), swing ? radius + 0.5 * lifted : radius - 1.0, 1e-12);
    }
  }
  SolverOptions o;
  o.max_iterations = 300;
  SubsystemSolver solver(p, o);
  const SolveResult r = solver.solve();
  ASSERT_EQ(r.status, Ipopt::Solve_Succeeded) << r.status_text;
  p.evaluate(solver.x().data());
  double lowest_margin = 1e9;
  for (int k = from; k < to; ++k) {
    for (int i : {0, 3}) {
      const double z = p.constraints()[p.clearance_row(k, i)];
      lowest_margin = std::min(lowest_margin, z - p.swing_floor(k, i));
    }
  }
  EXPECT_GT(lowest_margin, -1e-6);
  // Mid-swing the feet are well off the floor (a stance foot stays on it).
  const int mid = (from + to) / 2;
  EXPECT_GT(p.constraints()[p.clearance_row(mid, 0)] - radius, 0.45 * lift);
  EXPECT_NEAR(p.constraints()[p.clearance_row(mid, 1)], radius, 0.005);
}

TEST(SwingClearance, WithoutTheKeyThereAreNoRows) {
  OcpProblem p(aliengo_config(), "whole");
  EXPECT_FALSE(p.has_clearance_rows());
  EXPECT_EQ(p.num_constraints(), aliengo_config().ocp.stage_dt.size() *
                                     (p.num_dynamics_rows() + p.num_integration_rows() + 7 * 4));
}

}  // namespace
}  // namespace concord::solver

// The foot_height constraint (solver/constraint_terms.hpp) with ocp.swing_clearance: a swing foot's
// height has a lower bound, the floor plus a share of its reference's lift, so the MPC cannot plan
// a swing foot that stays on the floor at zero force (which the cost alone allowed, and the plant
// then dragged: docs/motions.md). A solve to tolerance keeps every swing foot above its bound; the
// row's values are the feet's heights. ocp.touchdown_height (the same rows): a foot touching down
// is on the floor at its first stance stage, where without it the MPC planned the contact in the
// air.
#include <gtest/gtest.h>

#include <IpReturnCodes.hpp>
#include <cmath>
#include <memory>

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
  c.ocp.constraints.push_back("foot_height");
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
      EXPECT_NEAR(swing_floor(p, k, i), swing ? radius + 0.5 * lifted : radius - 1.0, 1e-12);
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
      lowest_margin = std::min(lowest_margin, z - swing_floor(p, k, i));
    }
  }
  EXPECT_GT(lowest_margin, -1e-6);
  // Mid-swing the feet are well off the floor (a stance foot stays on it).
  const int mid = (from + to) / 2;
  EXPECT_GT(p.constraints()[p.clearance_row(mid, 0)] - radius, 0.45 * lift);
  EXPECT_NEAR(p.constraints()[p.clearance_row(mid, 1)], radius, 0.005);
}

/// The standing problem with FL held 5 cm up over stages [0, touchdown) (no contact), in stance
/// from `touchdown` on, solved to tolerance and evaluated at the solution. The foot_height rows
/// are listed with or without ocp.touchdown_height (no swing clearance: the floor only).
std::unique_ptr<OcpProblem> solved_touchdown(double touchdown_height, int touchdown) {
  config::Config c = aliengo_config();
  c.ocp.constraints.push_back("foot_height");
  c.ocp.touchdown_height = touchdown_height;
  auto p = std::make_unique<OcpProblem>(c, "whole");
  VectorX q, v;
  standing_state(*p, q, v);
  p->set_initial_state(q, v);
  p->set_reference(standing_reference(*p, {0}, 0, touchdown));
  SolverOptions o;
  o.max_iterations = 300;
  o.extra = {{"acceptable_iter", "0"}};  // to tolerance, not to Ipopt's acceptable level
  SubsystemSolver solver(*p, o);
  const SolveResult r = solver.solve();
  EXPECT_EQ(r.status, Ipopt::Solve_Succeeded)
      << r.status_text << " (touchdown_height " << touchdown_height << ")";
  p->evaluate(solver.x().data());
  return p;
}

TEST(TouchdownHeight, AFootTouchingDownReachesTheFloor) {
  const int touchdown = 8;
  const double radius = aliengo_config().robot.foot_radius;
  const auto p = solved_touchdown(0.01, touchdown);
  // The ceiling: the floor plus 1 cm at the touchdown stage only (stage 0's contact is as
  // measured), 10 m overhead elsewhere.
  for (int k = 0; k < p->num_stages(); ++k) {
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(foot_ceiling(*p, k, i), radius + (k == touchdown && i == 0 ? 0.01 : 10.0), 1e-12)
          << "stage " << k << ", foot " << i;
    }
  }
  const double bounded = p->constraints()[p->clearance_row(touchdown, 0)];
  EXPECT_LE(bounded, radius + 0.01 + 1e-6);
  EXPECT_GE(bounded, radius - 1e-6);
  // Without it the contact starts on the way down, above the floor (1.5 cm here): the plan
  // pushes on air there.
  const auto free = solved_touchdown(0, touchdown);
  EXPECT_GT(free->constraints()[free->clearance_row(touchdown, 0)], radius + 0.012)
      << "planned in the air without the key";
}

TEST(TouchdownHeight, WithoutTheKeyNoCeiling) {
  OcpProblem p(aliengo_config(), "whole");
  EXPECT_GE(foot_ceiling(p, 3, 0), 1e19);
}

TEST(SwingClearance, WithoutFootHeightListedThereAreNoRows) {
  OcpProblem p(aliengo_config(), "whole");
  EXPECT_FALSE(p.has_clearance_rows());
  EXPECT_EQ(p.clearance_row(0, 0), -1);
  EXPECT_EQ(p.num_constraints(), aliengo_config().ocp.stage_dt.size() *
                                     (p.num_dynamics_rows() + p.num_integration_rows() + 7 * 4));
}

// A key that bounds a foot's height with nothing listed to hold the rows is a config error that
// names the key, not a silently ignored setting.
TEST(SwingClearance, TheKeysNeedFootHeightListed) {
  for (const bool clearance : {true, false}) {
    config::Config c = aliengo_config();
    (clearance ? c.ocp.swing_clearance : c.ocp.touchdown_height) = 0.5;
    try {
      OcpProblem p(c, "whole");
      ADD_FAILURE() << "accepted without foot_height";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(
          std::string(e.what()).find(clearance ? "ocp.swing_clearance" : "ocp.touchdown_height"),
          std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("foot_height"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace concord::solver

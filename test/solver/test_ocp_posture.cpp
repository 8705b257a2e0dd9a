// The joint posture's part in the OCP. ocp.posture_follows_stance (solver/ocp.hpp): the
// joint-posture cost's target of a stance leg is the inverse kinematics of its foot under the
// trunk's reference pose, so that a commanded stance (a pitched or lowered trunk, the hind feet
// alone) is not pulled back toward the nominal one. A foot the gait holds up
// (StageReference::held_up) has no swing-foot target: the joint posture alone holds its leg.
#include <gtest/gtest.h>

#include "common/rbd/algorithms.hpp"
#include "ocp_fixtures.hpp"

namespace concord::solver {
namespace {

using testing::aliengo_config;
using testing::standing_reference;
using testing::standing_state;

/// World positions of the problem's feet at q.
std::vector<Vector3> feet_at(const OcpProblem& p, const VectorX& q) {
  rbd::Data data(p.model());
  rbd::forward_kinematics(p.model(), data, q);
  std::vector<Vector3> out;
  for (const auto& name : p.subsystem().feet) {
    rbd::Matrix3 R;
    Vector3 x;
    rbd::frame_placement(p.model(), data, p.model().frame_id(name), R, x);
    out.push_back(x);
  }
  return out;
}

/// The posture cost's target at stage k.
VectorX target(const OcpProblem& p, int k) {
  VectorX t(p.model().num_joints());
  for (int j = 0; j < t.size(); ++j) t[j] = p.posture_target(k, j);
  return t;
}

TEST(PostureFollowsStance, TheStanceLegsReachTheirFeetUnderTheTrunksReference) {
  config::Config c = aliengo_config();
  c.ocp.posture_follows_stance = true;
  OcpProblem p(c, "whole");
  VectorX q, v;
  standing_state(p, q, v);
  const std::vector<Vector3> feet = feet_at(p, q);
  std::vector<StageReference> ref = standing_reference(p);
  for (auto& r : ref) {
    for (int i = 0; i < 4; ++i) r.foot_position[p.robot_foot(i)] = feet[i];
  }
  // The nominal stance: the nominal posture.
  ref[0].base_position = q.head<3>();
  p.set_reference(ref);
  EXPECT_LT((target(p, 0) - p.posture()).cwiseAbs().maxCoeff(), 1e-4);
  // The trunk pitched 15 degrees nose-up and 4 cm lower, the feet where they are: each leg's
  // target puts its foot there again, and differs from the nominal posture.
  const Eigen::Quaterniond pitched(Eigen::AngleAxisd(-15 * M_PI / 180, Vector3::UnitY()));
  ref[0].base_orientation = pitched;
  ref[0].base_position.z() -= 0.04;
  p.set_reference(ref);
  VectorX qt = q;
  qt.head<3>() = ref[0].base_position;
  qt.segment<4>(3) << pitched.w(), pitched.x(), pitched.y(), pitched.z();
  qt.tail(p.model().num_joints()) = target(p, 0);
  const std::vector<Vector3> reached = feet_at(p, qt);
  for (int i = 0; i < 4; ++i) EXPECT_LT((reached[i] - feet[i]).norm(), 1e-4) << i;
  EXPECT_GT((target(p, 0) - p.posture()).cwiseAbs().maxCoeff(), 0.1);
  // A leg swinging at a stage keeps the nominal posture there (FL's joints are the first three).
  for (int k = 3; k < 6; ++k) ref[k].contact[p.robot_foot(0)] = false;
  p.set_reference(ref);
  EXPECT_EQ(target(p, 4).head<3>(), p.posture().head<3>());
  EXPECT_NE(target(p, 2).head<3>(), p.posture().head<3>());
  EXPECT_EQ(target(p, 4).tail<9>(), target(p, 2).tail<9>());
  // Off (the default): always the nominal posture.
  OcpProblem plain(aliengo_config(), "whole");
  plain.set_reference(ref);
  EXPECT_EQ(target(plain, 0), plain.posture());
}

// FL out of contact over the whole horizon with its swing-foot target 0.3 m up: the swing-foot
// term pulls a swinging FL toward it; held up, FL costs it nothing and adds nothing to its
// gradient (the joint posture alone holds the leg), while the other feet's targets still count.
TEST(HeldUp, ALegTheGaitHoldsUpHasNoSwingFootTarget) {
  OcpProblem p(aliengo_config(), "whole");
  VectorX q, v;
  standing_state(p, q, v);
  p.set_initial_state(q, v);
  int swing_term = -1;
  for (int t = 0; t < p.num_cost_terms(); ++t) {
    if (p.cost_term(t).name() == "swing_foot") swing_term = t;
  }
  ASSERT_GE(swing_term, 0);
  p.derivatives_of_term(swing_term);
  VectorX x = VectorX::Zero(p.num_variables());
  for (int k = 0; k <= p.num_stages(); ++k) x.segment(p.idx_q(k), p.model().nq) = q;
  // The swing-foot term's cost and gradient with FL (and, if `rr_swings`, RR) swinging toward a
  // target 0.3 m up, FL held up or not.
  auto swing_foot = [&](bool fl_held_up, bool rr_swings, double& cost, VectorX& gradient) {
    std::vector<StageReference> ref = standing_reference(p, {0}, 0, p.num_stages() + 1);
    for (auto& r : ref) {
      r.foot_position[0].z() = 0.3;
      r.held_up.assign(4, false);
      r.held_up[0] = fl_held_up;
      if (rr_swings) {
        r.contact[3] = false;
        r.foot_position[3].z() = 0.3;
      }
    }
    p.set_reference(ref);
    p.evaluate(x.data());
    cost = p.term_costs()[swing_term];
    gradient = p.gradient();
  };
  double cost = 0;
  VectorX gradient;
  swing_foot(false, false, cost, gradient);
  EXPECT_GT(cost, 0);
  EXPECT_GT(gradient.cwiseAbs().maxCoeff(), 0);
  swing_foot(true, false, cost, gradient);
  EXPECT_EQ(cost, 0);
  EXPECT_EQ(gradient.cwiseAbs().maxCoeff(), 0);
  // Held up is per foot: RR swinging still has its target.
  double rr_cost = 0, both_cost = 0;
  swing_foot(true, true, rr_cost, gradient);
  swing_foot(false, true, both_cost, gradient);
  EXPECT_GT(rr_cost, 0);
  EXPECT_NEAR(both_cost, 2 * rr_cost, 1e-9 * both_cost);  // FL's and RR's targets alike
}

}  // namespace
}  // namespace concord::solver

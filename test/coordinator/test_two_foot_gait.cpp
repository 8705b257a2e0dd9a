// The two-foot gaits (coordinator/gait.hpp): the front feet stay down while the weight shifts,
// then are held up riding with the trunk; the hind feet alternate in two_foot_walk; a switch back
// to four feet brings the front feet down onto the floor before they are in stance again.

#include <gtest/gtest.h>

#include "common/config/config.hpp"
#include "common/rbd/model.hpp"
#include "coordinator/gait.hpp"
#include "test/fixtures/standing_state.hpp"

namespace concord::test {
namespace {

using coordinator::ContactScheduler;
using coordinator::ReferenceGenerator;

const config::Config& quadruped() {
  static const config::Config c = config::load(CONCORD_CONFIG_DIR "/aliengo.yaml");
  return c;
}

TEST(TwoFootGait, FrontFeetUpAfterTheWeightShiftAndTheHindFeetAlternateWalking) {
  config::GaitConfig gait = quadruped().gait;
  gait.type = control::Gait::kTwoFootWalk;
  ContactScheduler s(gait, quadruped().robot.feet);  // FL FR RL RR
  s.start(1.0, coordinator::kWeightShiftTime);
  for (int f = 0; f < 4; ++f) EXPECT_TRUE(s.stance(f, 1.5)) << f;  // shifting the weight
  const double up = 1.0 + coordinator::kWeightShiftTime;
  EXPECT_TRUE(s.off(0, up) && s.off(1, up));
  EXPECT_FALSE(s.off(2, up) || s.off(3, up));
  int rl_only = 0, rr_only = 0, both_up = 0;
  for (double t = up; t < up + 2.0; t += 0.005) {
    EXPECT_FALSE(s.stance(0, t) || s.stance(1, t));
    EXPECT_EQ(s.swing_phase(0, t), 0.0);
    rl_only += s.stance(2, t) && !s.stance(3, t);
    rr_only += s.stance(3, t) && !s.stance(2, t);
    both_up += !s.stance(2, t) && !s.stance(3, t);
  }
  EXPECT_GT(rl_only, 0);
  EXPECT_GT(rr_only, 0);
  EXPECT_EQ(both_up, 0);  // duty 0.65 > 0.5: never both hind feet up
  gait.type = control::Gait::kTwoFootStand;
  ContactScheduler stand(gait, quadruped().robot.feet);
  stand.start(0.0);
  EXPECT_TRUE(stand.off(0, 0.0) && stand.stance(2, 5.0) && stand.stance(3, 5.0));
}

/// The quadruped's reference generator and its standing state.
struct Standing {
  const config::Config& c = quadruped();
  const rbd::Model robot = rbd::build_model(c.robot.urdf);
  ReferenceGenerator g{c, robot};
  const control::RobotState st = [this] {
    config::Scenario sc;
    sc.config = c;
    return standing_state(sc, robot);
  }();
};

TEST(TwoFootGait, ReferencesHoldTheFrontFeetUpAndBringThemDownOnTheWayBack) {
  Standing fixture;
  const rbd::Model& robot = fixture.robot;
  ReferenceGenerator& g = fixture.g;
  const Eigen::VectorXd& q = fixture.st.q;
  const Eigen::VectorXd& v = fixture.st.v;
  g.set_gait(control::Gait::kTwoFootStand, 0.0);
  const double up = coordinator::kWeightShiftTime + 0.1;
  const auto ref = g.make(up, q, v);
  const auto feet = g.foot_positions(q);
  for (const auto& s : ref) {
    EXPECT_FALSE(s.contact[0] || s.contact[1]);
    EXPECT_TRUE(s.contact[2] && s.contact[3]);
    // Held up (no swing-foot target: the joint posture holds the front legs).
    EXPECT_TRUE(s.held_up_at(0) && s.held_up_at(1));
    EXPECT_FALSE(s.held_up_at(2) || s.held_up_at(3));
    EXPECT_NEAR(s.nominal_force, robot.total_mass() * 9.81 / 2, 1e-9);
    // Standing on two feet: the trunk's (x, y) over the hind feet.
    EXPECT_NEAR(s.base_position.x(), 0.5 * (feet[2].x() + feet[3].x()), 1e-9);
  }
  g.set_gait(control::Gait::kStand, 5.0);  // back onto four feet: the front feet come down first
  const auto down = g.make(5.0, q, v);
  EXPECT_FALSE(down.front().contact[0] || down.front().contact[1]);
  EXPECT_TRUE(down.front().contact[2] && down.front().contact[3]);
  // Coming down a front foot has its target again: its foothold on the floor.
  EXPECT_FALSE(down.front().held_up_at(0) || down.front().held_up_at(1));
  const auto later = g.make(5.0 + coordinator::kLandingTime + 0.01, q, v);
  for (int f = 0; f < 4; ++f) EXPECT_TRUE(later.front().contact[static_cast<std::size_t>(f)]) << f;
}

// Coming down from the 40-degree stance of quadruped_two_foot_stand, the trunk (over the hind
// feet) is led forward over the four-foot stance the front feet land into: by the end of the
// landing the hind feet are under their hips.
TEST(TwoFootGait, ComingDownTheTrunkMovesOverTheFourFootStance) {
  const config::Config c = config::load(CONCORD_CONFIG_DIR "/aliengo_two_foot.yaml");
  const rbd::Model robot = rbd::build_model(c.robot.urdf);
  ReferenceGenerator g{c, robot};
  Eigen::VectorXd q = robot.neutral();
  const Eigen::Quaterniond pitched(Eigen::AngleAxisd(-0.703, Eigen::Vector3d::UnitY()));
  q.head<7>() << -0.265, 0, 0.495, pitched.w(), pitched.x(), pitched.y(), pitched.z();
  q.tail(12) << 0.003, 0.782, -1.598, 0.004, 0.783, -1.601, 0.010, 0.900, -1.486, -0.001, 0.900,
      -1.489;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(robot.nv);
  g.set_gait(control::Gait::kTwoFootStand, 0.0);
  g.make(coordinator::kWeightShiftTime + 0.1, q, v);
  g.set_gait(control::Gait::kStand, 5.0);
  const auto down = g.make(5.0, q, v);
  const auto feet = g.foot_positions(q);
  const double hind_x = 0.5 * (feet[2].x() + feet[3].x());
  EXPECT_NEAR(hind_x, q[0], 0.03);  // on two feet the trunk is over the hind feet
  const auto& dt = c.ocp.stage_dt;
  const double hip_x = -robot.bodies[robot.body_of_joint("RL_hip_joint")].parent_p.x();
  double tk = 5.0;
  for (std::size_t k = 0; k < down.size(); ++k) {
    if (tk >= 5.0 + coordinator::kLandingTime) {  // the landing is over: hind feet under the hips
      EXPECT_NEAR(down[k].base_position.x(), hind_x + hip_x, 0.03) << k;
    }
    if (k < dt.size()) tk += dt[k];
  }
  EXPECT_NEAR(down.front().base_position.x(), q[0], 1e-9);
  EXPECT_GT(tk, 5.0 + coordinator::kLandingTime);  // the horizon sees the end of the landing
}

// Far pitched up (80 degrees, nearly upright on the hind feet), a 5-degree sideways tilt of the
// trunk swings its x axis's yaw by about 30 degrees; the heading of the references, taken from the
// axis the commanded pitch turns forward, stays within the tilt.
TEST(TwoFootGait, FarPitchedUpTheHeadingIgnoresASidewaysTilt) {
  Standing fixture;
  ReferenceGenerator& g = fixture.g;
  const double pitch = -1.4;  // nose-up, as the motions command it
  g.set_pose(0.70, 0, pitch);
  g.set_gait(control::Gait::kTwoFootStand, 0.0);
  Eigen::VectorXd q = fixture.st.q;
  const Eigen::Quaterniond tilted = Eigen::AngleAxisd(5 * M_PI / 180, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY());
  q.segment<4>(3) << tilted.w(), tilted.x(), tilted.y(), tilted.z();
  const Eigen::Matrix3d R = tilted.toRotationMatrix();
  EXPECT_GT(std::abs(std::atan2(R(1, 0), R(0, 0))), 0.4);  // the x axis's yaw
  const auto ref = g.make(coordinator::kWeightShiftTime + 0.1, q, fixture.st.v);
  // The reference's heading: the yaw its attitude turns the commanded forward axis to.
  const Eigen::Vector3d forward =
      ref.front().base_orientation *
      (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).inverse() * Eigen::Vector3d::UnitX());
  EXPECT_NEAR(forward.z(), 0, 1e-9);
  EXPECT_LT(std::abs(std::atan2(forward.y(), forward.x())), 5 * M_PI / 180);
  // Level, the heading is the x axis's yaw.
  g.set_pose(0.375, 0, 0);
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  q.segment<4>(3) << turned.w(), turned.x(), turned.y(), turned.z();
  const Eigen::Matrix3d Rr =
      g.make(2.0, q, fixture.st.v).front().base_orientation.toRotationMatrix();
  EXPECT_NEAR(std::atan2(Rr(1, 0), Rr(0, 0)), 0.3, 1e-9);
}

TEST(TwoFootGait, TheWalkLeadsInWithTheFrontFeetUpAndSwaysOverTheStanceFoot) {
  Standing fixture;
  const config::Config& c = fixture.c;
  ReferenceGenerator& g = fixture.g;
  const control::RobotState& st = fixture.st;
  g.set_gait(control::Gait::kTwoFootStand, 0.0);
  const double walk = 3.0, period = 1.0 / c.gait.frequency;
  g.set_gait(control::Gait::kTwoFootWalk, walk);
  // The lead-in: a cycle with both hind feet down and the front feet still up.
  const double first_lift = walk + coordinator::kSwayLeadCycles * period;
  for (double t = walk; t < first_lift; t += 0.01) {
    const auto ref = g.make(t, st.q, st.v);
    EXPECT_FALSE(ref.front().contact[0] || ref.front().contact[1]) << t;
    EXPECT_TRUE(ref.front().contact[2] && ref.front().contact[3]) << t;
  }
  // Walking: in the middle of one hind foot's swing the trunk's reference is toward the other,
  // by the pendulum's amplitude, and its lateral velocity crosses zero there; the sway's rate
  // is the derivative of its position.
  const double half_width = std::abs(g.foot_positions(st.q)[2].y() - st.q[1]);
  const double omega = 2 * M_PI * c.gait.frequency;
  const double amplitude = half_width / (1 + omega * omega * c.gait.base_height / 9.81);
  int checked = 0;
  for (double t = first_lift + period; t < first_lift + 3 * period; t += 0.005) {
    const auto ref = g.make(t, st.q, st.v);
    const auto& s = ref.front();
    for (int foot : {2, 3}) {
      const double phase = g.scheduler().swing_phase(foot, t);
      if (std::abs(phase - 0.5) > 0.01) continue;
      const double toward_other = foot == 2 ? -1.0 : 1.0;  // RL is on the left (+y)
      EXPECT_NEAR(s.base_position.y() - st.q[1], toward_other * amplitude, 2e-3) << t;
      EXPECT_NEAR(s.base_linear_velocity.y(), 0, 0.02) << t;
      ++checked;
    }
    const double h = 1e-4;  // the velocity reference is the position's derivative
    const double y0 = g.make(t, st.q, st.v)[0].base_position.y();
    const double y1 = g.make(t + h, st.q, st.v)[0].base_position.y();
    EXPECT_NEAR(s.base_linear_velocity.y(), (y1 - y0) / h, 0.01) << t;
  }
  EXPECT_GE(checked, 4);
  EXPECT_GT(amplitude, 0.01);
  // In any other gait, no sway: the stand on two feet centres the trunk over them.
  g.set_gait(control::Gait::kTwoFootStand, 10.0);
  EXPECT_NEAR(g.make(10.0, st.q, st.v).front().base_linear_velocity.norm(), 0, 1e-12);
}

TEST(TwoFootGait, ASwitchBetweenFourFootGaitsDoesNotWait) {
  const config::Config& c = quadruped();
  const rbd::Model robot = rbd::build_model(c.robot.urdf);
  ReferenceGenerator g(c, robot);
  g.set_gait(control::Gait::kStand, 0.0);
  // trot offsets: FL 0, RR 0 start in stance, FR and RL at phase 0.5
  g.set_gait(control::Gait::kTrot, 1.0);
  const double t = 1.0 + 0.9 / c.gait.frequency;  // FL's phase 0.9: past the duty, in swing
  EXPECT_FALSE(g.scheduler().stance(0, t));
}

}  // namespace
}  // namespace concord::test

// docs/motions.md's static check of the stance on the hind feet, on the project's URDF: the
// trunk pitched nose-up, the hind feet on the floor, the centre of mass over them, the front legs
// at the nominal posture; the joint torques that hold the robot's weight against gravity. It also
// says why the two-foot walk is hard (docs/motions.md, "On two feet"): on one hind foot alone
// the weight is beyond the thigh and calf motors unless the robot crouches so deep that its
// trunk's rear would be in the floor, or stands nearly upright on nearly straight knees, as the
// walk does.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/rbd/algorithms.hpp"
#include "common/rbd/model.hpp"

namespace concord::rbd {
namespace {

const std::string kAliengo = CONCORD_MODELS_DIR "/aliengo.urdf";
constexpr double kFootRadius = 0.0265;  // m, the foot spheres (models/aliengo_scene.xml)
// Half length and half height of the trunk's collision box (trunk_geom, models/aliengo_scene.xml).
constexpr double kTrunkHalfLength = 0.3235, kTrunkHalfHeight = 0.056;

struct Stance {
  double trunk_height = 0;    ///< m, the trunk origin
  double rear_clearance = 0;  ///< m, the trunk box's lowest corner above the floor
  VectorX two_feet;           ///< joint torques (N m), m g / 2 under each hind foot
  VectorX one_foot;           ///< m g under RL alone
  VectorX effort;             ///< the joints' limits
  double imbalance = 0;       ///< N m, the base's pitching moment left with m g / 2 under each foot
  std::vector<std::string> joints;
};

/// The stance with the trunk pitched `pitch_deg` nose-up and both hind legs at (thigh, calf).
Stance stance(double pitch_deg, double thigh, double calf) {
  const Model m = build_model(kAliengo, {{}, 1.0, {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}});
  Data d(m);
  Stance s;
  s.joints = m.joint_names();
  VectorX q = m.neutral();
  s.effort.resize(m.num_joints());
  for (int j = 0; j < m.num_joints(); ++j) {
    const std::string& n = s.joints[j];
    const bool hind = n[0] == 'R';
    if (n.find("thigh") != std::string::npos) q[7 + j] = hind ? thigh : 0.8;
    if (n.find("calf") != std::string::npos) q[7 + j] = hind ? calf : -1.6;
    s.effort[j] = m.bodies[j + 1].effort;
  }
  const double pitch = pitch_deg * M_PI / 180;
  const Eigen::Quaterniond r(Eigen::AngleAxisd(-pitch, Vector3::UnitY()));
  q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  const int rl = m.frame_id("RL_foot"), rr = m.frame_id("RR_foot");
  auto foot = [&](int frame) {
    forward_kinematics(m, d, q);
    Matrix3 R;
    Vector3 p;
    frame_placement(m, d, frame, R, p);
    return p;
  };
  q[2] -= foot(rl).z() - kFootRadius;  // the feet's spheres on the floor
  const double mg = m.total_mass() * 9.81;
  const VectorX zero = VectorX::Zero(m.nv);
  const std::vector<PointForce> two = {{rl, Vector3(0, 0, mg / 2)}, {rr, Vector3(0, 0, mg / 2)}};
  // Balanced: the centre of mass over the feet, within a few millimetres (the base's pitching
  // moment, m g times that offset, under 1.5 N m; it does not depend on where the robot stands).
  s.imbalance = rnea(m, d, q, zero, zero, two)[4];
  s.two_feet = rnea(m, d, q, zero, zero, two).tail(m.num_joints());
  s.one_foot = rnea(m, d, q, zero, zero, {{rl, Vector3(0, 0, mg)}}).tail(m.num_joints());
  s.trunk_height = q[2];
  s.rear_clearance = q[2] - kTrunkHalfLength * std::sin(pitch) - kTrunkHalfHeight * std::cos(pitch);
  return s;
}

/// |torque| / limit of joint `name` in tau.
double share(const Stance& s, const VectorX& tau, const std::string& name) {
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    if (s.joints[j] == name) return std::abs(tau[j]) / s.effort[j];
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

TEST(TwoFootStance, TheStaticCheckOfTheTwoFootStance) {
  // 45 degrees, hind thigh 0.90, calf -1.08: thigh 21.4 N m (61 % of 35.3), calf 24.8 (56 %).
  const Stance a = stance(45, 0.90, -1.08);
  EXPECT_LT(std::abs(a.imbalance), 1.5);
  EXPECT_NEAR(share(a, a.two_feet, "RL_thigh_joint") * 35.3, 21.4, 0.2);
  EXPECT_NEAR(share(a, a.two_feet, "RL_calf_joint") * 44.4, 24.8, 0.2);
  EXPECT_NEAR(share(a, a.two_feet, "RR_thigh_joint"), 0.61, 0.01);  // symmetric
  // 60 degrees in a deep crouch (thigh 0.95, calf -2.62): 43 % and 28 %.
  const Stance b = stance(60, 0.95, -2.62);
  EXPECT_LT(std::abs(b.imbalance), 1.5);
  EXPECT_NEAR(share(b, b.two_feet, "RL_thigh_joint"), 0.43, 0.01);
  EXPECT_NEAR(share(b, b.two_feet, "RL_calf_joint"), 0.28, 0.01);
}

TEST(TwoFootStance, OnOneHindFootTheWeightIsBeyondTheMotorsUnlessTheTrunkIsInTheFloor) {
  // A step puts the whole weight on one hind foot. In the 45-degree stance above, and in the
  // one the two-foot motions reach (40 degrees, thigh 0.87, calf -1.46, trunk at 0.50 m), that
  // is more than the thigh and calf motors give: the MPC, which knows the limits, keeps both
  // feet down.
  for (const Stance& s : {stance(45, 0.90, -1.08), stance(40, 0.87, -1.46)}) {
    EXPECT_GT(share(s, s.one_foot, "RL_thigh_joint"), 1.0);
    EXPECT_GT(share(s, s.one_foot, "RL_calf_joint"), 1.0);
    EXPECT_GT(s.rear_clearance, 0.2);
    EXPECT_LT(std::abs(s.imbalance), 1.5);
  }
  // The deep crouch holds it (thigh 88 %, calf 56 %), with the trunk's rear 5 cm below the
  // floor: a crouch the plant does not allow.
  const Stance c = stance(60, 0.95, -2.62);
  EXPECT_NEAR(share(c, c.one_foot, "RL_thigh_joint"), 0.88, 0.01);
  EXPECT_NEAR(share(c, c.one_foot, "RL_calf_joint"), 0.56, 0.01);
  EXPECT_LT(c.rear_clearance, -0.04);
  EXPECT_NEAR(c.trunk_height, 0.256, 0.002);
}

TEST(TwoFootStance, InTheWalksUprightStanceOneHindFootCarriesTheRobot) {
  // The stance quadruped_two_foot_walk walks in (75 degrees, the hind knees nearly straight, the
  // trunk about 0.70 m up): on one foot the thigh needs half its limit and the calf 78 %, with the
  // trunk's rear well clear of the floor (docs/motions.md, "On two feet").
  const Stance s = stance(75, 1.60, -0.90);
  EXPECT_LT(std::abs(s.imbalance), 1.5);
  EXPECT_NEAR(share(s, s.one_foot, "RL_thigh_joint"), 0.50, 0.01);
  EXPECT_NEAR(share(s, s.one_foot, "RL_calf_joint"), 0.78, 0.01);
  EXPECT_LT(share(s, s.one_foot, "RL_hip_joint"), 0.2);
  EXPECT_NEAR(s.trunk_height, 0.704, 0.002);
  EXPECT_GT(s.rear_clearance, 0.3);
}

}  // namespace
}  // namespace concord::rbd

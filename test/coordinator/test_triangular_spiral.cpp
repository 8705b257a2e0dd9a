// The end-effector triangular spiral of docs/motions.md (common/control/triangular_spiral.hpp):
// the triangle's vertices and mid-edges, arc-length uniformity, the radius's growth and p(tau);
// and the coordinator's references that follow it (coordinator/gait.hpp): the approach from the
// default target, the anchor at the trunk's position at t_s, the world frame, the way back, a
// second spiral re-anchored, and the circle and the plain target untouched (trunk frame).
#include <gtest/gtest.h>

#include <cmath>

#include "common/config/scenario.hpp"
#include "common/control/triangular_spiral.hpp"
#include "common/rbd/model.hpp"
#include "coordinator/gait.hpp"

namespace concord {
namespace {

namespace spiral = control::triangular_spiral;
using Eigen::Vector2d;
using Eigen::Vector3d;

const double kHalfRoot3 = std::sqrt(3.0) / 2;

TEST(TriangularSpiral, VerticesInOrderAndMidEdges) {
  EXPECT_LT((spiral::triangle_point(0.0) - Vector2d(0, 1)).norm(), 1e-15);
  EXPECT_LT((spiral::triangle_point(1.0 / 3) - Vector2d(kHalfRoot3, -0.5)).norm(), 1e-15);
  EXPECT_LT((spiral::triangle_point(2.0 / 3) - Vector2d(-kHalfRoot3, -0.5)).norm(), 1e-15);
  EXPECT_LT((spiral::triangle_point(1.0) - Vector2d(0, 1)).norm(), 1e-15);  // closed, f mod 1
  // Mid-edges: the midpoints of the three sides, at distance 1/2 (the inradius) from the centre.
  EXPECT_LT((spiral::triangle_point(1.0 / 6) - Vector2d(kHalfRoot3 / 2, 0.25)).norm(), 1e-15);
  EXPECT_LT((spiral::triangle_point(0.5) - Vector2d(0, -0.5)).norm(), 1e-15);
  EXPECT_LT((spiral::triangle_point(5.0 / 6) - Vector2d(-kHalfRoot3 / 2, 0.25)).norm(), 1e-15);
  // The given vertices (0.866 to three places) have unit circumradius.
  for (double f : {0.0, 1.0 / 3, 2.0 / 3}) EXPECT_NEAR(spiral::triangle_point(f).norm(), 1, 1e-15);
}

TEST(TriangularSpiral, ArcLengthIsUniform) {
  // Equal steps of f are equal steps along the boundary (perimeter 3 sqrt(3)), corners aside.
  const int n = 600;  // 200 per edge, so no step straddles a corner
  const double step = 3 * std::sqrt(3.0) / n;
  double length = 0;
  for (int i = 0; i < n; ++i) {
    const double d =
        (spiral::triangle_point((i + 1.0) / n) - spiral::triangle_point(1.0 * i / n)).norm();
    EXPECT_NEAR(d, step, 1e-12) << i;
    length += d;
  }
  EXPECT_NEAR(length, 3 * std::sqrt(3.0), 1e-12);
}

TEST(TriangularSpiral, RadiusGrowsAndThePathIsInTheWorldYZPlane) {
  EXPECT_DOUBLE_EQ(spiral::radius(0), 0.04);
  EXPECT_DOUBLE_EQ(spiral::radius(6), 0.08);
  EXPECT_DOUBLE_EQ(spiral::radius(12), 0.12);
  EXPECT_DOUBLE_EQ(spiral::radius(13), 0.12);  // clamped
  const Vector3d trunk(0.3, -0.2, 0.37);
  const Vector3d c = spiral::centre(trunk);
  EXPECT_LT((c - Vector3d(0.75, -0.2, 0.67)).norm(), 1e-15);
  // p(0) = c + 0.04 (0, 0, 1); a lap later the same vertex at a larger radius; the second vertex
  // a third of a lap in.
  EXPECT_LT((spiral::position(c, 0) - (c + Vector3d(0, 0, 0.04))).norm(), 1e-15);
  EXPECT_LT((spiral::position(c, 4) - (c + spiral::radius(4) * Vector3d(0, 0, 1))).norm(), 1e-15);
  EXPECT_LT((spiral::position(c, 12) - (c + Vector3d(0, 0, 0.12))).norm(), 1e-15);
  const double t1 = 4.0 / 3;
  EXPECT_LT(
      (spiral::position(c, t1) - (c + spiral::radius(t1) * Vector3d(0, kHalfRoot3, -0.5))).norm(),
      1e-15);
  for (double tau = 0; tau <= 12; tau += 0.01) {
    const Vector3d p = spiral::position(c, tau);
    EXPECT_EQ(p.x(), c.x()) << tau;  // the world's y-z plane through c
    // Between the triangle's inradius and circumradius at r(tau).
    const double d = (p - c).norm(), r = spiral::radius(tau);
    EXPECT_GE(d, 0.5 * r - 1e-15) << tau;
    EXPECT_LE(d, r + 1e-15) << tau;
  }
}

// The arm robot standing at (0.1, 0.05, 0.37), yawed by 0.3 rad (the spiral's centre offset is in
// world axes, the default target in the trunk's).
struct Generator : ::testing::Test {
  config::Scenario sc = config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                              "/scenarios/arm_triangular_spiral_distributed.yaml");
  rbd::Model robot = rbd::build_model(sc.config.robot.urdf, {{}, 1.0, sc.config.robot.feet});
  coordinator::ReferenceGenerator gen{sc.config, robot};
  rbd::VectorX q, v;
  Eigen::Quaterniond yaw{Eigen::AngleAxisd(0.3, Vector3d::UnitZ())};

  void SetUp() override {
    q = robot.neutral();
    q.head<3>() = Vector3d(0.1, 0.05, 0.37);
    q[3] = yaw.w();
    q[4] = yaw.x();
    q[5] = yaw.y();
    q[6] = yaw.z();
    v = rbd::VectorX::Zero(robot.nv);
  }
  Vector3d default_in_world() const {
    const auto& d = sc.config.robot.end_effector_target;
    return q.head<3>() + yaw * Vector3d(d[0], d[1], d[2]);
  }
  control::MotionCommand spiral_command() const {
    control::MotionCommand c;
    c.end_effector_trajectory = control::EndEffectorTrajectory::kTriangularSpiral;
    return c;
  }
};

TEST_F(Generator, ApproachAnchorSpiralAndWayBack) {
  const double t0 = 1.0, ts = t0 + spiral::kApproach;
  gen.set_end_effector(spiral_command(), t0);
  // At the command: stage 0 at the default target, now in the world frame.
  auto ref = gen.make(t0, q, v);
  EXPECT_EQ(ref[0].end_effector_frame, control::EndEffectorFrame::kWorld);
  EXPECT_LT((ref[0].end_effector_position - default_in_world()).norm(), 1e-12);
  // Halfway through the approach, the trunk moved: the approach starts where it started.
  const Vector3d start_trunk = q.head<3>();
  q[0] += 0.01;
  ref = gen.make(t0 + 0.5, q, v);
  const Vector3d from = start_trunk + yaw * Vector3d(0.45, 0, 0.30);
  const Vector3d p0_now = spiral::position(spiral::centre(q.head<3>()), 0);
  EXPECT_LT((ref[0].end_effector_position - 0.5 * (from + p0_now)).norm(), 1e-12);
  // The stages beyond t_s already follow the spiral (centred on the trunk as it is now).
  ref = gen.make(t0 + 0.8, q, v);
  double tk = t0 + 0.8;
  for (std::size_t k = 0; k + 1 < ref.size(); ++k) tk += sc.config.ocp.stage_dt[k];
  ASSERT_GT(tk, ts);
  EXPECT_LT(
      (ref.back().end_effector_position - spiral::position(spiral::centre(q.head<3>()), tk - ts))
          .norm(),
      1e-12);
  // At t_s (a tick's time rounded a little below it): anchored at the trunk's position then.
  q[1] += 0.02;
  const Vector3d anchor = q.head<3>();
  ref = gen.make(ts - 1e-12, q, v);
  EXPECT_LT((ref[0].end_effector_position - spiral::position(spiral::centre(anchor), 0)).norm(),
            1e-9);
  // Later the trunk moves; the spiral stays where it was anchored, in the world, and the base
  // position reference holds the trunk where it was at the command (no velocity commanded).
  q[0] += 0.05;
  for (double tau : {0.7, 4.0, 8.3, 11.99}) {
    ref = gen.make(ts + tau, q, v);
    for (const auto& s : ref) EXPECT_EQ(s.base_position.head<2>(), start_trunk.head<2>()) << tau;
    EXPECT_EQ(ref[0].end_effector_frame, control::EndEffectorFrame::kWorld) << tau;
    EXPECT_LT((ref[0].end_effector_position - spiral::position(spiral::centre(anchor), tau)).norm(),
              1e-12)
        << tau;
  }
  // Half way back: between p(12) and the default target where the trunk is now.
  ref = gen.make(ts + spiral::kDuration + 0.5 * spiral::kReturn, q, v);
  EXPECT_EQ(ref[0].end_effector_frame, control::EndEffectorFrame::kWorld);
  EXPECT_LT((ref[0].end_effector_position -
             0.5 * (spiral::position(spiral::centre(anchor), 12) + default_in_world()))
                .norm(),
            1e-12);
  // Back: the default target in the trunk frame again.
  ref = gen.make(ts + spiral::kDuration + spiral::kReturn + 0.01, q, v);
  EXPECT_EQ(ref[0].end_effector_frame, control::EndEffectorFrame::kTrunk);
  EXPECT_LT((ref[0].end_effector_position - Vector3d(0.45, 0, 0.30)).norm(), 1e-15);
  EXPECT_EQ(ref[0].base_position.head<2>(), q.head<2>());  // the measured trunk again
}

TEST_F(Generator, ASecondSpiralIsAnchoredAtItsOwnStart) {
  gen.set_end_effector(spiral_command(), 1.0);
  gen.make(1.0, q, v);
  gen.make(2.0, q, v);  // anchored here
  control::MotionCommand hold;
  gen.set_end_effector(hold, 15.0);
  auto ref = gen.make(15.0, q, v);
  EXPECT_EQ(ref[0].end_effector_frame, control::EndEffectorFrame::kTrunk);
  gen.set_end_effector(spiral_command(), 15.5);
  gen.set_end_effector(spiral_command(), 15.6);  // the same request: it goes on
  gen.make(15.5, q, v);
  q.head<3>() += Vector3d(0.2, -0.1, 0.01);
  const Vector3d anchor = q.head<3>();
  gen.make(16.5, q, v);
  q[0] += 0.1;
  ref = gen.make(18.5, q, v);
  EXPECT_LT((ref[0].end_effector_position - spiral::position(spiral::centre(anchor), 2.0)).norm(),
            1e-12);
}

TEST_F(Generator, TheCircleAndTheTargetStayInTheTrunkFrame) {
  control::MotionCommand circle;
  circle.end_effector = {0.45, 0, 0.30};
  circle.end_effector_trajectory = control::EndEffectorTrajectory::kCircle;
  circle.end_effector_radius = 0.1;
  circle.end_effector_frequency = 0.25;
  gen.set_end_effector(circle, 1.0);
  const auto ref = gen.make(3.0, q, v);  // 2 s in: half a turn, the radius grown
  for (const auto& s : ref) EXPECT_EQ(s.end_effector_frame, control::EndEffectorFrame::kTrunk);
  EXPECT_LT((ref[0].end_effector_position - Vector3d(0.45, 0, 0.30 - 0.1)).norm(), 1e-12);
  gen.set_end_effector(control::MotionCommand{}, 4.0);
  for (const auto& s : gen.make(4.0, q, v)) {
    EXPECT_EQ(s.end_effector_frame, control::EndEffectorFrame::kTrunk);
    EXPECT_LT((s.end_effector_position - Vector3d(0.45, 0, 0.30)).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace concord

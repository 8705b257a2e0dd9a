// The coordinator and the solvers of a distributed scenario in one process (the processes' rules
// over direct calls), on the MuJoCo plant: ADMM in closed loop without processes.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/config/scenario.hpp"
#include "common/rbd/algorithms.hpp"
#include "in_process/closed_loop.hpp"

namespace concord {
namespace {

config::Scenario scenario(const std::string& name) {
  return config::load_scenario(std::string(CONCORD_CONFIG_DIR) + "/scenarios/" + name + ".yaml");
}

TEST(InProcessAdmm, DistributedScenarioTrots) {
  // The distributed quadruped (front and hind solvers, one ADMM iteration per tick): stand 1 s,
  // trot 5 s at 0.3 m/s without falling, at the commanded speed and height.
  const config::Scenario sc = scenario("quadruped_trot_distributed");
  in_process::InProcessController controller(sc);
  simulator::MujocoPlant plant(sc.config.robot.mjcf, controller.coordinator().robot().joint_names(),
                               sc.config.robot.feet);
  in_process::LoopSettings loop;
  loop.duration = 6.0;
  loop.window = 5.0;
  // Forward progress in the first second of trotting: the consensus follows the new command at
  // once (admm.shift_consensus_with_reference); without it this was 0.09 m/s, the centralized MPC
  // 0.15 m/s (docs/admm.md).
  double x_start = 0, x_end = 0;
  const in_process::LoopResult r = in_process::run_closed_loop(
      controller, plant, loop, [&](const control::RobotState& s, const control::TickRecord&) {
        const double t = s.time;
        if (t <= sc.stand) x_start = s.q[0];
        if (t <= sc.stand + 1.0) x_end = s.q[0];
      });
  ASSERT_FALSE(r.non_finite);
  ASSERT_FALSE(r.fell) << "fell at t = " << r.fall_time;
  EXPECT_EQ(r.fallbacks, 0);
  const double first_second = x_end - x_start;
  std::printf("mean speed %.3f m/s, mean height %.3f m, first second of trotting %.3f m/s\n",
              r.mean_speed, r.mean_height, first_second);
  EXPECT_NEAR(r.mean_speed, sc.speed, 0.1);
  EXPECT_GT(first_second, 0.12);
  EXPECT_NEAR(r.mean_height, sc.config.gait.base_height, 0.03);
  EXPECT_EQ(controller.runner().record().subsystems.size(), 2u);
}

class ArmScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ArmScenario, TrotsHoldingTheEndEffector) {
  // The quadruped with the Z1 arm, centralized (one solver) and distributed (front, hind, arm):
  // trot 5 s at 0.3 m/s, never fall, and the end effector within 2 cm of its target in the trunk
  // frame (median over the run).
  const config::Scenario sc = scenario(GetParam());
  in_process::InProcessController controller(sc);
  const rbd::Model& robot = controller.coordinator().robot();
  simulator::MujocoPlant plant(sc.config.robot.mjcf, robot.joint_names(), sc.config.robot.feet);
  rbd::Data data(robot);
  const int ee = robot.frame_id(sc.config.robot.end_effector_frame);
  const rbd::Vector3 target(sc.config.robot.end_effector_target.data());
  std::vector<double> ee_error;
  in_process::LoopSettings loop;
  loop.duration = 6.0;
  loop.window = 5.0;
  const in_process::LoopResult r = in_process::run_closed_loop(
      controller, plant, loop, [&](const control::RobotState& s, const control::TickRecord&) {
        rbd::VectorX q = s.q;
        q.segment<4>(3).normalize();
        rbd::forward_kinematics(robot, data, q);
        ee_error.push_back((rbd::frame_position_in_base(robot, data, ee) - target).norm());
      });
  ASSERT_FALSE(r.non_finite);
  ASSERT_FALSE(r.fell) << "fell at t = " << r.fall_time;
  EXPECT_NEAR(r.mean_speed, sc.speed, 0.1);
  std::nth_element(ee_error.begin(), ee_error.begin() + ee_error.size() / 2, ee_error.end());
  const double median = ee_error[ee_error.size() / 2];
  std::printf("end-effector error median %.4f m, mean speed %.3f m/s\n", median, r.mean_speed);
  EXPECT_LT(median, 0.02);
  EXPECT_EQ(r.fallbacks, 0);
}

INSTANTIATE_TEST_SUITE_P(InProcessAdmm, ArmScenario,
                         ::testing::Values("arm_trot_centralized", "arm_trot_distributed"));

}  // namespace
}  // namespace concord

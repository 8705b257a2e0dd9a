// The centralized MPC (the Coordinator with the `whole` solver, as the product runs it) in closed
// loop with MuJoCo, in one process: stand, trot at the scenario's speed, never fall; speed and
// trunk height on their references; no NaN anywhere; one converged ADMM iteration per tick.
#include <gtest/gtest.h>

#include "in_process/closed_loop.hpp"

namespace concord {
namespace {

TEST(CentralizedTrot, TrotsForwardWithoutFalling) {
  const config::Scenario sc = config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                                    "/scenarios/quadruped_trot_centralized.yaml");
  ASSERT_EQ(sc.solvers, std::vector<std::string>{"whole"});
  in_process::InProcessController controller(sc);
  simulator::MujocoPlant plant(sc.config.robot.mjcf, controller.coordinator().robot().joint_names(),
                               sc.config.robot.feet);
  in_process::LoopSettings loop;  // 10 s, averages over the last 6 s
  int single_converged = 0;
  const in_process::LoopResult r = in_process::run_closed_loop(
      controller, plant, loop, [&](const control::RobotState&, const control::TickRecord& t) {
        single_converged += t.tick > 0 && t.iterations == 1 && t.converged;
      });
  ASSERT_FALSE(r.non_finite);
  ASSERT_FALSE(r.fell) << "fell at t = " << r.fall_time << " s";
  EXPECT_EQ(r.ticks, 1000);
  EXPECT_EQ(single_converged, r.ticks - 1);
  EXPECT_NEAR(r.mean_speed, sc.speed, 0.1);
  EXPECT_NEAR(r.mean_height, sc.config.gait.base_height, 0.03);
  EXPECT_LT(r.max_height_error, 0.03);
  EXPECT_EQ(r.fallbacks, 0);
}

}  // namespace
}  // namespace concord

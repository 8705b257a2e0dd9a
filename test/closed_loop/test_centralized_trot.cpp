// The centralized MPC in closed loop with MuJoCo, in one process: stand 2 s, trot at 0.3 m/s for
// 8 s, never fall; speed and trunk height on their references; no NaN anywhere.
#include <gtest/gtest.h>

#include "common/config/config.hpp"
#include "tools/in_process_loop.hpp"

namespace concord {
namespace {

TEST(CentralizedTrot, TrotsForwardWithoutFalling) {
  const config::Config cfg = config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml");
  coordinator::MpcController mpc(cfg, coordinator::MpcSettings{});
  simulator::MujocoPlant plant(cfg.robot.mjcf, mpc.robot().joint_names(), cfg.robot.feet);
  tools::LoopSettings loop;  // stand 2 s, trot 8 s at 0.3 m/s, averages over the last 6 s
  const tools::LoopResult r = tools::run_in_process_loop(mpc, plant, loop);
  ASSERT_FALSE(r.non_finite);
  ASSERT_FALSE(r.fell) << "fell at t = " << r.fall_time << " s";
  EXPECT_EQ(r.ticks, 1000);
  EXPECT_NEAR(r.mean_speed, 0.3, 0.1);
  EXPECT_NEAR(r.mean_height, cfg.gait.base_height, 0.03);
  EXPECT_LT(r.max_height_error, 0.03);
  EXPECT_EQ(r.fallbacks, 0);
}

}  // namespace
}  // namespace concord

#pragma once

// Valid messages of the two types test/lcm/message_samples.hpp has none of, and the sizes of the
// configs (config/aliengo.yaml, config/aliengo_z1.yaml) that the fuzz target's seeds and
// receivers use.

#include <random>
#include <string>

#include <concord/health_t.hpp>
#include <concord/motion_command_t.hpp>

#include "message_samples.hpp"

namespace concord::fuzz {

/// The horizon of both configs: 3 + 12 intervals, so 16 stages.
inline constexpr int kStages = 16;
inline constexpr int kFeet = 4;
/// The quadruped: 12 joints, q = [p, quat, joints] (19), v (18).
inline constexpr int kQuadrupedJoints = 12;
inline constexpr int kQuadrupedQ = 19;
inline constexpr int kQuadrupedV = 18;
/// The quadruped with the Z1 arm: 18 joints, nq 25, nv 24.
inline constexpr int kArmRobotJoints = 18;
inline constexpr int kArmRobotQ = 25;
inline constexpr int kArmRobotV = 24;
/// The joints of one subsystem: front, hind or arm (6), whole (12 or 18).
inline constexpr int kSubsystemJoints = 6;

/// A valid health message of kind `kind` (one of KIND_*).
inline concord::health_t sample_health(std::mt19937_64& rng, std::int8_t kind) {
  concord::health_t msg;
  msg.utime = test::random_int64(rng);
  msg.seq = test::random_int64(rng);
  msg.run_id = test::kSampleRunId;
  msg.source = (rng() & 1) ? "coordinator" : "simulator";
  msg.sim_time = test::uniform(rng, 0.0, 100.0);
  msg.tick = test::random_int64(rng);
  msg.kind = kind;
  msg.subject = "SUBSYSTEM_SOLUTION_FRONT";
  msg.detail = "silent for 3 ticks";
  return msg;
}

/// A valid motion command: a trot (with the arm's circle) or a stand.
inline concord::motion_command_t sample_motion_command(std::mt19937_64& rng, bool trot) {
  concord::motion_command_t msg;
  msg.utime = test::random_int64(rng);
  msg.seq = test::random_int64(rng);
  msg.run_id = test::kSampleRunId;
  msg.sim_time = test::uniform(rng, 0.0, 100.0);
  msg.forward = trot ? test::uniform(rng, -1.0, 1.0) : 0.0;
  msg.lateral = trot ? test::uniform(rng, -0.5, 0.5) : 0.0;
  msg.yaw_rate = trot ? test::uniform(rng, -1.0, 1.0) : 0.0;
  msg.trunk_height = test::uniform(rng, 0.0, 0.5);
  msg.roll = test::uniform(rng, -0.2, 0.2);
  msg.pitch = test::uniform(rng, -0.2, 0.2);
  msg.stop = trot ? 0 : 1;
  msg.gait = trot ? "trot" : "stand";
  for (double& p : msg.end_effector) p = test::uniform(rng, -0.5, 0.5);
  msg.end_effector_trajectory = trot ? "circle" : "";
  msg.end_effector_radius = test::uniform(rng, 0.0, 0.1);
  msg.end_effector_frequency = test::uniform(rng, 0.0, 1.0);
  msg.deadman_timeout = trot ? 0.5 : 0.0;
  msg.source = "teleop";
  return msg;
}

}  // namespace concord::fuzz

#pragma once
// Translators between the plant's structs and the LCM messages (both in the controller's
// conventions, docs/conventions.md: nothing is converted here, only copied).

#include <cstdint>

#include <concord/joint_command_t.hpp>
#include <concord/robot_state_t.hpp>

#include "simulator/mujoco_plant.hpp"

namespace concord::simulator {

/// The robot_state_t of a plant state: q = [p, quat (w, x, y, z), joints] and v = [base linear,
/// base angular (both base frame), joint rates] split into the message's fields; tau the torques
/// applied in the last step; contact per foot. utime: us since the Unix epoch.
concord::robot_state_t to_message(const PlantState& state, std::int64_t tick, std::int64_t seq,
                                  std::int64_t utime);

/// The plant command of a joint command that passed lcmutil::validate (sizes are not checked
/// here). MODE_DAMPING gives damping = true with the message's kd.
JointCommand from_message(const concord::joint_command_t& msg);

/// Microseconds since the Unix epoch (the utime of a message published now).
std::int64_t wall_utime();

}  // namespace concord::simulator

#pragma once
// The one translation layer between the Eigen data of common/control and the LCM messages of
// lcmtypes/: each direction written once, tested by round trips (test/messages). Nothing is
// converted (both sides use the conventions of docs/conventions.md), only copied. utime and seq
// are the sender's business (they stamp the message just before publishing).
//
// from_message() expects a message that passed lcmutil::find_error for the receiver's sizes; it
// checks nothing itself.

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/health_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/motion_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/subsystem_solution_t.hpp>
#include <cstdint>

#include "common/control/health_event.hpp"
#include "common/control/motion_command.hpp"
#include "common/control/robot_state.hpp"
#include "common/control/subsystem_io.hpp"
#include "common/control/tick_record.hpp"

namespace concord::messages {

void to_message(const control::RobotState& state, std::int64_t tick, concord::robot_state_t& msg);
void from_message(const concord::robot_state_t& msg, control::RobotState& state);

void to_message(const control::JointCommand& command, std::int64_t tick,
                concord::joint_command_t& msg);
void from_message(const concord::joint_command_t& msg, control::JointCommand& command);

/// Into a message that may hold the previous iterate: its arrays keep their capacity.
void to_message(const control::AdmmIterate& iterate, concord::admm_iterate_t& msg);
void from_message(const concord::admm_iterate_t& msg, control::AdmmIterate& iterate);

/// The mobility travels as its lower triangle (21 entries, row by row); from_message restores the
/// symmetric matrix. The lower one because the coordinator only factorizes it (Eigen's LDLT reads
/// the lower triangle), so its results do not change by a bit although the solver's A is
/// symmetric only up to rounding.
void to_message(const control::SubsystemSolution& answer, concord::subsystem_solution_t& msg);
void from_message(const concord::subsystem_solution_t& msg, control::SubsystemSolution& answer);

/// sim_time: when it took effect (MOTION_COMMAND_ACTIVE), else 0.
void to_message(const control::MotionCommand& command, double sim_time,
                concord::motion_command_t& msg);
void from_message(const concord::motion_command_t& msg, control::MotionCommand& command);

/// The tick's ADMM status and timing; dropped_messages is the node's count.
void to_message(const control::TickRecord& record, std::int64_t dropped_messages,
                concord::admm_status_t& msg);
void to_message(const control::TickRecord& record, concord::mpc_timing_t& msg);

/// Entries of a symmetric 6 x 6 matrix's lower triangle (the same count as the upper).
inline constexpr int kMobilityEntries = 21;

/// A health event of `source` ("simulator", "coordinator") at the state of (sim_time, tick);
/// utime and seq are the publisher's.
void to_message(const control::HealthEvent& event, const std::string& source, double sim_time,
                std::int64_t tick, concord::health_t& msg);

}  // namespace concord::messages

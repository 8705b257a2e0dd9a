#pragma once
// What the coordinator commands for a subsystem whose answer is missing (docs/faults.md): its
// last plan, read at the time of the current tick, for a bounded time.

#include <vector>

#include "common/control/robot_state.hpp"
#include "common/control/subsystem_io.hpp"

namespace concord::coordinator {

/// Writes into `command` the joints of `plan` (a usable answer) `age` s after the time of its
/// stage 0: the torque of the interval that holds age, the positions and velocities linearly
/// interpolated at age + stage_dt[0] (an answer's own command is its stage 1, one control period
/// ahead). stage_dt: the N stage durations. Returns false, and writes nothing, when age is
/// negative or age + stage_dt[0] lies beyond `hold` or the horizon.
bool command_from_plan(const control::SubsystemSolution& plan, const std::vector<double>& stage_dt,
                       double age, double hold, control::JointCommand& command);

}  // namespace concord::coordinator

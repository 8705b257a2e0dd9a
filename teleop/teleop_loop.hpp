#pragma once
// concord_teleop's loop: keys from the terminal into the motion command, the command on
// MOTION_COMMAND at a steady rate (and at once on every change), a stop when it ends.

#include <cstdint>

#include <lcm/lcm-cpp.hpp>

#include "teleop/terminal.hpp"

namespace concord::teleop {

/// Runs until x, Ctrl-C, Ctrl-D or the terminal closes; returns the number of commands sent
/// (the last one a stop). rate: Hz; deadman: s, the commands' dead-man timeout; run_id: the run
/// id of the launch to drive (its RUN_DIR/run_id), stamped on every command.
long run_teleop(lcm::LCM& lcm, RawTerminal& terminal, double rate, double deadman,
                std::int64_t run_id);

}  // namespace concord::teleop

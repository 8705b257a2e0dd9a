#pragma once
// The keyboard's meaning for concord_teleop: each key changes the motion command by a step, within
// what motion_command_t may carry (lcmutil::find_error), so the tool never sends a bad command.

#include <string>

#include "common/control/motion_command.hpp"

namespace concord::teleop {

/// How much one key press changes the command.
struct Steps {
  double linear = 0.1;         ///< m/s, forward and lateral
  double yaw = 0.25;           ///< rad/s
  double height = 0.02;        ///< m
  double angle = 0.05;         ///< rad, roll and pitch
  double base_height = 0.375;  ///< m: where the height keys start from (trunk_height 0)
};

enum class KeyResult { kChanged, kQuit, kIgnored };

/// Applies one key to the command: w/s forward, a/d lateral (a: left), q/e yaw rate (q: left),
/// r/f trunk height, i/k pitch, j/l roll, space stop (velocities zero; a motion key moves on),
/// 0 everything back to a stand at the default height, x (or Ctrl-C, Ctrl-D) quit.
KeyResult apply_key(char key, control::MotionCommand& command, const Steps& steps = {});

/// The keys, for the tool's help and its start-up line.
std::string keys_help();

/// One line describing the command ("forward 0.30 m/s, lateral 0.00 m/s, ...").
std::string describe(const control::MotionCommand& command);

}  // namespace concord::teleop

#pragma once
// The fall rule (docs/conventions.md), written once: the simulator's counter, the in-process loops
// and the log summary all ask this.

#include <string>

#include <Eigen/Core>

#include "common/control/robot_state.hpp"

namespace concord::control {

/// Trunk below min_height, or roll (the sideways tilt: sideways_tilt) beyond max_roll, or pitch
/// beyond max_pitch, or a link other than the feet on the floor. The defaults are
/// docs/conventions.md's rule; a scenario may set its own (key `fall`: the two-foot motions,
/// pitched 60 degrees, fall by roll alone). The safe stop ends with the trunk on the floor on
/// purpose: there, a fall is roll or pitch beyond rest_tilt or a link other than the feet and the
/// trunk on the floor.
struct FallRule {
  double min_height = 0.20;  ///< m
  double max_roll = 45.0;    ///< degrees
  double max_pitch = 45.0;   ///< degrees (90: never, the pitch's own range)
  double rest_tilt = 20.0;   ///< degrees, in the safe stop (docs/faults.md#the-safe-stop)
};

/// "MIN_HEIGHT,MAX_ROLL,MAX_PITCH" (m, degrees, degrees), the form the programs' --fall-rule
/// options take, and back; throws std::invalid_argument naming the text on anything else.
FallRule parse_fall_rule(const std::string& text);
std::string to_string(const FallRule& rule);
/// The --fall-rule option's help text, the same in every program that takes it.
std::string fall_rule_help();
/// Throws std::invalid_argument unless min_height is finite and the angles in (0, 90] degrees.
void check_fall_rule(const FallRule& rule);

/// Roll and pitch (ZYX Euler angles, rad) of a unit quaternion (w, x, y, z).
void roll_pitch(double w, double x, double y, double z, double& roll, double& pitch);

/// The trunk's sideways tilt (rad) for a unit quaternion (w, x, y, z): the elevation of its y axis
/// above the horizontal, asin R(2,1), positive with the left side up. The fall rule's "roll": at
/// zero pitch it is the Euler roll, and unlike that it stays a tilt however far the trunk pitches
/// (pitched 85 degrees nose-up and tilted 5 degrees sideways, the Euler roll is about 45).
double sideways_tilt(double w, double x, double y, double z);

/// Whether a trunk at height z (m, world) with orientation (w, x, y, z) has fallen.
bool fallen(double height, const double* quaternion_wxyz, const FallRule& rule = {});

/// Whether the configuration q = [p (3), quaternion (w, x, y, z), joints] has fallen.
bool fallen(const Eigen::VectorXd& q, const FallRule& rule = {});

/// The whole rule: height, tilt, the simulator's mode and what touches the floor.
bool fallen(double height, const double* quaternion_wxyz, PlantMode mode, FloorContact floor,
            const FallRule& rule = {});
bool fallen(const RobotState& state, const FallRule& rule = {});

}  // namespace concord::control

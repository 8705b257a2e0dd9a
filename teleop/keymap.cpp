#include "teleop/keymap.hpp"

#include <algorithm>
#include <cstdio>

namespace concord::teleop {
namespace {

// Within motion_command_t's checks (lcmutil::find_error), with a margin.
constexpr double kMaxLinear = 1.0, kMaxYaw = 1.5, kMaxAngle = 0.5;
constexpr double kMinHeight = 0.2, kMaxHeight = 0.5;

void add(double& x, double step, double limit) { x = std::clamp(x + step, -limit, limit); }

}  // namespace

KeyResult apply_key(char key, control::MotionCommand& c, const Steps& s) {
  const bool moves =
      key == 'w' || key == 's' || key == 'a' || key == 'd' || key == 'q' || key == 'e';
  if (moves) c.stop = false;
  switch (key) {
    case 'w':
      add(c.forward, s.linear, kMaxLinear);
      break;
    case 's':
      add(c.forward, -s.linear, kMaxLinear);
      break;
    case 'a':
      add(c.lateral, s.linear, kMaxLinear);
      break;
    case 'd':
      add(c.lateral, -s.linear, kMaxLinear);
      break;
    case 'q':
      add(c.yaw_rate, s.yaw, kMaxYaw);
      break;
    case 'e':
      add(c.yaw_rate, -s.yaw, kMaxYaw);
      break;
    case 'r':
    case 'f': {
      const double h = c.trunk_height > 0 ? c.trunk_height : s.base_height;
      c.trunk_height = std::clamp(h + (key == 'r' ? s.height : -s.height), kMinHeight, kMaxHeight);
      break;
    }
    case 'i':
      add(c.pitch, s.angle, kMaxAngle);
      break;
    case 'k':
      add(c.pitch, -s.angle, kMaxAngle);
      break;
    case 'j':
      add(c.roll, s.angle, kMaxAngle);
      break;
    case 'l':
      add(c.roll, -s.angle, kMaxAngle);
      break;
    case ' ':
      c.forward = c.lateral = c.yaw_rate = 0;
      c.stop = true;
      break;
    case '0': {
      const std::string source = c.source;
      const double deadman = c.deadman_timeout;
      c = {};
      c.source = source;
      c.deadman_timeout = deadman;
      break;
    }
    case 'x':
    case 3:  // Ctrl-C in raw mode
    case 4:  // Ctrl-D
      return KeyResult::kQuit;
    default:
      return KeyResult::kIgnored;
  }
  return KeyResult::kChanged;
}

std::string keys_help() {
  return "keys: w/s forward, a/d lateral, q/e yaw rate, r/f trunk height, i/k pitch, j/l roll,\n"
         "      space stop, 0 stand at the default height, x quit";
}

std::string describe(const control::MotionCommand& c) {
  char text[200];
  std::snprintf(
      text, sizeof text,
      "%sforward %.2f m/s, lateral %.2f m/s, yaw rate %.2f rad/s, height %s, roll %.2f, "
      "pitch %.2f rad",
      c.stop ? "STOP " : "", c.forward, c.lateral, c.yaw_rate,
      c.trunk_height > 0 ? (std::to_string(c.trunk_height).substr(0, 5) + " m").c_str() : "default",
      c.roll, c.pitch);
  return text;
}

}  // namespace concord::teleop

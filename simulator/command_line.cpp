#include "simulator/command_line.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace concord::simulator {

namespace {

double to_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    throw std::invalid_argument(option + " " + text + ": not a number");
  return value;
}

}  // namespace

std::string usage() {
  return "usage: concord_simulator --config FILE [--clock lockstep|realtime] [--rate HZ]\n"
         "                         [--duration S] [--deadline S] [--damping-kd K]\n"
         "                         [--hold-kp K] [--hold-kd K] [--command-timeout S]\n"
         "                         [--viewer] [--lcm-url URL] [--quiet]\n"
         "\n"
         "Steps the robot's MuJoCo scene (config's robot.mjcf) at its timestep, publishes\n"
         "robot_state_t on ROBOT_STATE at the control rate and applies joint_command_t from\n"
         "JOINT_COMMAND; sim_control_t on SIM_CONTROL resets or pushes the robot.\n"
         "\n"
         "  --config FILE        robot configuration (config/*.yaml)\n"
         "  --clock lockstep     wait for the command of each tick (deterministic; default)\n"
         "  --clock realtime     advance with the wall clock; a stale command means damping\n"
         "  --rate HZ            control rate (default 100)\n"
         "  --duration S         simulated seconds to run; 0 runs until killed (default 0)\n"
         "  --deadline S         realtime: command staleness before damping (default 0.05)\n"
         "  --damping-kd K       damping gain, N m s/rad (default 2)\n"
         "  --hold-kp K          posture hold before the first command and after a reset,\n"
         "                       N m/rad (default 200)\n"
         "  --hold-kd K          its damping, N m s/rad (default 5)\n"
         "  --command-timeout S  lockstep: wall-clock wait for a command before exit 3 (default "
         "60)\n"
         "  --viewer             open a MuJoCo window (headless when there is no display);\n"
         "                       closing it ends the run\n"
         "  --lcm-url URL        LCM URL (default: LCM_DEFAULT_URL, else "
         "udpm://239.255.76.67:7667?ttl=0)\n"
         "  --quiet              no progress lines (events and the summary still printed)\n"
         "  --help               this text\n"
         "\n"
         "Exit codes: 0 done (duration reached, SIGINT or SIGTERM), 1 LCM failed while running,\n"
         "2 bad command line, configuration or scene, 3 lockstep: no command within the timeout.\n";
}

CommandLine parse_command_line(int argc, const char* const* argv) {
  CommandLine cl;
  bool have_config = false;
  for (int i = 1; i < argc; ++i) {
    std::string option = argv[i];
    std::string value;
    bool inline_value = false;
    if (option.rfind("--", 0) == 0) {
      const std::size_t eq = option.find('=');
      if (eq != std::string::npos) {
        value = option.substr(eq + 1);
        option = option.substr(0, eq);
        inline_value = true;
      }
    }
    auto flag = [&] {
      if (inline_value) throw std::invalid_argument(option + " takes no value");
    };
    auto next = [&]() -> std::string {
      if (inline_value) return value;
      if (i + 1 >= argc) throw std::invalid_argument(option + " needs a value");
      return argv[++i];
    };
    if (option == "--help" || option == "-h") {
      flag();
      cl.help = true;
    } else if (option == "--config") {
      cl.config = next();
      have_config = true;
    } else if (option == "--clock") {
      const std::string clock = next();
      if (clock == "lockstep") {
        cl.options.clock = Clock::kLockstep;
      } else if (clock == "realtime") {
        cl.options.clock = Clock::kRealtime;
      } else {
        throw std::invalid_argument("--clock " + clock + ": must be lockstep or realtime");
      }
    } else if (option == "--rate") {
      cl.options.rate = to_number(option, next());
    } else if (option == "--duration") {
      cl.options.duration = to_number(option, next());
    } else if (option == "--deadline") {
      cl.options.deadline = to_number(option, next());
    } else if (option == "--damping-kd") {
      cl.options.damping_kd = to_number(option, next());
    } else if (option == "--hold-kp") {
      cl.options.hold_kp = to_number(option, next());
    } else if (option == "--hold-kd") {
      cl.options.hold_kd = to_number(option, next());
    } else if (option == "--command-timeout") {
      cl.options.command_timeout = to_number(option, next());
    } else if (option == "--viewer") {
      flag();
      cl.viewer = true;
    } else if (option == "--lcm-url") {
      cl.lcm_url = next();
      if (cl.lcm_url.empty()) throw std::invalid_argument("--lcm-url: empty URL");
    } else if (option == "--quiet") {
      flag();
      cl.options.quiet = true;
    } else {
      throw std::invalid_argument("unknown option '" + std::string(argv[i]) + "'");
    }
  }
  if (!cl.help && !have_config) throw std::invalid_argument("--config FILE is required");
  if (!cl.help && cl.config.empty()) throw std::invalid_argument("--config: empty file name");
  return cl;
}

}  // namespace concord::simulator

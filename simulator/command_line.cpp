#include "simulator/command_line.hpp"

#include <string>

#include "common/cli/cli.hpp"

namespace concord::simulator {

namespace {

/// The options of concord_simulator, writing into cl (and clock, the --clock name).
cli::Parser make_parser(CommandLine& cl, std::string& clock) {
  cli::Parser p("concord_simulator",
                "--config FILE [--clock lockstep|realtime] [--rate HZ]\n"
                "                         [--duration S] [--real-time-factor F] [--deadline S]\n"
                "                         [--hold-kp K] [--hold-kd K] [--command-timeout S]\n"
                "                         [--fall-rule H,ROLL,PITCH] [--viewer] [--lcm-url URL]\n"
                "                         [--run-id N] [--quiet]",
                "Steps the robot's MuJoCo scene (config's robot.mjcf) at its timestep, publishes\n"
                "robot_state_t on ROBOT_STATE at the control rate and applies joint_command_t "
                "from\nJOINT_COMMAND; sim_control_t on SIM_CONTROL resets or pushes the robot.");
  p.option("--config", cl.config, "FILE", "robot configuration (config/*.yaml)")
      .choice("--clock", clock, {"lockstep", "realtime"},
              "lockstep: wait for the command of each tick (deterministic;\n"
              "default); realtime: advance with the wall clock, a stale command\n"
              "means the safe stop")
      .option("--rate", cl.options.rate, "HZ", "control rate (default 100)")
      .option("--duration", cl.options.duration, "S",
              "simulated seconds to run; 0 runs until killed (default 0)")
      .option("--real-time-factor", cl.options.real_time_factor, "F",
              "realtime: simulated seconds per wall-clock second (default 1;\n"
              "0.5 runs at half speed, every realtime wait twice as long)")
      .option("--deadline", cl.options.deadline, "S",
              "realtime: command staleness before the safe stop, in simulated\n"
              "seconds (default 0.1: ten control periods; a lost datagram or a\n"
              "slow tick is not a fault)")
      .option("--hold-kp", cl.options.hold_kp, "K",
              "posture hold before the first command and after a reset,\nN m/rad (default 200)")
      .option("--hold-kd", cl.options.hold_kd, "K", "its damping, N m s/rad (default 5)")
      .option("--command-timeout", cl.options.command_timeout, "S",
              "lockstep: wall-clock wait for a command before the safe stop\n"
              "and exit 3 (default 60)")
      .option("--fall-rule", cl.fall_rule, "H,ROLL,PITCH", control::fall_rule_help())
      .flag("--viewer", cl.viewer,
            "open a MuJoCo window (headless when there is no display);\n"
            "closing it ends the run")
      .option("--lcm-url", cl.lcm_url, "URL",
              "LCM URL (default: LCM_DEFAULT_URL, else\nudpm://239.255.76.67:7667?ttl=0)")
      .option("--run-id", cl.run_id, "N",
              "the launch's run id (tools/launch.sh sets it): stamped on every message\n"
              "published; commands and controls of another run are dropped (default 0)")
      .flag("--quiet", cl.options.quiet, "no progress lines (events and the summary still printed)")
      .flag("--check", cl.check,
            "load the config and the MuJoCo scene (joints, feet), then exit 0 (2 with the error)")
      .require("--config")
      .epilog(
          "Exit codes: 0 done (duration reached, SIGINT or SIGTERM), 1 LCM failed while running,\n"
          "2 bad command line, configuration or scene, 3 no command within the timeout (after\n"
          "the safe stop).");
  return p;
}

}  // namespace

std::string usage() {
  CommandLine cl;
  std::string clock;
  return make_parser(cl, clock).usage();
}

CommandLine parse_command_line(int argc, const char* const* argv) {
  CommandLine cl;
  std::string clock = to_string(cl.options.clock);
  if (!make_parser(cl, clock).parse(argc, argv)) {
    cl.help = true;
    return cl;
  }
  cl.options.clock = clock == "realtime" ? Clock::kRealtime : Clock::kLockstep;
  if (!cl.fall_rule.empty()) cl.options.fall = control::parse_fall_rule(cl.fall_rule);
  return cl;
}

}  // namespace concord::simulator

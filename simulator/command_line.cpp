#include "simulator/command_line.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "common/cli/cli.hpp"

namespace concord::simulator {

namespace {

/// The options of concord_simulator, writing into cl (and clock, the --clock name).
cli::Parser make_parser(CommandLine& cl, std::string& clock) {
  cli::Parser p(
      "concord_simulator",
      "--config FILE [--clock lockstep|realtime] [--rate HZ]\n"
      "                         [--duration S] [--real-time-factor F] [--deadline S]\n"
      "                         [--hold-kp K] [--hold-kd K] [--command-timeout S]\n"
      "                         [--fall-rule H,ROLL,PITCH] [--viewer] [--lcm-url URL]\n"
      "                         [--run-id N] [--quiet] [--trunk-mass-scale S]\n"
      "                         [--payload KG,X,Y,Z] [--friction MU] [--latency-ticks N]\n"
      "                         [--perturb-seed N]",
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
      .option("--trunk-mass-scale", cl.options.mismatch.trunk_mass_scale, "S",
              "a model mismatch (the controller keeps its model): the trunk's mass\n"
              "and inertia times S (default 1)")
      .option("--payload", cl.payload, "KG,X,Y,Z",
              "a point mass of KG fixed to the trunk at (X, Y, Z) m in its frame")
      .option("--friction", cl.options.mismatch.friction, "MU",
              "the floor's and the feet's sliding friction (default: the scene's)")
      .option("--latency-ticks", cl.options.latency_ticks, "N",
              "apply each command N control periods late (default 0)")
      .option("--perturb-seed", cl.perturbation_seed, "N",
              "start from the keyframe moved by seeded random offsets (joints\n"
              "+-0.03 rad, trunk height +-5 mm, roll and pitch +-1 degree; 0: none)")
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
  if (!cl.payload.empty()) {
    double v[4];
    char end = 0;
    if (std::sscanf(cl.payload.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &end) != 4)
      throw std::invalid_argument("--payload " + cl.payload + ": expected KG,X,Y,Z");
    cl.options.mismatch.payload_mass = v[0];
    cl.options.mismatch.payload_position = Eigen::Vector3d(v[1], v[2], v[3]);
  }
  if (cl.perturbation_seed < 0)
    throw std::invalid_argument("--perturb-seed " + std::to_string(cl.perturbation_seed) +
                                ": must be >= 0");
  cl.options.perturbation_seed = static_cast<unsigned>(cl.perturbation_seed);
  return cl;
}

}  // namespace concord::simulator

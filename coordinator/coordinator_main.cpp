// concord_coordinator: the MPC's coordinator as a process on LCM (thin main: the rules are in
// tick_runner and coordinator, the LCM wiring in coordinator_node).
#include <cstdio>
#include <filesystem>

#include "common/cli/cli.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "coordinator/coordinator_node.hpp"

using namespace concord;

/// Exit status after commanding the safe stop.
constexpr int kExitSafeStop = 4;

int main(int argc, char** argv) {
  std::string scenario_path, url = lcmutil::lcm_url(), dispatch = "parallel", clock = "lockstep";
  bool quiet = false, list = false, print_config = false, print_duration = false,
       print_rate = false, print_fall_rule = false, check = false;
  std::int64_t run_id = 0;
  double real_time_factor = 1;
  cli::Parser cl("concord_coordinator", "--scenario FILE [options]",
                 "On every ROBOT_STATE: the references, each solver's admm_iterate_t "
                 "(ADMM_ITERATE_<NAME>), its\nanswer (SUBSYSTEM_SOLUTION_<NAME>) within the "
                 "scenario's timeout, the ADMM update; then JOINT_COMMAND,\nADMM_STATUS, "
                 "MPC_TIMING and, for every fault, HEALTH. A silent solver's joints follow its\n"
                 "last plan for the scenario's plan_hold, then the command is the safe stop and "
                 "the\ncoordinator exits 4. Runs until SIGINT/SIGTERM.");
  cl.option("--scenario", scenario_path, "FILE", "scenario (config/scenarios/*.yaml)")
      .require("--scenario")
      .option("--lcm-url", url, "URL", "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)")
      .option("--run-id", run_id, "N",
              "the launch's run id (tools/launch.sh sets it): stamped on every message\n"
              "published; states, answers and motion commands of another run are dropped\n"
              "(default 0)")
      .choice("--dispatch", dispatch, {"parallel", "sequential"},
              "parallel (default), or sequential: each solver gets its iterate after the\n"
              "previous one answered (same iterates; each solver computes alone, a measurement)")
      .choice("--clock", clock, {"lockstep", "realtime"},
              "the simulator's clock, for the waits: lockstep (default; the scenario's\n"
              "solver_timeout and resend_period) or realtime (1.5 and 0.5 control periods)")
      .option("--real-time-factor", real_time_factor, "F",
              "realtime: the simulator's simulated seconds per wall-clock second (default 1);\n"
              "the waits and the lateness rule scale with it")
      .flag("--quiet", quiet, "no start-up and progress lines")
      .flag("--list-solvers", list, "print the scenario's solver subsystems and exit")
      .flag("--print-config", print_config, "print the scenario's robot config file and exit")
      .flag("--print-duration", print_duration,
            "print the scenario's run length (its `duration`, s; default 10) and exit")
      .flag("--print-rate", print_rate,
            "print the scenario's control rate (its `mpc_rate`, Hz; default 100) and exit")
      .flag("--print-fall-rule", print_fall_rule,
            "print the scenario's fall rule (its `fall`) as MIN_HEIGHT,MAX_ROLL,MAX_PITCH (m,\n"
            "deg, deg; the --fall-rule of concord_simulator and concord_log_summary) and exit")
      .flag("--check", check,
            "load the scenario, its robot config and URDF (joints, feet), then exit 0 (2 with\n"
            "the error)")
      .epilog(
          "Exit codes: 0 stopped by SIGINT/SIGTERM (or a listing or --check done), 2 bad "
          "command line,\nscenario, configuration or LCM URL, 4 it commanded the safe stop.");
  if (int code = 0; !cli::parse_or_exit(cl, argc, argv, code)) return code;
  const auto out = cli::line_printer(stdout, "concord_coordinator");
  try {
    const config::Scenario scenario = config::load_scenario(scenario_path);
    namespace fs = std::filesystem;
    if (print_config)
      std::printf("%s\n", fs::absolute(scenario.config_path).lexically_normal().c_str());
    if (print_duration) std::printf("%g\n", scenario.duration);
    if (print_rate) std::printf("%g\n", scenario.mpc_rate);
    if (print_fall_rule) std::printf("%s\n", control::to_string(scenario.fall).c_str());
    for (const auto& s : scenario.solvers) std::printf("%s", list ? (s + "\n").c_str() : "");
    if (list || print_config || print_duration || print_rate || print_fall_rule) return 0;
    coordinator::Coordinator coordinator(scenario);
    if (check) return 0;
    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + url);
    const coordinator::Deadlines deadlines =
        clock == "realtime" ? coordinator::Deadlines::realtime(scenario, real_time_factor)
                            : coordinator::Deadlines::lockstep(scenario);
    coordinator::CoordinatorNode node(
        lcm, coordinator, coordinator::dispatch_from(dispatch), deadlines,
        {quiet ? nullptr : out, cli::line_printer(stderr, "concord_coordinator")}, run_id);
    node.set_stop_flag(&cli::stop_on_signals());
    if (!quiet) {
      char factor[48] = "";
      if (clock == "realtime" && real_time_factor != 1)
        std::snprintf(factor, sizeof factor, " (real-time factor %g)", real_time_factor);
      out("scenario " + scenario.name + ", " + dispatch + " dispatch, " + clock + " clock" +
          factor + ", LCM " + url + ", run id " + std::to_string(run_id));
    }
    node.run();
    out(node.summary());
    return node.safe_stopped() ? kExitSafeStop : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_coordinator: %s\n", e.what());
    return 2;
  }
}

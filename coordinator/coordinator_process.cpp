#include "coordinator/coordinator_process.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "common/control/fall.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "coordinator/coordinator_node.hpp"

namespace concord::coordinator {

void declare_options(cli::Parser& cl, ProcessOptions& o) {
  o.url = lcmutil::lcm_url();
  cl.option("--scenario", o.scenario_path, "FILE", "scenario (config/scenarios/*.yaml)")
      .require("--scenario")
      .option("--lcm-url", o.url, "URL", "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)")
      .option("--run-id", o.run_id, "N",
              "the launch's run id (tools/launch.sh sets it): stamped on every message\n"
              "published; states, answers and motion commands of another run are dropped\n"
              "(default 0)")
      .choice("--dispatch", o.dispatch, {"parallel", "sequential"},
              "parallel (default), or sequential: each solver gets its iterate after the\n"
              "previous one answered (same iterates; each solver computes alone, a measurement)")
      .choice("--clock", o.clock, {"lockstep", "realtime"},
              "the simulator's clock, for the waits: lockstep (default; the scenario's\n"
              "solver_timeout and resend_period) or realtime (1.5 and 0.5 control periods)")
      .option("--real-time-factor", o.real_time_factor, "F",
              "realtime: the simulator's simulated seconds per wall-clock second (default 1);\n"
              "the waits and the lateness rule scale with it")
      .flag("--quiet", o.quiet, "no start-up and progress lines")
      .flag("--print-scenario", o.print_scenario,
            "print what tools/launch.sh asks of the scenario, one \"key value\" line each, and\n"
            "exit: solvers (its subsystems), config (its robot config file), duration (its\n"
            "`duration`, s; default 10), rate (its `mpc_rate`, Hz; default 100), fall_rule\n"
            "(its `fall` as MIN_HEIGHT,MAX_ROLL,MAX_PITCH in m, deg, deg: the --fall-rule of\n"
            "concord_simulator and concord_log_summary)")
      .flag("--check", o.check,
            "load the scenario, its robot config and URDF (joints, feet), then exit 0 (2 with\n"
            "the error)")
      .epilog(
          "Exit codes: 0 stopped by SIGINT/SIGTERM (or --print-scenario or --check done), 2 bad "
          "command\nline, scenario, configuration or LCM URL, 4 it commanded the safe stop.");
}

std::string scenario_facts(const config::Scenario& s) {
  std::string solvers;
  for (const std::string& name : s.solvers) solvers += (solvers.empty() ? "" : " ") + name;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "duration %g\nrate %g\n", s.duration, s.mpc_rate);
  return "solvers " + solvers + "\nconfig " +
         std::filesystem::absolute(s.config_path).lexically_normal().string() + "\n" + numbers +
         "fall_rule " + control::to_string(s.fall) + "\n";
}

int run_coordinator(const ProcessOptions& o, const std::atomic<bool>* stop) {
  const auto out = cli::line_printer(stdout, "concord_coordinator");
  try {
    const config::Scenario scenario = config::load_scenario(o.scenario_path);
    if (o.print_scenario) return std::fputs(scenario_facts(scenario).c_str(), stdout), 0;
    Coordinator coordinator(scenario);
    if (o.check) return 0;
    lcm::LCM lcm(o.url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + o.url);
    const bool realtime = o.clock == "realtime";
    const Deadlines deadlines = realtime ? Deadlines::realtime(scenario, o.real_time_factor)
                                         : Deadlines::lockstep(scenario);
    CoordinatorNode node(
        lcm, coordinator, dispatch_from(o.dispatch), deadlines,
        {o.quiet ? nullptr : out, cli::line_printer(stderr, "concord_coordinator")}, o.run_id);
    node.set_stop_flag(stop);
    if (!o.quiet) {
      char factor[48] = "";
      if (realtime && o.real_time_factor != 1)
        std::snprintf(factor, sizeof factor, " (real-time factor %g)", o.real_time_factor);
      out("scenario " + scenario.name + ", " + o.dispatch + " dispatch, " + o.clock + " clock" +
          factor + ", LCM " + o.url + ", run id " + std::to_string(o.run_id));
    }
    node.run();
    out(node.summary());
    return node.safe_stopped() ? kExitSafeStop : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_coordinator: %s\n", e.what());
    return 2;
  }
}

}  // namespace concord::coordinator

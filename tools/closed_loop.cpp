// concord_closed_loop: a scenario's whole controller on the MuJoCo plant in one process (a
// development harness: the processes' rules over direct calls, in_process/), with a trace and a
// summary. Exits 1 when the robot falls.
#include <cstdio>

#include "common/cli/cli.hpp"
#include "in_process/closed_loop.hpp"

using namespace concord;

int main(int argc, char** argv) {
  std::string scenario = "quadruped_trot_centralized";
  in_process::LoopSettings loop;
  solver::SolverOptions options;
  int trace_every = 100;
  cli::Parser cl("concord_closed_loop", "[--scenario NAME|FILE] [options]",
                 "Runs the scenario's coordinator and all its solvers in this process (the solvers "
                 "one after\nanother) on the MuJoCo plant: a trace line every --trace-every ticks "
                 "and a summary.");
  cl.option("--scenario", scenario, "NAME|FILE",
            "config/scenarios/NAME.yaml or a file (default quadruped_trot_centralized)")
      .option("--duration", loop.duration, "S", "simulated seconds (default 10)")
      .option("--window", loop.window, "S", "final window of the averages (default 6)")
      .option("--trace-every", trace_every, "N", "ticks between trace lines, 0: none (default 100)")
      .choice("--linear-solver", options.linear_solver, {"riccati", "mumps-cached", "mumps"},
              "every solver's KKT solver (docs/ocp.md; default riccati)");
  if (int code = 0; !cli::parse_or_exit(cl, argc, argv, code)) return code;
  try {
    const config::Scenario sc =
        config::load_scenario(config::scenario_file(scenario, CONCORD_CONFIG_DIR "/scenarios"));
    in_process::InProcessController controller(sc, options);
    simulator::MujocoPlant plant(
        sc.config.robot.mjcf, controller.coordinator().robot().joint_names(), sc.config.robot.feet);
    const auto result = in_process::run_closed_loop(
        controller, plant, loop, [&](const control::RobotState& s, const control::TickRecord& r) {
          if (trace_every > 0 && r.tick % trace_every == 0)
            std::printf(
                "t %5.2f  x %6.3f  y %6.3f  z %5.3f  ADMM %d it, primal %.2e, tick %.2f ms "
                "(solvers one after another)\n",
                s.time, s.q[0], s.q[1], s.q[2], r.iterations,
                r.primal_residual.empty() ? 0.0 : r.primal_residual.back(), 1e3 * r.tick_time);
        });
    std::printf(
        "summary: %s, %d ticks, mean forward speed %.3f m/s over the last %.1f s (command %.2f), "
        "mean height %.3f m, fallbacks %d\n",
        result.fell ? "FELL" : (result.non_finite ? "NaN" : "no fall"), result.ticks,
        result.mean_speed, loop.window, sc.speed, result.mean_height, result.fallbacks);
    for (int i = 0; i < controller.num_solvers(); ++i)
      std::printf("solver [%s]: %s; %s\n", sc.solvers[i].c_str(),
                  controller.solver(i).one_iteration_calls().summary().c_str(),
                  solver::kkt_summary(controller.solver(i).solver().kkt_cache_stats()).c_str());
    if (result.fell) std::printf("fell at t = %.2f s\n", result.fall_time);
    return result.fell || result.non_finite ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_closed_loop: %s\n", e.what());
    return 2;
  }
}

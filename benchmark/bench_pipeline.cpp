// Per-tick overhead of the multi-process pipeline against the same coordinator and solvers in one
// process, on the same scenario and duration, in one run:
//   1. in process: in_process::InProcessController on the MuJoCo plant (direct calls, no LCM);
//   2. multi-process: tools/launch.sh in lockstep on a private LCM port, timings read from its log.
// Per tick: the tick time (state in -> command out at the coordinator), the solver's own Ipopt
// time, and the rest (messaging, waiting, copying: the pipeline's overhead). Run:
// build/benchmark/bench_pipeline [--scenario NAME] [--duration S]   (docs/benchmarks.md)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/cli/cli.hpp"
#include "common/config/scenario.hpp"
#include "in_process/closed_loop.hpp"
#include "analysis/log_reader.hpp"

namespace {
using namespace concord;

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

void row(const char* what, const std::vector<double>& tick, const std::vector<double>& solve) {
  std::vector<double> rest(tick.size());
  for (std::size_t i = 0; i < tick.size(); ++i) rest[i] = tick[i] - solve[i];
  std::printf(
      "%-14s ticks %5zu   tick median %6.2f ms  p90 %6.2f ms   solver median %6.2f ms   overhead "
      "median %6.3f ms  "
      "p90 %6.3f ms (%4.1f %% of the tick)\n",
      what, tick.size(), 1e3 * pct(tick, 0.5), 1e3 * pct(tick, 0.9), 1e3 * pct(solve, 0.5),
      1e3 * pct(rest, 0.5), 1e3 * pct(rest, 0.9),
      100 * pct(rest, 0.5) / std::max(1e-12, pct(tick, 0.5)));
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario = "quadruped_trot_centralized";
  double duration = 6;
  cli::Parser parser("bench_pipeline", "[--scenario NAME] [--duration S]",
                     "Per-tick overhead of the multi-process pipeline (tools/launch.sh, lockstep) "
                     "against the same\ncoordinator and solvers in one process "
                     "(docs/benchmarks.md).");
  parser
      .option("--scenario", scenario, "NAME",
              "a scenario of config/scenarios/ (default quadruped_trot_centralized)")
      .option("--duration", duration, "S", "simulated seconds per run (default 6)");
  int code = 0;
  if (!cli::parse_or_exit(parser, argc, argv, code)) return code;
  const std::string root = CONCORD_SOURCE_DIR;
  const config::Scenario sc =
      config::load_scenario(root + "/config/scenarios/" + scenario + ".yaml");
  std::printf("bench_pipeline: scenario %s, %.1f s simulated (first tick excluded)\n",
              scenario.c_str(), duration);

  std::vector<double> tick_in, solve_in;
  {
    in_process::InProcessController controller(sc);
    simulator::MujocoPlant plant(
        sc.config.robot.mjcf, controller.coordinator().robot().joint_names(), sc.config.robot.feet);
    in_process::LoopSettings loop;
    loop.duration = duration;
    bool first = true;
    in_process::run_closed_loop(
        controller, plant, loop, [&](const control::RobotState&, const control::TickRecord& t) {
          if (first) {
            first = false;
            return;
          }
          tick_in.push_back(t.tick_time);
          double slowest = 0;  // in-process solvers run one after the other: the sum is the work
          for (double s : t.solve_time) slowest += s;
          solve_in.push_back(slowest);
        });
  }

  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("concord_bench_pipeline_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string cmd =
      "CONCORD_BUILD_DIR=" + std::string(CONCORD_BINARY_DIR) + " " + root +
      "/tools/launch.sh --scenario " + scenario + " --duration " + std::to_string(duration) +
      " --clock lockstep --lcm-url 'udpm://239.255.76.67:7799?ttl=0' --log-dir " + dir.string() +
      " > " + (dir / "launch.out").string() + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "bench_pipeline: the launch failed; see %s\n",
                 (dir / "launch.out").c_str());
    return 1;
  }
  std::string log;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_directory() && std::filesystem::exists(e.path() / "lcm.log"))
      log = (e.path() / "lcm.log").string();
  }
  const analysis::RunLog run = analysis::load_run(log);
  std::vector<double> tick_mp, solve_mp;
  for (std::size_t i = 1; i < run.mpc_timing.size(); ++i) {
    const auto& t = run.mpc_timing[i].msg;
    tick_mp.push_back(t.tick_time);
    double slowest = 0;  // solvers run in parallel: the slowest one is on the critical path
    for (double s : t.solve_time) slowest = std::max(slowest, s);
    solve_mp.push_back(slowest);
  }
  row("in process", tick_in, solve_in);
  row("multi-process", tick_mp, solve_mp);
  std::printf(
      "pipeline overhead per tick (multi-process minus in-process, medians): %.3f ms\n",
      1e3 * (pct(tick_mp, 0.5) - pct(solve_mp, 0.5) - (pct(tick_in, 0.5) - pct(solve_in, 0.5))));
  std::printf("log: %s\n", log.c_str());
  return 0;
}

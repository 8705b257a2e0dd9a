// concord_solver: one subsystem's OCP and its Ipopt instance as a process on LCM (thin main: the
// rules are in solver_core, the LCM wiring in solver_node).
#include <sstream>

#include "common/cli/cli.hpp"
#include "solver/solver_cli.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "solver/solver_node.hpp"

using namespace concord;

int main(int argc, char** argv) {
  std::string config_path, subsystem, url = lcmutil::lcm_url();
  int threads = 1;
  std::int64_t run_id = 0;
  bool quiet = false, check = false;
  solver::SolverOptions options;
  cli::Parser cl("concord_solver", "--config FILE --subsystem NAME [options]",
                 "Builds the subsystem's OCP once, then answers each admm_iterate_t on "
                 "ADMM_ITERATE_<NAME> with one\nwarm-started Ipopt call (as many iterations as the "
                 "iterate asks) and a subsystem_solution_t on\nSUBSYSTEM_SOLUTION_<NAME>. Runs "
                 "until SIGINT/SIGTERM.");
  cl.option("--config", config_path, "FILE", "robot configuration (config/*.yaml)")
      .require("--config")
      .option("--subsystem", subsystem, "NAME", "the subsystem (config's subsystems)")
      .require("--subsystem")
      .option("--lcm-url", url, "URL", "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)")
      .option("--run-id", run_id, "N",
              "the launch's run id (tools/launch.sh sets it): stamped on every answer;\n"
              "iterates of another run are dropped (default 0)")
      .option("--threads", threads, "T", "OpenMP threads evaluating the stages (default 1)")
      .flag("--quiet", quiet, "no start-up line")
      .flag("--check", check, "build the subsystem's OCP, then exit 0 (2 with the error)")
      .epilog(
          "Exit codes: 0 stopped by SIGINT/SIGTERM (or --check passed), 2 bad command line, "
          "configuration or LCM URL.");
  solver::add_solver_options(cl, options, "the solver's");
  if (int code = 0; !cli::parse_or_exit(cl, argc, argv, code)) return code;
  if (threads < 1) {
    std::fprintf(stderr, "concord_solver: --threads %d: must be at least 1\n", threads);
    return 2;
  }
  const auto out = cli::line_printer(stdout, "concord_solver[" + subsystem + "]");
  try {
    solver::SolverCore core(config::load(config_path), subsystem, options, threads);
    if (check) return 0;
    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + url);
    solver::SolverNode node(lcm, core,
                            cli::line_printer(stderr, "concord_solver[" + subsystem + "]"), run_id);
    const solver::OcpProblem& p = core.problem();
    char sizes[160];
    std::snprintf(sizes, sizeof sizes, "%d stages, %d variables per stage, n = %d, m = %d",
                  p.num_stages(), p.stage_size(), p.num_variables(), p.num_constraints());
    if (!quiet) out(std::string(sizes) + "; listening on " + node.channel());
    node.run(cli::stop_on_signals());
    std::istringstream summary(node.summary());
    for (std::string line; std::getline(summary, line);) out(line);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_solver: %s\n", e.what());
    return 2;
  }
}

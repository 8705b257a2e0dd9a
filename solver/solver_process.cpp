#include "solver/solver_process.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "concord/lcm/lcm_url.hpp"
#include "solver/solver_cli.hpp"
#include "solver/solver_node.hpp"

namespace concord::solver {

void declare_options(cli::Parser& cl, ProcessOptions& o) {
  o.url = lcmutil::lcm_url();
  cl.option("--config", o.config_path, "FILE", "robot configuration (config/*.yaml)")
      .require("--config")
      .option("--subsystem", o.subsystem, "NAME", "the subsystem (config's subsystems)")
      .require("--subsystem")
      .option("--lcm-url", o.url, "URL", "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)")
      .option("--run-id", o.run_id, "N",
              "the launch's run id (tools/launch.sh sets it): stamped on every answer;\n"
              "iterates of another run are dropped (default 0)")
      .option("--threads", o.threads, "T", "OpenMP threads evaluating the stages (default 1)")
      .flag("--quiet", o.quiet, "no start-up line")
      .flag("--check", o.check, "build the subsystem's OCP, then exit 0 (2 with the error)")
      .epilog(
          "Exit codes: 0 stopped by SIGINT/SIGTERM (or --check passed), 2 bad command line, "
          "configuration or LCM URL.");
  add_solver_options(cl, o.solver, "the solver's");
}

int run_solver(const ProcessOptions& o, const std::atomic<bool>& stop) {
  if (o.threads < 1) {
    std::fprintf(stderr, "concord_solver: --threads %d: must be at least 1\n", o.threads);
    return 2;
  }
  const auto out = cli::line_printer(stdout, "concord_solver[" + o.subsystem + "]");
  try {
    SolverCore core(config::load(o.config_path), o.subsystem, o.solver, o.threads);
    if (o.check) return 0;
    lcm::LCM lcm(o.url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + o.url);
    SolverNode node(lcm, core, cli::line_printer(stderr, "concord_solver[" + o.subsystem + "]"),
                    o.run_id);
    const OcpProblem& p = core.problem();
    char sizes[160];
    std::snprintf(sizes, sizeof sizes, "%d stages, %d variables per stage, n = %d, m = %d",
                  p.num_stages(), p.stage_size(), p.num_variables(), p.num_constraints());
    if (!o.quiet) out(std::string(sizes) + "; listening on " + node.channel());
    node.run(stop);
    std::istringstream summary(node.summary());
    for (std::string line; std::getline(summary, line);) out(line);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_solver: %s\n", e.what());
    return 2;
  }
}

}  // namespace concord::solver

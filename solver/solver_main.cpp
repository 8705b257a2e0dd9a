// concord_solver: one subsystem's OCP and its Ipopt instance as a process on LCM (thin main: the
// rules are in solver_core, the LCM wiring in solver_node, the process in solver_process).
#include "common/cli/cli.hpp"
#include "solver/solver_process.hpp"

int main(int argc, char** argv) {
  concord::solver::ProcessOptions options;
  concord::cli::Parser cl("concord_solver", "--config FILE --subsystem NAME [options]",
                          "Builds the subsystem's OCP once, then answers each admm_iterate_t on "
                          "ADMM_ITERATE_<NAME> with one\nwarm-started Ipopt call (as many "
                          "iterations as the iterate asks) and a subsystem_solution_t on\n"
                          "SUBSYSTEM_SOLUTION_<NAME>. Runs until SIGINT/SIGTERM.");
  concord::solver::declare_options(cl, options);
  if (int code = 0; !concord::cli::parse_or_exit(cl, argc, argv, code)) return code;
  return concord::solver::run_solver(options, concord::cli::stop_on_signals());
}

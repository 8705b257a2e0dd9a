#pragma once
// The solver process (concord_solver) without its main: its options and the run on LCM until a
// signal.

#include <atomic>
#include <cstdint>
#include <string>

#include "common/cli/cli.hpp"
#include "solver/ipopt_solver.hpp"

namespace concord::solver {

/// The process's command line.
struct ProcessOptions {
  std::string config_path, subsystem, url;
  int threads = 1;
  std::int64_t run_id = 0;
  bool quiet = false, check = false;
  SolverOptions solver;
};

/// Declares every option of the process on cl (url's default: lcmutil::lcm_url()).
void declare_options(cli::Parser& cl, ProcessOptions& options);
/// Builds the subsystem's OCP (--check: then returns 0) and answers its iterates on LCM until
/// *stop. Returns the exit status: 0, or 2 for a bad option, configuration or LCM URL.
int run_solver(const ProcessOptions& options, const std::atomic<bool>& stop);

}  // namespace concord::solver

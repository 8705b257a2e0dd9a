#pragma once
// The coordinator process (concord_coordinator) without its main: its options, the scenario's
// facts the launcher asks for, and the run on LCM until a signal or the safe stop.

#include <atomic>
#include <cstdint>
#include <string>

#include "common/cli/cli.hpp"
#include "common/config/scenario.hpp"

namespace concord::coordinator {

/// The process's command line.
struct ProcessOptions {
  std::string scenario_path, url, dispatch = "parallel", clock = "lockstep";
  std::int64_t run_id = 0;
  double real_time_factor = 1;
  bool quiet = false, print_scenario = false, check = false;
};

/// Exit status after commanding the safe stop.
constexpr int kExitSafeStop = 4;

/// Declares every option of the process on cl (url's default: lcmutil::lcm_url()).
void declare_options(cli::Parser& cl, ProcessOptions& options);
/// What tools/launch.sh asks of a scenario, one "key value" line each, in this order: solvers
/// (the subsystems, separated by spaces), config (the robot config file, absolute), duration (s),
/// rate (mpc_rate, Hz), fall_rule (MIN_HEIGHT,MAX_ROLL,MAX_PITCH: the simulator's and the log
/// summary's --fall-rule).
std::string scenario_facts(const config::Scenario& scenario);
/// Runs the process: the scenario's facts (--print-scenario) or the check (--check), else the
/// coordinator on LCM until *stop or the safe stop. Returns the exit status: 0, 2 for a bad
/// scenario, configuration or LCM URL, kExitSafeStop.
int run_coordinator(const ProcessOptions& options, const std::atomic<bool>* stop);

}  // namespace concord::coordinator

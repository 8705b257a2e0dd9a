// concord_coordinator: the MPC's coordinator as a process on LCM (thin main: the rules are in
// coordinator, fault_rules and tick_runner, the LCM wiring in coordinator_node, the process in
// coordinator_process).
#include "common/cli/cli.hpp"
#include "coordinator/coordinator_process.hpp"

int main(int argc, char** argv) {
  concord::coordinator::ProcessOptions options;
  concord::cli::Parser cl(
      "concord_coordinator", "--scenario FILE [options]",
      "On every ROBOT_STATE: the references, each solver's admm_iterate_t (ADMM_ITERATE_<NAME>), "
      "its\nanswer (SUBSYSTEM_SOLUTION_<NAME>) within the scenario's timeout, the ADMM update; "
      "then "
      "JOINT_COMMAND,\nADMM_STATUS, MPC_TIMING and, for every fault, HEALTH. A silent solver's "
      "joints follow its\nlast plan for the scenario's plan_hold, then the command is the safe "
      "stop "
      "and the\ncoordinator exits 4. Runs until SIGINT/SIGTERM.");
  concord::coordinator::declare_options(cl, options);
  if (int code = 0; !concord::cli::parse_or_exit(cl, argc, argv, code)) return code;
  return concord::coordinator::run_coordinator(options, &concord::cli::stop_on_signals());
}

// concord_simulator: the MuJoCo plant as a process on LCM (thin main: the logic is in
// simulator_core, the LCM wiring and clocks in simulator_node, the process in simulator_process).
// See --help.
#include <cstdio>
#include <exception>

#include "common/cli/cli.hpp"
#include "simulator/command_line.hpp"
#include "simulator/simulator_process.hpp"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they are printed
  concord::simulator::CommandLine cl;
  try {
    cl = concord::simulator::parse_command_line(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_simulator: %s (see --help)\n", e.what());
    return 2;
  }
  if (cl.help) {
    std::fputs(concord::simulator::usage().c_str(), stdout);
    return 0;
  }
  return concord::simulator::run_simulator(cl, &concord::cli::stop_on_signals());
}

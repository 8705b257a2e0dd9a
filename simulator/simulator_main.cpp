// concord_simulator: the MuJoCo plant as a process on LCM (thin main: the logic is in
// simulator_core, the LCM wiring and clocks in simulator_node, the process in simulator_process).
// See --help.
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <exception>
#include <string>

#include "simulator/command_line.hpp"
#include "simulator/simulator_process.hpp"

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int) { g_stop.store(true); }

void install_signal_handlers() {
  struct sigaction action = {};
  action.sa_handler = &on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait returns with EINTR
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace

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
  install_signal_handlers();
  return concord::simulator::run_simulator(cl, &g_stop);
}

#pragma once
// What concord_simulator does once its command line is parsed: builds the plant and the core from
// the robot config, opens LCM and (if asked) the viewer, runs SimulatorNode and prints the summary.
// The process's main() only parses and installs the signal handlers.

#include <atomic>

#include "simulator/command_line.hpp"

namespace concord::simulator {

/// Runs the simulator process of cl until its duration, *stop (a signal) or a failure, and returns
/// the exit code of concord_simulator (see usage()): 2 for a configuration, scene or LCM URL that
/// does not work (the message on stderr as "concord_simulator: ..."), 1 when LCM fails while
/// running, EXIT_COMMAND_TIMEOUT, else 0. Progress and the summary line go to stdout, events to
/// stderr. stop may be null.
int run_simulator(const CommandLine& cl, const std::atomic<bool>* stop);

}  // namespace concord::simulator

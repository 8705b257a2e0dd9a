#pragma once
// The command line of concord_simulator, parsed into options (testable without the process).

#include <cstdint>
#include <string>

#include "simulator/simulator_core.hpp"

namespace concord::simulator {

struct CommandLine {
  std::string config;         ///< --config FILE (required unless --help)
  std::string fall_rule;      ///< --fall-rule H,ROLL,PITCH (into options.fall)
  std::string payload;        ///< --payload KG,X,Y,Z (into options.mismatch)
  int perturbation_seed = 0;  ///< --perturb-seed N (into options.perturbation_seed)
  SimulatorOptions options;   ///< --clock, --rate, --duration, --deadline, --damping-kd, ...
  bool viewer = false;        ///< --viewer
  bool check = false;         ///< --check: load the config and the scene, then exit
  std::string lcm_url;        ///< --lcm-url URL; empty: LCM_DEFAULT_URL or the default
  std::int64_t run_id = 0;  ///< --run-id N: stamped on what it publishes, required of what it takes
  bool help = false;        ///< --help (or -h): print usage() and exit 0
};

/// Parses argv[1..argc-1] with concord::cli::Parser; options take their value as the next argument
/// or after '=' (--rate 200, --rate=200). Throws std::invalid_argument with a message naming the
/// option and value (without the program name). Ranges are checked by SimulatorCore.
CommandLine parse_command_line(int argc, const char* const* argv);

/// The --help text (the parser's).
std::string usage();

}  // namespace concord::simulator

// concord_log_summary: what a run did, read offline from its lcm-logger log (docs/running.md).

#include <exception>
#include <iostream>
#include <string>

#include "tools/log_reader.hpp"
#include "tools/run_summary.hpp"

namespace {

const char* const kUsage =
    "usage: concord_log_summary LOG [--json] [--help]\n"
    "\n"
    "Reads an lcm-logger log of a concord run (e.g. runs/<run>/lcm.log), decodes every concord\n"
    "channel, and prints: duration; message counts and rates per channel; ticks, commands and\n"
    "ticks without a command (missed); distance walked and mean forward speed; falls (trunk below\n"
    "0.20 m or roll/pitch beyond 45 deg); tick time median/p90/max (MPC_TIMING); solve time\n"
    "median/p90 per solver (SUBSYSTEM_SOLUTION_*); ADMM iterations, fallbacks and missing answers\n"
    "(ADMM_STATUS); dropped messages. Events that do not decode are counted, not fatal.\n"
    "\n"
    "  --json   print the same as one JSON object with flat keys (units in the key names)\n"
    "  --help   this text\n"
    "\n"
    "Exit status: 0 summary printed, 1 the log cannot be read, 2 bad usage.\n";

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (arg == "--json") {
      json = true;
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "concord_log_summary: unknown option " << arg << "\n" << kUsage;
      return 2;
    } else if (path.empty()) {
      path = arg;
    } else {
      std::cerr << "concord_log_summary: one log only (got " << path << " and " << arg << ")\n"
                << kUsage;
      return 2;
    }
  }
  if (path.empty()) {
    std::cerr << "concord_log_summary: no log given\n" << kUsage;
    return 2;
  }
  try {
    const concord::tools::RunSummary summary =
        concord::tools::summarize(concord::tools::load_run(path));
    if (json) {
      concord::tools::print_json(std::cout, summary);
    } else {
      concord::tools::print_text(std::cout, summary);
    }
  } catch (const std::exception& e) {
    std::cerr << "concord_log_summary: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

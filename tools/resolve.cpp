// concord_resolve: re-solves the robot states of a recorded run offline with a scenario's
// coordinator and solvers in one process, and compares with the log (docs/replay.md).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "common/config/scenario.hpp"
#include "tools/log_reader.hpp"
#include "tools/resolve_lib.hpp"

namespace {

const char* const kUsage =
    "usage: concord_resolve LOG --scenario NAME|FILE [--out CSV] [--answered-only]\n"
    "                       [--no-repeat-calls] [--max-ticks N] [--tolerance TAU] [--quiet]\n"
    "                       [--help]\n"
    "\n"
    "Re-solves the robot states recorded in LOG (an lcm-logger log of a concord run; ROBOT_STATE,\n"
    "each tick once, in the order the coordinator took them) with the scenario's coordinator and\n"
    "solvers in this process, the code path of concord_coordinator and concord_solver without\n"
    "LCM. The scenario may differ from the one that made the log (centralized or distributed,\n"
    "another rho, another horizon through another robot config). Prints, for the log and for the\n"
    "replay: solve time per tick (median, p90; summed over the solvers, and the critical path),\n"
    "ADMM and Ipopt iterations per tick; the difference of the replay's first-stage torques "
    "against\n"
    "the log's JOINT_COMMAND tau_ff (max abs, RMS); how many iterates and answers are\n"
    "bit-identical to the logged ones.\n"
    "\n"
    "  --scenario NAME|FILE  config/scenarios/NAME.yaml, or a scenario file (required)\n"
    "  --out CSV             also write one line per tick to CSV\n"
    "  --answered-only       only the ticks the log's coordinator answered with a JOINT_COMMAND\n"
    "                        (realtime logs: it skips states that arrive while it is busy)\n"
    "  --no-repeat-calls     do not repeat the solver calls the log shows repeated (a solver that\n"
    "                        answered a re-sent iterate twice; by default the replay does too)\n"
    "  --max-ticks N         re-solve the first N ticks only\n"
    "  --tolerance TAU       exit 3 unless every tick has a logged command and the max |diff| of\n"
    "                        the torques is at most TAU N m\n"
    "  --quiet               no progress lines on stderr\n"
    "  --help                this text\n"
    "\n"
    "Exit status: 0 done, 1 the log or the scenario cannot be used, 2 bad usage, 3 --tolerance\n"
    "exceeded.\n";

int usage_error(const std::string& what) {
  std::cerr << "concord_resolve: " << what << "\n(concord_resolve --help for usage)\n";
  return 2;
}

bool parse_number(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && std::isfinite(out);
}

}  // namespace

int main(int argc, char** argv) {
  std::string log_path, scenario_arg, csv_path;
  concord::tools::ResolveOptions options;
  double tolerance = -1;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i], value;
    bool has_value = false;
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
      value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
      has_value = true;
    }
    auto next = [&](std::string& out) {
      if (has_value) {
        out = value;
        return true;
      }
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--scenario") {
      if (!next(scenario_arg)) return usage_error("--scenario needs a value");
    } else if (a == "--out") {
      if (!next(csv_path)) return usage_error("--out needs a value");
    } else if (a == "--answered-only") {
      options.select.answered_only = true;
    } else if (a == "--no-repeat-calls") {
      options.repeat_logged_calls = false;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--max-ticks") {
      std::string v;
      double n = 0;
      if (!next(v) || !parse_number(v, n) || n < 1 || n != std::floor(n))
        return usage_error("--max-ticks needs a whole number >= 1");
      options.select.max_ticks = static_cast<std::int64_t>(n);
    } else if (a == "--tolerance") {
      std::string v;
      if (!next(v) || !parse_number(v, tolerance) || tolerance < 0)
        return usage_error("--tolerance needs a number >= 0");
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option " + a);
    } else if (log_path.empty()) {
      log_path = a;
    } else {
      return usage_error("one log only (got " + log_path + " and " + a + ")");
    }
  }
  if (log_path.empty()) return usage_error("no log given");
  if (scenario_arg.empty()) return usage_error("--scenario is required");

  std::string scenario_path = scenario_arg;
  if (!std::filesystem::is_regular_file(scenario_path)) {
    if (scenario_arg.find('/') != std::string::npos ||
        std::filesystem::path(scenario_arg).extension() == ".yaml")
      return usage_error("--scenario " + scenario_arg + ": no such file");
    scenario_path = std::string(CONCORD_CONFIG_DIR) + "/scenarios/" + scenario_arg + ".yaml";
    if (!std::filesystem::is_regular_file(scenario_path))
      return usage_error("--scenario " + scenario_arg + ": no " + scenario_path);
  }

  try {
    const concord::config::Scenario scenario = concord::config::load_scenario(scenario_path);
    concord::tools::LoadOptions load;
    load.keep_iterates = true;
    load.keep_solutions = true;
    const concord::tools::RunLog log = concord::tools::load_run(log_path, load);
    if (!quiet) {
      options.progress = [](std::size_t n, const concord::tools::ResolvedTick& t) {
        if ((n + 1) % 100 != 0) return;
        std::fprintf(stderr,
                     "concord_resolve: %zu ticks (tick %lld, t %.2f s): solve %.2f ms, %d ADMM "
                     "it, torque diff %.2e N m\n",
                     n + 1, static_cast<long long>(t.replay.tick), t.replay.sim_time,
                     1e3 * t.replay.solve_sum, t.replay.admm_iterations, t.tau_max_abs_diff);
      };
    }
    const concord::tools::ResolveReport report =
        concord::tools::resolve_log(log, scenario, options);
    concord::tools::print_report(std::cout, report);
    if (!csv_path.empty()) {
      std::ofstream csv(csv_path);
      if (csv) concord::tools::write_csv(csv, report);
      if (!csv) {
        std::cerr << "concord_resolve: cannot write " << csv_path << "\n";
        return 1;
      }
      std::cout << "csv         " << csv_path << " (" << report.ticks.size() << " ticks)\n";
    }
    if (tolerance >= 0) {
      const bool all = report.ticks_with_command == report.ticks.size();
      const bool ok = all && report.tau_max_abs_diff <= tolerance;
      std::cout << "tolerance   " << (ok ? "met" : "EXCEEDED") << ": max |diff| "
                << report.tau_max_abs_diff << " N m against " << tolerance << " N m"
                << (all ? "" : " (some ticks have no logged command)") << "\n";
      if (!ok) return 3;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "concord_resolve: " << e.what() << "\n";
    return 1;
  }
}

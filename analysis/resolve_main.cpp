// concord_resolve: re-solves the robot states of a recorded run offline with a scenario's
// coordinator and solvers in one process, and compares with the log (docs/replay.md).
#include <cstdio>
#include <iostream>

#include "analysis/resolve.hpp"
#include "common/cli/cli.hpp"

using namespace concord;

int main(int argc, char** argv) {
  analysis::ResolveCommand c;
  std::int64_t run_id = 0;
  bool answered_only = false, no_repeat = false;
  cli::Parser cl("concord_resolve", "LOG --scenario NAME|FILE [options]",
                 "Re-solves the robot states recorded in LOG (each tick once, as the coordinator "
                 "took them) with the\nscenario's coordinator and solvers in this process (the "
                 "processes' rules, without LCM), and sets\nbeside the log: solve times, ADMM and "
                 "Ipopt iterations, the torques against JOINT_COMMAND, and\nhow many iterates and "
                 "answers are bit-identical to the logged ones.");
  cl.positional("LOG", c.log_path, "an lcm-logger log of a concord run")
      .option("--scenario", c.scenario, "NAME|FILE", "config/scenarios/NAME.yaml or a file")
      .require("--scenario")
      .option("--out", c.csv_path, "CSV", "also write one line per tick to CSV")
      .flag("--answered-only", answered_only, "only the ticks the log's coordinator answered")
      .flag("--no-repeat-calls", no_repeat, "do not repeat the solver calls the log repeats")
      .option("--max-ticks", c.options.select.max_ticks, "N", "re-solve the first N ticks only")
      .option("--tolerance", c.tolerance, "TAU", "exit 3 unless every tick's max |diff| <= TAU N m")
      .flag("--quiet", c.quiet, "no progress lines on stderr")
      .option("--run-id", run_id, "N",
              "keep the messages of run N only (default: RUN_DIR/run_id beside the log,\n"
              "else the run id of its first robot state); other runs' are left out")
      .epilog(
          "Exit status: 0 done, 1 the log or the scenario cannot be used, 2 bad usage, 3 "
          "--tolerance exceeded.");
  if (int code = 0; !cli::parse_or_exit(cl, argc, argv, code)) return code;
  if (cl.given("--max-ticks") && c.options.select.max_ticks < 1)
    return std::fprintf(stderr, "concord_resolve: --max-ticks must be >= 1 (see --help)\n"), 2;
  c.options.select.answered_only = answered_only;
  c.options.repeat_logged_calls = !no_repeat;
  if (cl.given("--run-id")) c.run_id = run_id;
  return analysis::run_resolve(c, std::cout, std::cerr);
}

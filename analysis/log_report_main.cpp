// concord_log_report: the timing and tracking report of one run, read offline from its lcm-logger
// log (issue 6): report.txt, and the CSV files tools/plot_run.py draws (docs/running.md).

#include <iostream>
#include <string>

#include "analysis/run_report.hpp"
#include "common/cli/cli.hpp"
#include "common/control/fall.hpp"

int main(int argc, char** argv) {
  concord::analysis::ReportCommand c;
  std::int64_t run_id = 0;
  c.fall_rule = concord::control::to_string({});
  concord::cli::Parser cli("concord_log_report",
                           "LOG --out DIR [--mpc-rate HZ] [--config FILE] [--run-id N]",
                           concord::analysis::kReportFiles);
  cli.positional("LOG", c.log_path, "the lcm-logger log")
      .option("--out", c.out_dir, "DIR", "where to write (required)")
      .option("--mpc-rate", c.mpc_rate, "HZ",
              "the MPC rate whose period is the tick budget (default: from the log,\n"
              "the median sim-time step between MPC ticks; 100 Hz under 2 ticks)")
      .option("--config", c.config_path, "FILE",
              "the run's robot config (e.g. config/aliengo_z1.yaml): with an end-effector\n"
              "frame, the distance of that frame (in the trunk frame) to its target per\n"
              "robot state, reported after the stand phase (from the first tick whose\n"
              "forward velocity reference is not zero; every state if none is); and each\n"
              "triangular spiral, in the world frame against its definition; and a\n"
              "two-foot walk by the definitions of docs/motions.md")
      .option("--fall-rule", c.fall_rule, "H,ROLL,PITCH", concord::control::fall_rule_help())
      .option("--run-id", run_id, "N",
              "keep the messages of run N only (default: RUN_DIR/run_id beside the log,\n"
              "else the run id of its first robot state); other runs' are left out")
      .require("--out")
      .epilog(
          "Exit status: 0 report written, 1 the log cannot be read or DIR cannot be written,\n"
          "2 bad usage.");
  int code = 0;
  if (!concord::cli::parse_or_exit(cli, argc, argv, code)) return code;
  c.mpc_rate_given = cli.given("--mpc-rate");
  if (cli.given("--run-id")) c.run_id = run_id;
  return concord::analysis::run_report(c, std::cerr);
}

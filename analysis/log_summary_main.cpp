// concord_log_summary: what a run did, read offline from its lcm-logger log (docs/running.md).

#include <exception>
#include <stdexcept>
#include <iostream>
#include <string>

#include "analysis/log_reader.hpp"
#include "analysis/run_summary.hpp"
#include "common/cli/cli.hpp"
#include "common/control/fall.hpp"

int main(int argc, char** argv) {
  std::string path;
  bool json = false;
  std::int64_t run_id = 0;
  std::string fall_rule = concord::control::to_string({});
  concord::cli::Parser cli(
      "concord_log_summary", "LOG [--json] [--run-id N]",
      "Reads an lcm-logger log of a concord run (e.g. runs/<run>/lcm.log), decodes every concord\n"
      "channel, and prints: duration; message counts and rates per channel; ticks, commands and\n"
      "ticks without a command (missed); distance walked and mean forward speed; falls (by\n"
      "--fall-rule); tick time median/p90/max (MPC_TIMING); solve time median/p90 per solver\n"
      "(SUBSYSTEM_SOLUTION_*); ADMM iterations, fallbacks and missing\n"
      "answers (ADMM_STATUS); dropped messages. Events that do not decode are counted, not fatal.\n"
      "A log can hold several runs (a replay onto a live bus): one run's messages are summarized.");
  cli.positional("LOG", path, "the lcm-logger log")
      .flag("--json", json, "print the same as one JSON object with flat keys (units in the keys)")
      .option("--fall-rule", fall_rule, "H,ROLL,PITCH", concord::control::fall_rule_help())
      .option("--run-id", run_id, "N",
              "keep the messages of run N only (default: RUN_DIR/run_id beside the log,\n"
              "else the run id of its first robot state); other runs' are left out")
      .epilog("Exit status: 0 summary printed, 1 the log cannot be read, 2 bad usage.");
  int code = 0;
  if (!concord::cli::parse_or_exit(cli, argc, argv, code)) return code;
  concord::control::FallRule fall;
  try {
    fall = concord::control::parse_fall_rule(fall_rule);
  } catch (const std::invalid_argument& e) {
    std::cerr << "concord_log_summary: --fall-rule: " << e.what() << "\n";
    return 2;
  }

  try {
    concord::analysis::LoadOptions options;
    if (cli.given("--run-id")) options.run_id = run_id;
    const auto summary =
        concord::analysis::summarize(concord::analysis::load_run(path, options), fall);
    if (json) {
      concord::analysis::print_json(std::cout, summary);
    } else {
      concord::analysis::print_text(std::cout, summary);
    }
  } catch (const std::exception& e) {
    std::cerr << "concord_log_summary: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

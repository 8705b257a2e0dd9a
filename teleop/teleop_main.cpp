// concord_teleop: drive the robot from the keyboard (thin main: the keys in keymap, the loop in
// teleop_loop). Publishes motion_command_t on MOTION_COMMAND with a dead-man timeout, so the robot
// comes to a stand if this tool stops sending.
#include <cstdio>
#include <stdexcept>

#include "common/cli/cli.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "teleop/keymap.hpp"
#include "teleop/teleop_loop.hpp"

using namespace concord;

int main(int argc, char** argv) {
  std::string url = lcmutil::lcm_url();
  double rate = 20, deadman = 0.5;
  std::int64_t run_id = 0;
  cli::Parser cl("concord_teleop", "[options]",
                 "Reads keys from the terminal and sends the motion command they make on "
                 "MOTION_COMMAND (the\ncoordinator follows it; a stream silent past --deadman "
                 "brings the robot to a stand).\n" +
                     teleop::keys_help());
  cl.option("--lcm-url", url, "URL", "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)")
      .option("--run-id", run_id, "N",
              "the run id of the launch to drive (tools/launch.sh sets it and writes it to\n"
              "RUN_DIR/run_id; the coordinator drops commands of another run; default 0)")
      .option("--rate", rate, "HZ", "commands per second (default 20)")
      .option("--deadman", deadman, "S", "the commands' dead-man timeout (default 0.5)");
  if (int code = 0; !cli::parse_or_exit(cl, argc, argv, code)) return code;
  if (!(rate > 0) || !(deadman > 0))
    return std::fprintf(stderr, "concord_teleop: --rate and --deadman must be > 0\n"), 2;
  try {
    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + url);
    teleop::RawTerminal terminal;
    std::printf("concord_teleop: LCM %s, run id %lld\r\n%s\r\n", url.c_str(),
                static_cast<long long>(run_id), teleop::keys_help().c_str());
    const long sent = teleop::run_teleop(lcm, terminal, rate, deadman, run_id);
    std::printf("\r\nconcord_teleop: sent %ld commands, the last a stop\r\n", sent);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_teleop: %s\n", e.what());
    return 2;
  }
}

#include "teleop/teleop_loop.hpp"

#include <algorithm>
#include <cstdio>

#include "common/clock/clock.hpp"
#include "common/messages/translate.hpp"
#include "concord/lcm/channels.hpp"
#include "teleop/keymap.hpp"

namespace concord::teleop {

long run_teleop(lcm::LCM& lcm, RawTerminal& terminal, double rate, double deadman,
                std::int64_t run_id) {
  control::MotionCommand command;
  command.source = "teleop";
  command.deadman_timeout = deadman;
  concord::motion_command_t msg;
  long seq = 0;
  auto send = [&] {
    messages::to_message(command, 0, msg);
    msg.utime = clock::wall_utime();
    msg.seq = seq++;
    msg.run_id = run_id;
    lcm.publish(channels::MOTION_COMMAND, &msg);
  };
  const auto period = std::chrono::microseconds(static_cast<long>(1e6 / rate));
  auto next = clock::Steady::now();
  for (bool quit = false; !quit && !terminal.closed();) {
    const int wait = static_cast<int>(1000 * std::max(0.0, -clock::seconds_since(next)));
    const int key = terminal.read_key(wait);
    const KeyResult r = key < 0 ? KeyResult::kIgnored : apply_key(static_cast<char>(key), command);
    quit = r == KeyResult::kQuit;
    if (r == KeyResult::kChanged) std::printf("\r%s\033[K", describe(command).c_str());
    if (r == KeyResult::kChanged || clock::seconds_since(next) >= 0) {
      send();  // at once on a change, else at the rate (the dead-man's heartbeat)
      next = clock::Steady::now() + period;
    }
    std::fflush(stdout);
  }
  apply_key(' ', command);  // leave the robot standing
  send();
  return seq;
}

}  // namespace concord::teleop

#include "teleop/terminal.hpp"

#include <poll.h>
#include <unistd.h>

#include <stdexcept>

namespace concord::teleop {

RawTerminal::RawTerminal() {
  if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved_) != 0)
    throw std::runtime_error("stdin is not a terminal: run it in a terminal (it reads keys)");
  termios raw = saved_;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO | ISIG));  // Ctrl-C arrives as a key
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  tcsetattr(STDIN_FILENO, TCSANOW, &raw);
}

RawTerminal::~RawTerminal() { tcsetattr(STDIN_FILENO, TCSANOW, &saved_); }

int RawTerminal::read_key(int timeout_ms) {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0) return -1;
  unsigned char c = 0;
  const ssize_t n = read(STDIN_FILENO, &c, 1);
  if (n <= 0) {
    closed_ = (p.revents & (POLLHUP | POLLERR)) != 0 || n == 0;
    return -1;
  }
  return c;
}

}  // namespace concord::teleop

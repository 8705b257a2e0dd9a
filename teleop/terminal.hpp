#pragma once
// The controlling terminal in raw mode (no line buffering, no echo) for as long as this object
// lives; keys are read one at a time with a timeout.

#include <termios.h>

namespace concord::teleop {

class RawTerminal {
 public:
  /// Switches stdin to raw mode; throws std::runtime_error when stdin is not a terminal.
  RawTerminal();
  ~RawTerminal();  ///< restores the terminal as it was
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  /// The next key, or -1 when none came within timeout_ms (or stdin closed: then closed() is true).
  int read_key(int timeout_ms);
  bool closed() const { return closed_; }

 private:
  termios saved_{};
  bool closed_ = false;
};

}  // namespace concord::teleop

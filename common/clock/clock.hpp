#pragma once
// The clocks every process reads, in one place: the steady clock for durations, the wall clock for
// message utimes, and the process's CPU time.

#include <chrono>
#include <cstdint>
#include <ctime>

namespace concord::clock {

using Steady = std::chrono::steady_clock;

/// Seconds elapsed on the steady clock since t0.
inline double seconds_since(Steady::time_point t0) {
  return std::chrono::duration<double>(Steady::now() - t0).count();
}

/// Microseconds since the Unix epoch: the utime of a message published now.
inline std::int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// CPU time of this process (all its threads), s: what it computed, without the time it waited
/// for a core (several processes on fewer cores).
inline double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace concord::clock

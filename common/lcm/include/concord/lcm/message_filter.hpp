#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "concord/lcm/validate.hpp"

namespace concord::lcmutil {

/// What to do with a received message.
enum class Verdict {
  kOk,       ///< newer than anything accepted before on its stream, and valid: use it
  kStale,    ///< seq <= the last accepted seq of its stream (a duplicate or out of order): drop it
  kInvalid,  ///< could not be decoded or failed validation: drop it
};

/// "ok", "stale" or "invalid".
const char* to_string(Verdict verdict);

/// Counters of one stream.
struct StreamCounts {
  std::uint64_t ok = 0;
  std::uint64_t stale = 0;
  std::uint64_t invalid = 0;
  std::uint64_t restarts = 0;  ///< seq 0 after a later seq: the publisher restarted (accepted)
  std::uint64_t jumps = 0;     ///< of the stale ones: far ahead, not (yet) a persistent jump
  std::optional<std::int64_t> jump_candidate;  ///< the last far-ahead seq
  int jump_run = 0;                      ///< consecutive far-ahead messages continuing one another
  std::optional<std::int64_t> last_seq;  ///< seq of the last accepted message, if any
  std::string last_error;                ///< why the last invalid message was dropped
};

/// Counts and classifies received messages per stream, so that a process can "count and drop"
/// stale or invalid messages instead of applying them.
///
/// A stream is normally one channel (each solver has its own: channels::admm_iterate(name) and
/// channels::subsystem_solution(name)); should several publishers with their own sequence numbers
/// ever share a channel, use one key per publisher, e.g. the channel and the publisher's name. Only
/// accepted messages move a stream's last seq: an invalid message, or a stale one, never makes
/// later messages look stale. Not thread-safe; LCM handlers run on the thread that calls handle().
class MessageFilter {
 public:
  static constexpr std::int64_t kMaxJump = 1000;
  static constexpr int kJumpPersistence = 3;

  /// Classifies one decoded message of stream `key` with sequence number seq, given the result of
  /// validating it (std::nullopt: valid), and counts it. Invalid takes precedence over stale. A seq
  /// of 0 after a later one is a restarted publisher: accepted and counted in `restarts`. A seq
  /// more than kMaxJump beyond the last accepted one is stale (counted in `jumps`) until
  /// kJumpPersistence such messages in a row continue one another (seq, seq + 1, ...): one forged
  /// or stray message never locks the stream out.
  Verdict classify(std::string_view key, std::int64_t seq,
                   const std::optional<std::string>& validation_error);

  /// Validates msg (see find_error()) and classifies it: the usual call in a handler,
  ///   if (filter.check(channels::ROBOT_STATE, msg, nj) != Verdict::kOk) return;
  template <class Msg, class... Expected>
  Verdict check(std::string_view key, const Msg& msg, Expected... expected) {
    return classify(key, msg.seq, find_error(msg, expected...));
  }

  /// Counts a message of stream `key` that could not be decoded (error: what decode() returned).
  Verdict reject(std::string_view key, std::string error);

  /// Counters of stream `key` (all zero for a stream never seen).
  const StreamCounts& counts(std::string_view key) const;

  /// Sum over all streams of the messages accepted, and of those dropped (stale or invalid).
  std::uint64_t total_ok() const;
  std::uint64_t total_dropped() const;

  /// Forgets the last seq of stream `key` (keeping its counters), so that a publisher that
  /// restarted its sequence numbers is heard again.
  void reset_seq(std::string_view key);

 private:
  StreamCounts& stream(std::string_view key);

  std::map<std::string, StreamCounts, std::less<>> streams_;
};

}  // namespace concord::lcmutil

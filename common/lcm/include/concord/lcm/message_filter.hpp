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
  kForeign,  ///< of another run (its run_id is not the filter's): drop it
};

/// "ok", "stale", "invalid" or "foreign".
const char* to_string(Verdict verdict);

/// Counters of one stream.
struct StreamCounts {
  std::uint64_t ok = 0;
  std::uint64_t stale = 0;
  std::uint64_t invalid = 0;
  std::uint64_t foreign = 0;   ///< of another run: dropped before the seq rules
  std::uint64_t restarts = 0;  ///< seq 0 after a later seq: the publisher restarted (accepted)
  std::uint64_t jumps = 0;     ///< of the stale ones: far ahead, not (yet) a persistent jump
  std::optional<std::int64_t> jump_candidate;  ///< the last far-ahead seq
  int jump_run = 0;                      ///< consecutive far-ahead messages continuing one another
  std::optional<std::int64_t> last_seq;  ///< seq of the last accepted message, if any
  std::string last_error;                ///< why the last invalid message was dropped
  std::int64_t last_foreign_run_id = 0;  ///< the run id of the last foreign message
};

/// Counts and classifies received messages per stream, so that a process can "count and drop"
/// stale or invalid messages instead of applying them.
///
/// A stream is normally one channel (each solver has its own: channels::admm_iterate(name) and
/// channels::subsystem_solution(name)); should several publishers with their own sequence numbers
/// ever share a channel, use one key per publisher, e.g. the channel and the publisher's name. Only
/// accepted messages move a stream's last seq: an invalid message, or a stale one, never makes
/// later messages look stale. Not thread-safe; LCM handlers run on the thread that calls handle().
///
/// Every message carries its launch's run id (tools/launch.sh draws one per launch): a message of
/// another run (a replayed log, another launch on the same URL) is foreign, dropped before any seq
/// rule, so that its sequence numbers (a replay starts at 0 again) never move a stream.
class MessageFilter {
 public:
  static constexpr std::int64_t kMaxJump = 1000;
  static constexpr int kJumpPersistence = 3;

  /// A filter that accepts the messages of run run_id only (0: the processes' default, started
  /// without --run-id).
  explicit MessageFilter(std::int64_t run_id = 0) : run_id_(run_id) {}

  /// The run id the filter accepts; set_run_id() changes it (the streams' seqs are kept).
  std::int64_t run_id() const { return run_id_; }
  void set_run_id(std::int64_t run_id) { run_id_ = run_id; }

  /// Classifies one decoded message of stream `key` with run id run_id and sequence number seq,
  /// given the result of validating it (std::nullopt: valid), and counts it. A run id other than
  /// run_id() is foreign (counted in `foreign`), whatever else is wrong with the message: it
  /// never moves the stream's seq. Invalid takes precedence over stale. A seq of 0 after a later
  /// one is a restarted publisher of this run: accepted and counted in `restarts`. A seq more than
  /// kMaxJump beyond the last accepted one is stale (counted in `jumps`) until kJumpPersistence
  /// such messages in a row continue one another (seq, seq + 1, ...): one forged or stray message
  /// never locks the stream out.
  Verdict classify(std::string_view key, std::int64_t run_id, std::int64_t seq,
                   const std::optional<std::string>& validation_error);

  /// Validates msg (see find_error()) and classifies it by msg.run_id and msg.seq: the usual call
  /// in a handler,
  ///   if (filter.check(channels::ROBOT_STATE, msg, nj) != Verdict::kOk) return;
  /// A foreign message is not validated.
  template <class Msg, class... Expected>
  Verdict check(std::string_view key, const Msg& msg, Expected... expected) {
    if (msg.run_id != run_id_) return classify(key, msg.run_id, msg.seq, std::nullopt);
    return classify(key, msg.run_id, msg.seq, find_error(msg, expected...));
  }

  /// Counts a message of stream `key` that could not be decoded (error: what decode() returned).
  Verdict reject(std::string_view key, std::string error);

  /// Counters of stream `key` (all zero for a stream never seen).
  const StreamCounts& counts(std::string_view key) const;

  /// Sum over all streams of the messages accepted, of those dropped (stale, invalid or
  /// foreign), and of the foreign ones alone.
  std::uint64_t total_ok() const;
  std::uint64_t total_dropped() const;
  std::uint64_t total_foreign() const;

  /// Forgets the last seq of stream `key` (keeping its counters), so that a publisher that
  /// restarted its sequence numbers is heard again.
  void reset_seq(std::string_view key);

 private:
  StreamCounts& stream(std::string_view key);

  std::int64_t run_id_;
  std::map<std::string, StreamCounts, std::less<>> streams_;
};

}  // namespace concord::lcmutil

#include "concord/lcm/message_filter.hpp"

#include <utility>

namespace concord::lcmutil {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::kOk:
      return "ok";
    case Verdict::kStale:
      return "stale";
    case Verdict::kInvalid:
      return "invalid";
    case Verdict::kForeign:
      return "foreign";
  }
  return "unknown";
}

StreamCounts& MessageFilter::stream(std::string_view key) {
  auto it = streams_.find(key);
  if (it == streams_.end()) {
    it = streams_.emplace(std::string(key), StreamCounts{}).first;
  }
  return it->second;
}

Verdict MessageFilter::classify(std::string_view key, std::int64_t run_id, std::int64_t seq,
                                const std::optional<std::string>& validation_error) {
  StreamCounts& s = stream(key);
  if (run_id != run_id_) {
    // Another run's message (a replayed log restarts its streams at seq 0, which the restart
    // rule below would take for this run's publisher restarting): never let it near the seqs.
    ++s.foreign;
    s.last_foreign_run_id = run_id;
    return Verdict::kForeign;
  }
  if (validation_error) {
    ++s.invalid;
    s.last_error = *validation_error;
    return Verdict::kInvalid;
  }
  if (s.last_seq && seq > *s.last_seq + kMaxJump) {
    // Far ahead: one such message (forged, or from another run) must not lock the stream out;
    // a publisher that really jumped is heard once kJumpPersistence messages continue the jump.
    if (s.jump_candidate && seq == *s.jump_candidate + 1) {
      ++s.jump_run;
    } else {
      s.jump_run = 1;
    }
    s.jump_candidate = seq;
    if (s.jump_run < kJumpPersistence) {
      ++s.jumps;
      ++s.stale;
      return Verdict::kStale;
    }
    s.jump_candidate.reset();
    s.jump_run = 0;
    ++s.ok;
    s.last_seq = seq;
    return Verdict::kOk;
  }
  if (s.last_seq && seq <= *s.last_seq) {
    // seq 0 after a later one: the publisher restarted (every concord publisher counts from 0);
    // hear it again instead of dropping it forever.
    if (seq == 0 && *s.last_seq > 0) {
      ++s.restarts;
      ++s.ok;
      s.last_seq = seq;
      return Verdict::kOk;
    }
    ++s.stale;
    return Verdict::kStale;
  }
  ++s.ok;
  s.last_seq = seq;
  return Verdict::kOk;
}

Verdict MessageFilter::reject(std::string_view key, std::string error) {
  StreamCounts& s = stream(key);
  ++s.invalid;
  s.last_error = std::move(error);
  return Verdict::kInvalid;
}

const StreamCounts& MessageFilter::counts(std::string_view key) const {
  static const StreamCounts kNone{};
  const auto it = streams_.find(key);
  return it == streams_.end() ? kNone : it->second;
}

std::uint64_t MessageFilter::total_ok() const {
  std::uint64_t total = 0;
  for (const auto& entry : streams_) {
    total += entry.second.ok;
  }
  return total;
}

std::uint64_t MessageFilter::total_dropped() const {
  std::uint64_t total = 0;
  for (const auto& entry : streams_) {
    total += entry.second.stale + entry.second.invalid + entry.second.foreign;
  }
  return total;
}

std::uint64_t MessageFilter::total_foreign() const {
  std::uint64_t total = 0;
  for (const auto& entry : streams_) total += entry.second.foreign;
  return total;
}

void MessageFilter::reset_seq(std::string_view key) {
  const auto it = streams_.find(key);
  if (it != streams_.end()) {
    it->second.last_seq.reset();
  }
}

}  // namespace concord::lcmutil

#pragma once
// What every receiver does first with a message: decode it (decode(), never throws), validate it
// against the receiver's sizes (find_error()) and classify it by run id and sequence number
// (MessageFilter, which counts it). The handler then only says what a drop means to it and uses
// the message; Throttle says which of a flood of drops it tells.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "concord/lcm/decode.hpp"
#include "concord/lcm/message_filter.hpp"

namespace concord::lcmutil {

/// What became of a received message.
struct Receipt {
  Verdict verdict = Verdict::kOk;
  bool undecodable = false;  ///< decode() failed (the verdict is kInvalid)
  /// Why an invalid message was dropped: decode()'s error or the first faulty field.
  std::string error;
  /// The seq of the last message accepted on the stream before this one (for a stale one's line).
  std::optional<std::int64_t> last_seq;
  bool ok() const { return verdict == Verdict::kOk; }
};

/// Decodes data (size bytes) into msg, validates it against the receiver's expected sizes and
/// classifies it on stream `key` of filter (MessageFilter::reject or check: counted there). msg
/// holds the message when the receipt is ok(); otherwise it may hold anything.
template <class Msg, class... Expected>
Receipt receive(MessageFilter& filter, const std::string& key, const void* data, std::size_t size,
                Msg& msg, Expected... expected) {
  Receipt r;
  r.last_seq = filter.counts(key).last_seq;
  if (auto err = decode(data, static_cast<int>(size), msg)) {
    filter.reject(key, *err);
    r.verdict = Verdict::kInvalid;
    r.undecodable = true;
    r.error = *err;
    return r;
  }
  r.verdict = filter.check(key, msg, expected...);
  if (r.verdict == Verdict::kInvalid) r.error = filter.counts(key).last_error;
  return r;
}

/// Which lines of a flood a receiver tells (the n-th drop, counting from 1): the first `first`
/// one by one, then every `every`-th (0: none after the first ones), so that a flood of bad
/// messages does not flood the log.
struct Throttle {
  std::uint64_t first = 10;
  std::uint64_t every = 100;
  bool tells(std::uint64_t n) const { return n <= first || (every > 0 && n % every == 0); }
  /// Whether the n-th is the last told one by one (its line may say what comes next).
  bool last_one_by_one(std::uint64_t n) const { return n == first; }
};

}  // namespace concord::lcmutil

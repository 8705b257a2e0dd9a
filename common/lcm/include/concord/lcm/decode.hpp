#pragma once

#include <cstdint>
#include <exception>
#include <optional>
#include <string>

namespace concord::lcmutil {

/// While it lives, single allocations on this thread above 1 MiB plus 64 bytes per message byte
/// (at most 1 GiB) throw std::bad_alloc: the guard against corrupt array counts that overflow the
/// generated code's bounds check (src/decode_guard.cpp). decode() sets it up itself.
class DecodeAllocationCap {
 public:
  explicit DecodeAllocationCap(int message_bytes);
  ~DecodeAllocationCap();
  DecodeAllocationCap(const DecodeAllocationCap&) = delete;
  DecodeAllocationCap& operator=(const DecodeAllocationCap&) = delete;
};

/// Calls of operator new in this program so far (for tests that check a path allocates nothing).
std::uint64_t allocation_count();

/// Decodes an LCM message of type Msg from the size bytes at data into msg.
///
/// Returns std::nullopt on success, otherwise a message naming the type and the reason: a wrong
/// fingerprint (another type), a truncated buffer, trailing bytes, or a corrupt array count. Never
/// throws. Use it in raw subscriptions (handler taking only the lcm::ReceiveBuffer) instead of
/// LCM's typed subscriptions, which print a decode error to stderr and drop the message uncounted,
/// and which let the std::length_error of a negative array count escape through LCM's C callback.
/// msg is unspecified after a failure. Quirks of the code lcm-gen 1.3.1 generates: an array whose
/// count decodes as 0 keeps its previous contents (find_error() then reports the size mismatch),
/// and a corrupt but positive count is allocated before the buffer is found too short.
template <class Msg>
std::optional<std::string> decode(const void* data, int size, Msg& msg) {
  int decoded = 0;
  try {
    const DecodeAllocationCap cap(size);
    decoded = msg.decode(data, 0, size);
  } catch (const std::exception& e) {
    return std::string(Msg::getTypeName()) + ": corrupt message (" + e.what() + ")";
  }
  if (decoded < 0) {
    return std::string(Msg::getTypeName()) + ": cannot decode " + std::to_string(size) +
           " bytes (wrong type or truncated)";
  }
  if (decoded != size) {
    return std::string(Msg::getTypeName()) + ": decoded " + std::to_string(decoded) + " of " +
           std::to_string(size) + " bytes";
  }
  return std::nullopt;
}

}  // namespace concord::lcmutil

#pragma once

/// @file
/// The message decoding path of concord's receivers, as a fuzz target: each input (the bytes of
/// one datagram: fingerprint and fields) goes to every receiver of every message type, which
/// decodes it with lcmutil::decode, validates it with find_error() for the sizes that receiver
/// expects and classifies it with its MessageFilter, as the nodes do. The receivers, and what is
/// checked of what they accept, are listed in decode_target.cpp.
///
/// Used by fuzz_decode.cpp (seeded mutation, built with the project's compiler) and by
/// libfuzzer_target.cpp (libFuzzer's entry point, built when the compiler is clang).

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace concord::fuzz {

/// What the receivers of one message type made of the inputs so far.
struct TypeTally {
  /// Inputs with another type's fingerprint (or too short for one): undecodable by design.
  std::uint64_t other_type = 0;
  // Of the inputs with this type's fingerprint:
  std::map<std::string, std::uint64_t> verdicts;  ///< lcmutil::to_string(verdict) -> count
  std::uint64_t undecodable = 0;                  ///< lcmutil::decode reported an error
  std::uint64_t rejected = 0;                     ///< decoded, but find_error() reported one
  std::uint64_t validated = 0;  ///< decoded and passed find_error(): the checks below ran
};

/// What one input did.
struct Outcome {
  /// The first property broken (what receiver, what was wrong), if any: an exception out of
  /// decode(), find_error() or the filter; a verdict that disagrees with find_error(); or a
  /// message that passed find_error() with a count that disagrees with its array (or with the
  /// receiver's sizes), a NaN or infinity, or an encoding that does not round-trip.
  std::optional<std::string> failure;
  /// What each receiver said of an input with its type's fingerprint: its verdict and the kind of
  /// error (e.g. "coordinator (quadruped) invalid: robot_state_t.q has # entries"). A new one
  /// marks an input worth mutating further.
  std::vector<std::string> features;
};

class Receiver;

/// Every receiver of every concord message type, each with its own filter.
class DecodeTarget {
 public:
  DecodeTarget();
  ~DecodeTarget();
  DecodeTarget(const DecodeTarget&) = delete;
  DecodeTarget& operator=(const DecodeTarget&) = delete;

  /// Delivers the size bytes at data to every receiver. features are collected only when
  /// collect_features is true (the libFuzzer entry point does without).
  Outcome feed(const std::uint8_t* data, std::size_t size, bool collect_features);

  /// Per message type (its getTypeName()), summed over its receivers.
  const std::map<std::string, TypeTally>& tallies() const { return tallies_; }

  /// One line per receiver: its name, channel and the sizes it expects.
  std::vector<std::string> describe() const;

 private:
  std::map<std::string, TypeTally> tallies_;
  std::vector<std::unique_ptr<Receiver>> receivers_;
};

/// A valid encoded message: the fingerprint and the fields, as lcm::LCM::publish sends them.
struct Seed {
  std::string type;  ///< getTypeName()
  std::string what;  ///< e.g. "12 joints, 4 feet"
  std::vector<std::uint8_t> bytes;
  /// Offsets of the int32 fields that count something: every array count and every string's
  /// length prefix.
  std::vector<std::size_t> counts;
  std::size_t seq_offset = 0;  ///< offset of the int64 seq
};

/// Valid messages of every type, encoded, at the sizes the configs use: the quadruped (12 joints,
/// 4 feet, nq 19, nv 18) and the robot with the arm (18 joints, nq 25, nv 24), the horizon of
/// config/aliengo*.yaml (15 intervals, so 16 stages), the subsystems' joints (6, 12, 18). Fixed
/// contents (a fixed seed); each seed is checked to pass find_error() at its own sizes.
std::vector<Seed> make_seeds();

}  // namespace concord::fuzz

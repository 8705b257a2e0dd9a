// Encode/decode of the concord LCM messages: exact round trips, and failures (not crashes) on bad
// buffers.

#include <cstdint>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "concord/lcm/decode.hpp"
#include "message_compare.hpp"
#include "message_samples.hpp"

namespace concord::test {
namespace {

template <class Msg>
std::vector<std::uint8_t> encode(const Msg& msg) {
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(msg.getEncodedSize()));
  const int n = msg.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  EXPECT_EQ(n, static_cast<int>(buffer.size()));
  return buffer;
}

TEST(LcmMessages, RobotStateRoundTrip) {
  std::mt19937_64 rng(20240601);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    const concord::robot_state_t sent = random_robot_state(rng, trial % 20, trial % 5);
    const std::vector<std::uint8_t> buffer = encode(sent);
    concord::robot_state_t received;
    ASSERT_EQ(received.decode(buffer.data(), 0, static_cast<int>(buffer.size())),
              static_cast<int>(buffer.size()));
    expect_same(sent, received);
  }
}

TEST(LcmMessages, JointCommandRoundTrip) {
  std::mt19937_64 rng(20240602);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    const concord::joint_command_t sent = random_joint_command(rng, trial % 20);
    const std::vector<std::uint8_t> buffer = encode(sent);
    concord::joint_command_t received;
    ASSERT_EQ(received.decode(buffer.data(), 0, static_cast<int>(buffer.size())),
              static_cast<int>(buffer.size()));
    expect_same(sent, received);
  }
}

// Encodes sent, decodes into a fresh message (twice: with the generated decode() and with the
// helper) and expects every field equal.
template <class Msg>
void expect_round_trip(const Msg& sent) {
  const std::vector<std::uint8_t> buffer = encode(sent);
  Msg received;
  ASSERT_EQ(received.decode(buffer.data(), 0, static_cast<int>(buffer.size())),
            static_cast<int>(buffer.size()));
  expect_same(sent, received);
  Msg helper;
  ASSERT_EQ(lcmutil::decode(buffer.data(), static_cast<int>(buffer.size()), helper), std::nullopt);
  expect_same(sent, helper);
}

TEST(LcmMessages, AdmmIterateRoundTrip) {
  std::mt19937_64 rng(20240611);
  expect_round_trip(random_admm_iterate(rng));  // realistic sizes
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    // Every count 0 at some point, so the nested arrays' empty rows round-trip too.
    expect_round_trip(random_admm_iterate(rng, trial % 17, trial % 26, trial % 25, trial % 5));
  }
}

TEST(LcmMessages, SubsystemSolutionRoundTrip) {
  std::mt19937_64 rng(20240612);
  expect_round_trip(random_subsystem_solution(rng));
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    expect_round_trip(random_subsystem_solution(rng, trial % 17, trial % 19));
  }
}

TEST(LcmMessages, AdmmStatusRoundTrip) {
  std::mt19937_64 rng(20240613);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    expect_round_trip(random_admm_status(rng, trial % 5, trial % 11));
  }
}

TEST(LcmMessages, MpcTimingRoundTrip) {
  std::mt19937_64 rng(20240614);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    expect_round_trip(random_mpc_timing(rng, trial % 5, trial % 11));
  }
}

TEST(LcmMessages, SimControlRoundTrip) {
  std::mt19937_64 rng(20240615);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    expect_round_trip(random_sim_control(rng));
  }
}

// docs/benchmarks.md: LCM loopback delivers messages up to 32 KB in ~35-55 us; above ~64 KB most
// are dropped. The two per-iteration messages, at the realistic sizes (and with the arm: 25/24/18).
TEST(LcmMessages, PerIterationMessagesStayUnder32KB) {
  constexpr int kLimit = 32 * 1024;
  std::mt19937_64 rng(20240616);
  concord::admm_iterate_t iterate = random_admm_iterate(rng);
  iterate.subsystem = "front";
  concord::admm_iterate_t iterate_arm = random_admm_iterate(rng, kSampleStages, 25, 24);
  iterate_arm.subsystem = "whole";
  concord::subsystem_solution_t solution = random_subsystem_solution(rng);
  solution.subsystem = "front";
  concord::subsystem_solution_t solution_arm = random_subsystem_solution(rng, kSampleStages, 18);
  solution_arm.subsystem = "whole";
  // getEncodedSize() includes the 8-byte fingerprint: it is the datagram's payload.
  const int sizes[] = {iterate.getEncodedSize(), iterate_arm.getEncodedSize(),
                       solution.getEncodedSize(), solution_arm.getEncodedSize()};
  EXPECT_EQ(static_cast<int>(encode(iterate).size()), sizes[0]);
  EXPECT_EQ(static_cast<int>(encode(solution).size()), sizes[2]);
  std::cout << "encoded sizes, " << kSampleStages << " stages and " << kSampleFeet << " feet:\n"
            << "  admm_iterate_t       " << sizes[0] << " B (nq " << kSampleQ << ", nv " << kSampleV
            << "), " << sizes[1] << " B (with the arm: nq 25, nv 24)\n"
            << "  subsystem_solution_t " << sizes[2] << " B (" << kSampleJoints << " joints), "
            << sizes[3] << " B (18 joints)" << std::endl;
  ::testing::Test::RecordProperty("admm_iterate_t_bytes", sizes[0]);
  ::testing::Test::RecordProperty("subsystem_solution_t_bytes", sizes[2]);
  for (int size : sizes) {
    EXPECT_LT(size, kLimit);
  }
}

TEST(LcmMessages, DecodeHelperRoundTrip) {
  std::mt19937_64 rng(20240603);
  const concord::robot_state_t sent = random_robot_state(rng, 12, 4);
  const std::vector<std::uint8_t> buffer = encode(sent);
  concord::robot_state_t received;
  EXPECT_EQ(lcmutil::decode(buffer.data(), static_cast<int>(buffer.size()), received),
            std::nullopt);
  expect_same(sent, received);
}

TEST(LcmMessages, TruncatedBufferFailsToDecode) {
  std::mt19937_64 rng(20240604);
  const std::vector<std::uint8_t> state = encode(random_robot_state(rng, 12, 4));
  const std::vector<std::uint8_t> command = encode(random_joint_command(rng, 12));
  // Every strict prefix: the generated decode returns < 0, and so never reads past maxlen.
  for (std::size_t n = 0; n < state.size(); ++n) {
    concord::robot_state_t msg;
    EXPECT_LT(msg.decode(state.data(), 0, static_cast<int>(n)), 0) << n;
    EXPECT_NE(lcmutil::decode(state.data(), static_cast<int>(n), msg), std::nullopt) << n;
  }
  for (std::size_t n = 0; n < command.size(); ++n) {
    concord::joint_command_t msg;
    EXPECT_LT(msg.decode(command.data(), 0, static_cast<int>(n)), 0) << n;
    EXPECT_NE(lcmutil::decode(command.data(), static_cast<int>(n), msg), std::nullopt) << n;
  }
}

// The same for the new types, whose nested arrays and strings have their own length checks.
template <class Msg>
void expect_every_prefix_fails(const Msg& sent) {
  const std::vector<std::uint8_t> buffer = encode(sent);
  for (std::size_t n = 0; n < buffer.size(); ++n) {
    Msg msg;
    ASSERT_NE(lcmutil::decode(buffer.data(), static_cast<int>(n), msg), std::nullopt) << n;
  }
}

TEST(LcmMessages, TruncatedBufferFailsToDecodeEveryType) {
  std::mt19937_64 rng(20240607);
  expect_every_prefix_fails(random_admm_iterate(rng));
  expect_every_prefix_fails(random_subsystem_solution(rng));
  expect_every_prefix_fails(random_admm_status(rng));
  expect_every_prefix_fails(random_mpc_timing(rng));
  expect_every_prefix_fails(random_sim_control(rng));
}

TEST(LcmMessages, OtherTypeFailsToDecode) {
  std::mt19937_64 rng(20240605);
  const std::vector<std::uint8_t> state = encode(random_robot_state(rng, 12, 4));
  concord::joint_command_t command;
  EXPECT_LT(command.decode(state.data(), 0, static_cast<int>(state.size())), 0);
  const auto error = lcmutil::decode(state.data(), static_cast<int>(state.size()), command);
  ASSERT_NE(error, std::nullopt);
  EXPECT_NE(error->find("joint_command_t"), std::string::npos) << *error;
}

TEST(LcmMessages, TrailingBytesAreAnError) {
  std::mt19937_64 rng(20240606);
  std::vector<std::uint8_t> buffer = encode(random_joint_command(rng, 12));
  buffer.push_back(0);
  concord::joint_command_t msg;
  const auto error = lcmutil::decode(buffer.data(), static_cast<int>(buffer.size()), msg);
  ASSERT_NE(error, std::nullopt);
  EXPECT_NE(error->find("decoded"), std::string::npos) << *error;
}

// A corrupt (here negative) array count: LCM 1.3.1's generated decode() calls std::vector::resize
// with it, which throws std::length_error. The helper reports it instead. (A publisher cannot send
// this: with a negative count getEncodedSize() is negative too.)
TEST(LcmMessages, NegativeCountIsReportedNotThrown) {
  concord::joint_command_t sent{};
  sent.num_joints = 0;
  std::vector<std::uint8_t> buffer = encode(sent);
  // Big-endian int32 num_joints after the 8-byte fingerprint and utime, seq, run_id, tick.
  constexpr std::size_t kNumJointsOffset = 8 + 4 * 8;
  ASSERT_GE(buffer.size(), kNumJointsOffset + 4);
  for (std::size_t i = 0; i < 4; ++i) {
    buffer[kNumJointsOffset + i] = 0xff;  // -1
  }
  concord::joint_command_t msg;
  EXPECT_THROW(msg.decode(buffer.data(), 0, static_cast<int>(buffer.size())), std::length_error);
  const auto error = lcmutil::decode(buffer.data(), static_cast<int>(buffer.size()), msg);
  ASSERT_NE(error, std::nullopt);
  EXPECT_NE(error->find("corrupt"), std::string::npos) << *error;
}

TEST(LcmMessages, ConstantsAreUsableAsValues) {
  // --cpp-std c++11 makes them static constexpr, which C++17 makes inline: odr-use links.
  const std::int8_t& normal = concord::joint_command_t::MODE_NORMAL;
  EXPECT_EQ(normal, 0);
  EXPECT_EQ(concord::joint_command_t::MODE_DAMPING, 1);
}

}  // namespace
}  // namespace concord::test

namespace concord::test {
namespace {

// One datagram with a corrupt array count must not take a process down: lcm-gen's bounds check
// overflows for counts of 2^31 / sizeof(T) and more, so decode() caps allocations while decoding.
TEST(Decode, HugeCorruptCountIsRejectedNotACrash) {
  concord::subsystem_solution_t msg;
  msg.subsystem = "whole";
  msg.num_stages = 0;
  msg.num_intervals = 0;
  msg.num_joints = 0;
  std::vector<uint8_t> buf(msg.getEncodedSize());
  ASSERT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  // num_joints is the last int32 before its (empty) arrays: overwrite it with 0x20000000.
  const std::size_t at = buf.size() - 4;
  buf[at] = 0x20;
  buf[at + 1] = buf[at + 2] = buf[at + 3] = 0;
  concord::subsystem_solution_t out;
  const auto error = lcmutil::decode(buf.data(), static_cast<int>(buf.size()), out);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("subsystem_solution_t"), std::string::npos) << *error;
}

}  // namespace
}  // namespace concord::test

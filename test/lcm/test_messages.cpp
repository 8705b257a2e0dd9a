// Encode/decode of the concord LCM messages: exact round trips, and failures (not crashes) on bad
// buffers.

#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "concord/lcm/decode.hpp"
#include "message_samples.hpp"

namespace concord::test {
namespace {

void expect_same(const concord::robot_state_t& a, const concord::robot_state_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.sim_time, b.sim_time);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.base_position[i], b.base_position[i]) << i;
    EXPECT_EQ(a.base_linear_velocity[i], b.base_linear_velocity[i]) << i;
    EXPECT_EQ(a.base_angular_velocity[i], b.base_angular_velocity[i]) << i;
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.base_quaternion[i], b.base_quaternion[i]) << i;
  }
  EXPECT_EQ(a.num_joints, b.num_joints);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.num_feet, b.num_feet);
  EXPECT_EQ(a.contact, b.contact);
}

void expect_same(const concord::joint_command_t& a, const concord::joint_command_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.num_joints, b.num_joints);
  EXPECT_EQ(a.tau_ff, b.tau_ff);
  EXPECT_EQ(a.q_des, b.q_des);
  EXPECT_EQ(a.v_des, b.v_des);
  EXPECT_EQ(a.kp, b.kp);
  EXPECT_EQ(a.kd, b.kd);
  EXPECT_EQ(a.mode, b.mode);
}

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
  // Big-endian int32 num_joints after the 8-byte fingerprint and utime, seq, tick.
  constexpr std::size_t kNumJointsOffset = 8 + 3 * 8;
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

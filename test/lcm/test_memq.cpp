// Publish/subscribe through lcm::LCM on memq:// (LCM's in-process queue), the way the processes use
// it: a raw subscription, decode(), then the MessageFilter. Also the LCM URL helper.

#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "concord/lcm/message_filter.hpp"
#include "message_samples.hpp"

namespace concord::test {
namespace {

constexpr int kJoints = 12;
constexpr int kTimeoutMs = 2000;  // a bound on a wait, never a pass condition

// Receives JOINT_COMMAND the way a process would: decode, then count and drop.
class CommandReceiver {
 public:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    concord::joint_command_t msg;
    if (auto error = lcmutil::decode(rbuf->data, static_cast<int>(rbuf->data_size), msg)) {
      filter_.reject(channel, *error);
      return;
    }
    if (filter_.check(channel, msg, kJoints) != lcmutil::Verdict::kOk) {
      return;
    }
    accepted_.push_back(msg);
  }

  lcmutil::MessageFilter filter_;
  std::vector<concord::joint_command_t> accepted_;
};

TEST(LcmMemq, PublishSubscribeOneMessage) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  CommandReceiver receiver;
  lcm::Subscription* subscription =
      lcm.subscribe(channels::JOINT_COMMAND, &CommandReceiver::on_message, &receiver);
  ASSERT_NE(subscription, nullptr);

  std::mt19937_64 rng(31);
  const concord::joint_command_t sent = random_joint_command(rng, kJoints);
  ASSERT_EQ(lcm.publish(channels::JOINT_COMMAND, &sent), 0);
  ASSERT_GT(lcm.handleTimeout(kTimeoutMs), 0);

  ASSERT_EQ(receiver.accepted_.size(), 1u);
  const concord::joint_command_t& got = receiver.accepted_.front();
  EXPECT_EQ(got.utime, sent.utime);
  EXPECT_EQ(got.seq, sent.seq);
  EXPECT_EQ(got.tick, sent.tick);
  EXPECT_EQ(got.num_joints, sent.num_joints);
  EXPECT_EQ(got.tau_ff, sent.tau_ff);
  EXPECT_EQ(got.q_des, sent.q_des);
  EXPECT_EQ(got.v_des, sent.v_des);
  EXPECT_EQ(got.kp, sent.kp);
  EXPECT_EQ(got.kd, sent.kd);
  EXPECT_EQ(got.mode, sent.mode);
  EXPECT_EQ(receiver.filter_.counts(channels::JOINT_COMMAND).ok, 1u);
  lcm.unsubscribe(subscription);
}

TEST(LcmMemq, DuplicateAndUndecodableMessagesAreCountedAndDropped) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  CommandReceiver receiver;
  lcm.subscribe(channels::JOINT_COMMAND, &CommandReceiver::on_message, &receiver);

  std::mt19937_64 rng(32);
  const concord::joint_command_t sent = random_joint_command(rng, kJoints);
  // A robot state on the command channel: another fingerprint, so it cannot be decoded.
  const concord::robot_state_t wrong_type = random_robot_state(rng, kJoints, 4);
  ASSERT_EQ(lcm.publish(channels::JOINT_COMMAND, &sent), 0);
  ASSERT_EQ(lcm.publish(channels::JOINT_COMMAND, &sent), 0);
  ASSERT_EQ(lcm.publish(channels::JOINT_COMMAND, &wrong_type), 0);
  for (int i = 0; i < 3; ++i) {
    ASSERT_GT(lcm.handleTimeout(kTimeoutMs), 0) << i;
  }

  EXPECT_EQ(receiver.accepted_.size(), 1u);
  const lcmutil::StreamCounts& counts = receiver.filter_.counts(channels::JOINT_COMMAND);
  EXPECT_EQ(counts.ok, 1u);
  EXPECT_EQ(counts.stale, 1u);
  EXPECT_EQ(counts.invalid, 1u);
  EXPECT_NE(counts.last_error.find("joint_command_t"), std::string::npos) << counts.last_error;
}

TEST(LcmUrl, FromEnvironmentOrDefault) {
  const char* saved = std::getenv("LCM_DEFAULT_URL");
  const std::optional<std::string> restore =
      saved ? std::optional<std::string>(saved) : std::nullopt;

  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(lcmutil::lcm_url(), "udpm://239.255.76.67:7667?ttl=0");
  ::setenv("LCM_DEFAULT_URL", "", 1);
  EXPECT_EQ(lcmutil::lcm_url(), "udpm://239.255.76.67:7667?ttl=0");
  ::setenv("LCM_DEFAULT_URL", "memq://", 1);
  EXPECT_EQ(lcmutil::lcm_url(), "memq://");

  if (restore) {
    ::setenv("LCM_DEFAULT_URL", restore->c_str(), 1);
  } else {
    ::unsetenv("LCM_DEFAULT_URL");
  }
}

}  // namespace
}  // namespace concord::test

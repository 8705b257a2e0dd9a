// MessageFilter: stale and duplicate sequence numbers and invalid messages are dropped and counted.

#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/message_filter.hpp"
#include "message_samples.hpp"

namespace concord::test {
namespace {

using lcmutil::MessageFilter;
using lcmutil::Verdict;

TEST(MessageFilter, DropsDuplicatesAndStaleSeqs) {
  MessageFilter filter;
  const char* channel = channels::ROBOT_STATE;
  // The first message is accepted whatever its seq.
  EXPECT_EQ(filter.classify(channel, 5, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channel, 6, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channel, 6, std::nullopt), Verdict::kStale);  // duplicate
  EXPECT_EQ(filter.classify(channel, 4, std::nullopt), Verdict::kStale);  // out of order
  EXPECT_EQ(filter.classify(channel, 9, std::nullopt), Verdict::kOk);     // gaps: lossy UDP
  EXPECT_EQ(filter.classify(channel, 8, std::nullopt), Verdict::kStale);

  const lcmutil::StreamCounts& counts = filter.counts(channel);
  EXPECT_EQ(counts.ok, 3u);
  EXPECT_EQ(counts.stale, 3u);
  EXPECT_EQ(counts.invalid, 0u);
  EXPECT_EQ(counts.last_seq, 9);
  EXPECT_EQ(filter.total_ok(), 3u);
  EXPECT_EQ(filter.total_dropped(), 3u);
}

TEST(MessageFilter, InvalidMessagesAreCountedAndDoNotMoveTheSeq) {
  MessageFilter filter;
  const char* channel = channels::JOINT_COMMAND;
  EXPECT_EQ(filter.classify(channel, 1, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channel, 100, std::string("joint_command_t.kp[0] is nan")),
            Verdict::kInvalid);
  EXPECT_EQ(filter.classify(channel, 2, std::nullopt), Verdict::kOk);  // not stale: 100 was dropped
  // Invalid takes precedence over stale: a message is counted once.
  EXPECT_EQ(filter.classify(channel, 1, std::string("bad")), Verdict::kInvalid);
  EXPECT_EQ(filter.reject(channel, "joint_command_t: cannot decode"), Verdict::kInvalid);

  const lcmutil::StreamCounts& counts = filter.counts(channel);
  EXPECT_EQ(counts.ok, 2u);
  EXPECT_EQ(counts.stale, 0u);
  EXPECT_EQ(counts.invalid, 3u);
  EXPECT_EQ(counts.last_seq, 2);
  EXPECT_EQ(counts.last_error, "joint_command_t: cannot decode");
}

TEST(MessageFilter, StreamsAreIndependent) {
  MessageFilter filter;
  EXPECT_EQ(filter.classify("SUBSYSTEM_SOLUTION/front", 3, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify("SUBSYSTEM_SOLUTION/back", 3, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify("SUBSYSTEM_SOLUTION/back", 3, std::nullopt), Verdict::kStale);
  EXPECT_EQ(filter.counts("SUBSYSTEM_SOLUTION/front").stale, 0u);
  EXPECT_EQ(filter.counts("SUBSYSTEM_SOLUTION/back").stale, 1u);

  const lcmutil::StreamCounts& unknown = filter.counts("NEVER_SEEN");
  EXPECT_EQ(unknown.ok + unknown.stale + unknown.invalid, 0u);
  EXPECT_FALSE(unknown.last_seq.has_value());
}

TEST(MessageFilter, ResetSeqHearsARestartedPublisher) {
  MessageFilter filter;
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, 50, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, 0, std::nullopt), Verdict::kStale);
  filter.reset_seq(channels::ROBOT_STATE);
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, 0, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.counts(channels::ROBOT_STATE).ok, 2u);  // counters are kept
}

TEST(MessageFilter, CheckValidatesAndClassifies) {
  std::mt19937_64 rng(11);
  MessageFilter filter;
  concord::robot_state_t state = random_robot_state(rng, 12, 4);
  state.seq = 10;
  EXPECT_EQ(filter.check(channels::ROBOT_STATE, state, 12), Verdict::kOk);
  EXPECT_EQ(filter.check(channels::ROBOT_STATE, state, 12, 4), Verdict::kStale);
  state.seq = 11;
  EXPECT_EQ(filter.check(channels::ROBOT_STATE, state, 18), Verdict::kInvalid);
  EXPECT_NE(filter.counts(channels::ROBOT_STATE).last_error.find("num_joints"), std::string::npos);

  concord::joint_command_t command = random_joint_command(rng, 12);
  command.seq = 0;
  EXPECT_EQ(filter.check(channels::JOINT_COMMAND, command, 12), Verdict::kOk);
  EXPECT_EQ(filter.total_ok(), 2u);
  EXPECT_EQ(filter.total_dropped(), 2u);
}

TEST(MessageFilter, VerdictNames) {
  EXPECT_STREQ(lcmutil::to_string(Verdict::kOk), "ok");
  EXPECT_STREQ(lcmutil::to_string(Verdict::kStale), "stale");
  EXPECT_STREQ(lcmutil::to_string(Verdict::kInvalid), "invalid");
}

}  // namespace
}  // namespace concord::test

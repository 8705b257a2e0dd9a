// The receive helper every handler starts with (decode, validate against the receiver's sizes,
// classify by run id and seq, counted by the filter) and the throttle of their drop lines.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "concord/lcm/receive.hpp"
#include "message_samples.hpp"

namespace concord {
namespace {

using lcmutil::Verdict;

std::string encode(const concord::joint_command_t& msg) {
  std::string bytes(static_cast<std::size_t>(msg.getEncodedSize()), '\0');
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

lcmutil::Receipt receive(lcmutil::MessageFilter& filter, const std::string& bytes,
                         concord::joint_command_t& out, int joints = 12) {
  return lcmutil::receive(filter, "JOINT_COMMAND", bytes.data(), bytes.size(), out, joints);
}

TEST(Receive, AValidMessageIsDecodedAndAccepted) {
  std::mt19937_64 rng(1);
  concord::joint_command_t msg = test::random_joint_command(rng, 12), out;
  msg.seq = 5;
  lcmutil::MessageFilter filter(test::kSampleRunId);
  const lcmutil::Receipt r = receive(filter, encode(msg), out);
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.undecodable);
  EXPECT_FALSE(r.last_seq.has_value());
  EXPECT_EQ(out.seq, 5);
  EXPECT_EQ(out.q_des, msg.q_des);
  EXPECT_EQ(filter.counts("JOINT_COMMAND").ok, 1u);
}

TEST(Receive, EveryDropSaysWhyAndIsCounted) {
  std::mt19937_64 rng(2);
  concord::joint_command_t msg = test::random_joint_command(rng, 12), out;
  msg.seq = 7;
  lcmutil::MessageFilter filter(test::kSampleRunId);
  ASSERT_TRUE(receive(filter, encode(msg), out).ok());

  const lcmutil::Receipt truncated = receive(filter, encode(msg).substr(0, 20), out);
  EXPECT_EQ(truncated.verdict, Verdict::kInvalid);
  EXPECT_TRUE(truncated.undecodable);
  EXPECT_NE(truncated.error.find("joint_command_t"), std::string::npos) << truncated.error;

  const lcmutil::Receipt again = receive(filter, encode(msg), out);  // the same seq
  EXPECT_EQ(again.verdict, Verdict::kStale);
  EXPECT_EQ(again.last_seq, 7);

  msg.seq = 8;
  const lcmutil::Receipt wrong_size = receive(filter, encode(msg), out, 18);
  EXPECT_EQ(wrong_size.verdict, Verdict::kInvalid);
  EXPECT_FALSE(wrong_size.undecodable);
  EXPECT_FALSE(wrong_size.error.empty());

  msg.q_des[3] = std::nan("");
  EXPECT_EQ(receive(filter, encode(msg), out).verdict, Verdict::kInvalid);

  msg.q_des[3] = 0;
  msg.run_id = 42;
  EXPECT_EQ(receive(filter, encode(msg), out).verdict, Verdict::kForeign);

  const lcmutil::StreamCounts& c = filter.counts("JOINT_COMMAND");
  EXPECT_EQ(c.ok, 1u);
  EXPECT_EQ(c.invalid, 3u);
  EXPECT_EQ(c.stale, 1u);
  EXPECT_EQ(c.foreign, 1u);
  // A drop never moves the stream: seq 8, valid, is accepted after all of them.
  msg.run_id = test::kSampleRunId;
  EXPECT_TRUE(receive(filter, encode(msg), out).ok());
}

TEST(Throttle, TheFirstOnesThenEveryHundredth) {
  const lcmutil::Throttle t{};
  std::vector<std::uint64_t> told;
  for (std::uint64_t n = 1; n <= 350; ++n) {
    if (t.tells(n)) told.push_back(n);
  }
  EXPECT_EQ(told, (std::vector<std::uint64_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 100, 200, 300}));
  EXPECT_TRUE(t.last_one_by_one(10));
  EXPECT_FALSE(t.last_one_by_one(100));
  const lcmutil::Throttle first_only{3, 0};
  EXPECT_TRUE(first_only.tells(3));
  EXPECT_FALSE(first_only.tells(100));
}

}  // namespace
}  // namespace concord

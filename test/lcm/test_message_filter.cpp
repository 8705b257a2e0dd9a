// MessageFilter: stale and duplicate sequence numbers, invalid messages and messages of another run
// (foreign) are dropped and counted.

#include <limits>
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

constexpr std::int64_t kRun = kSampleRunId;  ///< the run every filter of these tests accepts
constexpr std::int64_t kOther = 0x3f00000000000001;  ///< another launch's run id

TEST(MessageFilter, DropsDuplicatesAndStaleSeqs) {
  MessageFilter filter(kRun);
  const char* channel = channels::ROBOT_STATE;
  // The first message is accepted whatever its seq.
  EXPECT_EQ(filter.classify(channel, kRun, 5, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channel, kRun, 6, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channel, kRun, 6, std::nullopt), Verdict::kStale);  // duplicate
  EXPECT_EQ(filter.classify(channel, kRun, 4, std::nullopt), Verdict::kStale);  // out of order
  EXPECT_EQ(filter.classify(channel, kRun, 9, std::nullopt), Verdict::kOk);     // gaps: lossy UDP
  EXPECT_EQ(filter.classify(channel, kRun, 8, std::nullopt), Verdict::kStale);

  const lcmutil::StreamCounts& counts = filter.counts(channel);
  EXPECT_EQ(counts.ok, 3u);
  EXPECT_EQ(counts.stale, 3u);
  EXPECT_EQ(counts.invalid, 0u);
  EXPECT_EQ(counts.last_seq, 9);
  EXPECT_EQ(filter.total_ok(), 3u);
  EXPECT_EQ(filter.total_dropped(), 3u);
}

TEST(MessageFilter, InvalidMessagesAreCountedAndDoNotMoveTheSeq) {
  MessageFilter filter(kRun);
  const char* channel = channels::JOINT_COMMAND;
  EXPECT_EQ(filter.classify(channel, kRun, 1, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channel, kRun, 100, std::string("joint_command_t.kp[0] is nan")),
            Verdict::kInvalid);
  // Not stale: 100 was dropped.
  EXPECT_EQ(filter.classify(channel, kRun, 2, std::nullopt), Verdict::kOk);
  // Invalid takes precedence over stale: a message is counted once.
  EXPECT_EQ(filter.classify(channel, kRun, 1, std::string("bad")), Verdict::kInvalid);
  EXPECT_EQ(filter.reject(channel, "joint_command_t: cannot decode"), Verdict::kInvalid);

  const lcmutil::StreamCounts& counts = filter.counts(channel);
  EXPECT_EQ(counts.ok, 2u);
  EXPECT_EQ(counts.stale, 0u);
  EXPECT_EQ(counts.invalid, 3u);
  EXPECT_EQ(counts.last_seq, 2);
  EXPECT_EQ(counts.last_error, "joint_command_t: cannot decode");
}

TEST(MessageFilter, StreamsAreIndependent) {
  MessageFilter filter(kRun);
  EXPECT_EQ(filter.classify("SUBSYSTEM_SOLUTION/front", kRun, 3, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify("SUBSYSTEM_SOLUTION/back", kRun, 3, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify("SUBSYSTEM_SOLUTION/back", kRun, 3, std::nullopt), Verdict::kStale);
  EXPECT_EQ(filter.counts("SUBSYSTEM_SOLUTION/front").stale, 0u);
  EXPECT_EQ(filter.counts("SUBSYSTEM_SOLUTION/back").stale, 1u);

  const lcmutil::StreamCounts& unknown = filter.counts("NEVER_SEEN");
  EXPECT_EQ(unknown.ok + unknown.stale + unknown.invalid, 0u);
  EXPECT_FALSE(unknown.last_seq.has_value());
}

TEST(MessageFilter, ARestartedPublisherIsHeardAgain) {
  MessageFilter filter(kRun);
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, kRun, 50, std::nullopt), Verdict::kOk);
  // Every concord publisher counts from 0: seq 0 after a later seq is a restart, not a duplicate.
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, kRun, 0, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, kRun, 0, std::nullopt),
            Verdict::kStale);  // a duplicate
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, kRun, 1, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.counts(channels::ROBOT_STATE).restarts, 1u);
  // Another backward jump stays stale until reset_seq() says the publisher restarted.
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, kRun, 30, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, kRun, 3, std::nullopt), Verdict::kStale);
  filter.reset_seq(channels::ROBOT_STATE);
  EXPECT_EQ(filter.classify(channels::ROBOT_STATE, kRun, 3, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.counts(channels::ROBOT_STATE).ok, 5u);  // counters are kept
}

// One valid-looking message far ahead (seq 2^62) must not silence the real publisher; a jump that
// persists (three in a row continuing one another) is a publisher that really jumped.
TEST(MessageFilter, AJumpFarAheadIsAcceptedOnlyWhenItPersists) {
  MessageFilter filter(kRun);
  const std::string key = channels::JOINT_COMMAND;
  EXPECT_EQ(filter.classify(key, kRun, 500, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(key, kRun, std::int64_t{1} << 62, std::nullopt), Verdict::kStale);
  for (std::int64_t seq = 501; seq < 600; ++seq)
    EXPECT_EQ(filter.classify(key, kRun, seq, std::nullopt), Verdict::kOk) << seq;
  EXPECT_EQ(filter.counts(key).jumps, 1u);
  EXPECT_EQ(filter.classify(key, kRun, 100000, std::nullopt), Verdict::kStale);
  EXPECT_EQ(filter.classify(key, kRun, 100001, std::nullopt), Verdict::kStale);
  EXPECT_EQ(filter.classify(key, kRun, 100002, std::nullopt), Verdict::kOk);
  // The old sequence now.
  EXPECT_EQ(filter.classify(key, kRun, 600, std::nullopt), Verdict::kStale);
  EXPECT_EQ(filter.counts(key).jumps, 3u);
}

TEST(MessageFilter, CheckValidatesAndClassifies) {
  std::mt19937_64 rng(11);
  MessageFilter filter(kRun);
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

// The per-iteration messages: mis-sized (flat and nested) and NaN-carrying messages are invalid,
// counted and never move the seq; a duplicate is stale.
TEST(MessageFilter, CheckAdmmIterate) {
  std::mt19937_64 rng(12);
  MessageFilter filter(kRun);
  const std::string channel = channels::admm_iterate("front");
  auto check = [&](const concord::admm_iterate_t& msg) {
    return filter.check(channel, msg, kSampleStages, kSampleQ, kSampleV, kSampleFeet);
  };
  concord::admm_iterate_t msg = random_admm_iterate(rng);
  msg.seq = 1;
  EXPECT_EQ(check(msg), Verdict::kOk);
  EXPECT_EQ(check(msg), Verdict::kStale);  // duplicate

  concord::admm_iterate_t short_array = random_admm_iterate(rng);
  short_array.seq = 2;
  short_array.v.pop_back();
  EXPECT_EQ(check(short_array), Verdict::kInvalid);
  EXPECT_NE(filter.counts(channel).last_error.find("admm_iterate_t.v has 17 entries"),
            std::string::npos)
      << filter.counts(channel).last_error;

  concord::admm_iterate_t short_row = random_admm_iterate(rng);
  short_row.seq = 3;
  short_row.foot_position[4][2].pop_back();
  EXPECT_EQ(check(short_row), Verdict::kInvalid);
  EXPECT_NE(filter.counts(channel).last_error.find("admm_iterate_t.foot_position[4][2]"),
            std::string::npos)
      << filter.counts(channel).last_error;

  concord::admm_iterate_t nan = random_admm_iterate(rng);
  nan.seq = 4;
  nan.z[6][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check(nan), Verdict::kInvalid);
  EXPECT_NE(filter.counts(channel).last_error.find("admm_iterate_t.z[6][1] is nan"),
            std::string::npos)
      << filter.counts(channel).last_error;

  // Not stale after the dropped ones: only accepted messages move the seq.
  msg.seq = 2;
  EXPECT_EQ(check(msg), Verdict::kOk);

  const lcmutil::StreamCounts& counts = filter.counts(channel);
  EXPECT_EQ(counts.ok, 2u);
  EXPECT_EQ(counts.stale, 1u);
  EXPECT_EQ(counts.invalid, 3u);
  EXPECT_EQ(counts.last_seq, 2);
  EXPECT_EQ(filter.total_dropped(), 4u);
}

TEST(MessageFilter, CheckSubsystemSolution) {
  std::mt19937_64 rng(13);
  MessageFilter filter(kRun);
  const std::string front = channels::subsystem_solution("front");
  const std::string back = channels::subsystem_solution("back");
  concord::subsystem_solution_t msg = random_subsystem_solution(rng);
  msg.seq = 7;
  EXPECT_EQ(filter.check(front, msg, kSampleStages), Verdict::kOk);
  EXPECT_EQ(filter.check(back, msg, kSampleStages), Verdict::kOk);  // another stream
  EXPECT_EQ(filter.check(front, msg, kSampleStages), Verdict::kStale);

  concord::subsystem_solution_t short_row = msg;
  short_row.seq = 8;
  short_row.mobility[10].resize(30);
  EXPECT_EQ(filter.check(front, short_row, kSampleStages), Verdict::kInvalid);
  EXPECT_NE(filter.counts(front).last_error.find("subsystem_solution_t.mobility[10]"),
            std::string::npos);

  concord::subsystem_solution_t short_array = msg;
  short_array.seq = 9;
  short_array.tau.pop_back();
  EXPECT_EQ(filter.check(front, short_array, kSampleStages), Verdict::kInvalid);
  EXPECT_NE(filter.counts(front).last_error.find("subsystem_solution_t.tau"), std::string::npos);

  concord::subsystem_solution_t nan = msg;
  nan.seq = 10;
  nan.free_twist[0][5] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(filter.check(front, nan, kSampleStages), Verdict::kInvalid);
  EXPECT_NE(filter.counts(front).last_error.find("subsystem_solution_t.free_twist[0][5] is inf"),
            std::string::npos);

  concord::subsystem_solution_t wrong_stages = random_subsystem_solution(rng, 11);
  wrong_stages.seq = 11;
  EXPECT_EQ(filter.check(front, wrong_stages, kSampleStages), Verdict::kInvalid);

  EXPECT_EQ(filter.counts(front).ok, 1u);
  EXPECT_EQ(filter.counts(front).stale, 1u);
  EXPECT_EQ(filter.counts(front).invalid, 4u);
  EXPECT_EQ(filter.counts(back).ok, 1u);
}

TEST(MessageFilter, CheckLogAndControlMessages) {
  std::mt19937_64 rng(14);
  MessageFilter filter(kRun);
  concord::admm_status_t status = random_admm_status(rng);
  status.seq = 1;
  EXPECT_EQ(filter.check(channels::ADMM_STATUS, status), Verdict::kOk);
  EXPECT_EQ(filter.check(channels::ADMM_STATUS, status), Verdict::kStale);
  status.seq = 2;
  status.rho.pop_back();
  EXPECT_EQ(filter.check(channels::ADMM_STATUS, status), Verdict::kInvalid);

  concord::mpc_timing_t timing = random_mpc_timing(rng);
  timing.seq = 1;
  EXPECT_EQ(filter.check(channels::MPC_TIMING, timing), Verdict::kOk);
  timing.seq = 2;
  timing.round_trip[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(filter.check(channels::MPC_TIMING, timing), Verdict::kInvalid);

  concord::sim_control_t control = random_sim_control(rng);
  control.seq = 1;
  EXPECT_EQ(filter.check(channels::SIM_CONTROL, control), Verdict::kOk);
  control.seq = 2;
  control.action = 9;
  EXPECT_EQ(filter.check(channels::SIM_CONTROL, control), Verdict::kInvalid);

  EXPECT_EQ(filter.total_ok(), 3u);
  EXPECT_EQ(filter.total_dropped(), 4u);
}

// Another run's messages (a replayed log, another launch on the URL) are dropped before the seq
// rules: counted as foreign, whatever else is wrong with them, and they never move the stream.
TEST(MessageFilter, ForeignMessagesAreDroppedCountedAndNeverMoveTheSeq) {
  MessageFilter filter(kRun);
  EXPECT_EQ(filter.run_id(), kRun);
  const char* channel = channels::JOINT_COMMAND;
  EXPECT_EQ(filter.classify(channel, kRun, 10, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(channel, kOther, 11, std::nullopt), Verdict::kForeign);  // fresh seq
  EXPECT_EQ(filter.classify(channel, kOther, 5, std::nullopt), Verdict::kForeign);   // old seq
  EXPECT_EQ(filter.classify(channel, kOther, 12, std::string("joint_command_t.kp[0] is nan")),
            Verdict::kForeign);  // foreign before invalid
  EXPECT_EQ(filter.classify(channel, 0, 12, std::nullopt), Verdict::kForeign);  // no --run-id
  // The run's own next message takes the seq the foreign ones carried: not stale.
  EXPECT_EQ(filter.classify(channel, kRun, 11, std::nullopt), Verdict::kOk);
  // A foreign jump far ahead, continued three times, arms nothing.
  for (std::int64_t seq = 100000; seq < 100005; ++seq)
    EXPECT_EQ(filter.classify(channel, kOther, seq, std::nullopt), Verdict::kForeign) << seq;
  EXPECT_EQ(filter.classify(channel, kRun, 12, std::nullopt), Verdict::kOk);

  const lcmutil::StreamCounts& counts = filter.counts(channel);
  EXPECT_EQ(counts.ok, 3u);
  EXPECT_EQ(counts.foreign, 9u);
  EXPECT_EQ(counts.stale, 0u);
  EXPECT_EQ(counts.invalid, 0u);
  EXPECT_EQ(counts.jumps, 0u);
  EXPECT_EQ(counts.restarts, 0u);
  EXPECT_EQ(counts.last_seq, 12);
  EXPECT_EQ(counts.last_foreign_run_id, kOther);
  EXPECT_TRUE(counts.last_error.empty());
  EXPECT_EQ(filter.total_ok(), 3u);
  EXPECT_EQ(filter.total_foreign(), 9u);
  EXPECT_EQ(filter.total_dropped(), 9u);  // foreign ones are dropped ones
}

// A publisher of this run that restarted (launch.sh restarts a dead solver with the run's id)
// counts from 0 again: heard again.
TEST(MessageFilter, ARestartOfTheSameRunIsAccepted) {
  MessageFilter filter(kRun);
  const std::string key = channels::subsystem_solution("front");
  EXPECT_EQ(filter.classify(key, kRun, 250, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(key, kRun, 0, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.classify(key, kRun, 1, std::nullopt), Verdict::kOk);
  EXPECT_EQ(filter.counts(key).restarts, 1u);
  EXPECT_EQ(filter.counts(key).foreign, 0u);
}

// A replayed log of another run starts its streams at seq 0 again: without the run id the restart
// rule would take it for the live publisher restarting (and then its 1, 2, ... as new messages).
TEST(MessageFilter, AReplaysSeqZeroWithAnotherRunIdIsDropped) {
  MessageFilter filter(kRun);
  const char* channel = channels::ROBOT_STATE;
  EXPECT_EQ(filter.classify(channel, kRun, 500, std::nullopt), Verdict::kOk);
  for (std::int64_t seq = 0; seq < 50; ++seq) {  // the replay, interleaved with the live run
    EXPECT_EQ(filter.classify(channel, kOther, seq, std::nullopt), Verdict::kForeign) << seq;
    EXPECT_EQ(filter.classify(channel, kRun, 501 + seq, std::nullopt), Verdict::kOk) << seq;
  }
  EXPECT_EQ(filter.counts(channel).restarts, 0u);
  EXPECT_EQ(filter.counts(channel).foreign, 50u);
  EXPECT_EQ(filter.counts(channel).last_seq, 550);

  // The same for a process started without --run-id (run id 0) listening to a launched run.
  MessageFilter unlaunched;
  EXPECT_EQ(unlaunched.run_id(), 0);
  EXPECT_EQ(unlaunched.classify(channel, 0, 7, std::nullopt), Verdict::kOk);
  EXPECT_EQ(unlaunched.classify(channel, kRun, 0, std::nullopt), Verdict::kForeign);
  unlaunched.set_run_id(kRun);  // from now on that run's
  EXPECT_EQ(unlaunched.classify(channel, kRun, 8, std::nullopt), Verdict::kOk);
  EXPECT_EQ(unlaunched.classify(channel, 0, 9, std::nullopt), Verdict::kForeign);
}

// check() reads msg.run_id; a foreign message is not validated (its error is not recorded).
TEST(MessageFilter, CheckDropsAnotherRunsMessagesUnvalidated) {
  std::mt19937_64 rng(15);
  MessageFilter filter(kRun);
  concord::robot_state_t state = random_robot_state(rng, 12, 4);
  state.seq = 3;
  EXPECT_EQ(filter.check(channels::ROBOT_STATE, state, 12, 4), Verdict::kOk);
  concord::robot_state_t replayed = state;
  replayed.run_id = kOther;
  replayed.seq = 0;
  EXPECT_EQ(filter.check(channels::ROBOT_STATE, replayed, 12, 4), Verdict::kForeign);
  replayed.seq = 4;
  replayed.q[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(filter.check(channels::ROBOT_STATE, replayed, 12, 4), Verdict::kForeign);
  EXPECT_TRUE(filter.counts(channels::ROBOT_STATE).last_error.empty());
  state.seq = 4;
  EXPECT_EQ(filter.check(channels::ROBOT_STATE, state, 12, 4), Verdict::kOk);
  EXPECT_EQ(filter.counts(channels::ROBOT_STATE).foreign, 2u);
  EXPECT_EQ(filter.counts(channels::ROBOT_STATE).restarts, 0u);
}

TEST(MessageFilter, VerdictNames) {
  EXPECT_STREQ(lcmutil::to_string(Verdict::kOk), "ok");
  EXPECT_STREQ(lcmutil::to_string(Verdict::kStale), "stale");
  EXPECT_STREQ(lcmutil::to_string(Verdict::kInvalid), "invalid");
  EXPECT_STREQ(lcmutil::to_string(Verdict::kForeign), "foreign");
}

}  // namespace
}  // namespace concord::test

// Publish/subscribe through lcm::LCM on memq:// (LCM's in-process queue), the way the processes use
// it: a raw subscription, decode(), then the MessageFilter. Also the LCM URL helper.

#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "concord/lcm/message_filter.hpp"
#include "message_compare.hpp"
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

  lcmutil::MessageFilter filter_{kSampleRunId};  // the samples' run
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
  EXPECT_EQ(got.run_id, sent.run_id);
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

// Receives messages of type Msg the way the coordinator and the solvers do: a raw subscription,
// decode(), then MessageFilter::check with the sizes the receiver expects (check_).
template <class Msg>
class Receiver {
 public:
  using Check =
      std::function<lcmutil::Verdict(lcmutil::MessageFilter&, const std::string&, const Msg&)>;
  explicit Receiver(Check check) : check_(std::move(check)) {}

  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    Msg msg;
    if (auto error = lcmutil::decode(rbuf->data, static_cast<int>(rbuf->data_size), msg)) {
      filter_.reject(channel, *error);
      return;
    }
    if (check_(filter_, channel, msg) != lcmutil::Verdict::kOk) {
      return;
    }
    accepted_.push_back(msg);
  }

  Check check_;
  lcmutil::MessageFilter filter_{kSampleRunId};  // the samples' run
  std::vector<Msg> accepted_;
};

using IterateReceiver = Receiver<concord::admm_iterate_t>;
using SolutionReceiver = Receiver<concord::subsystem_solution_t>;

IterateReceiver make_iterate_receiver() {
  return IterateReceiver([](lcmutil::MessageFilter& filter, const std::string& channel,
                            const concord::admm_iterate_t& msg) {
    return filter.check(channel, msg, kSampleStages, kSampleQ, kSampleV, kSampleFeet);
  });
}

SolutionReceiver make_solution_receiver() {
  return SolutionReceiver([](lcmutil::MessageFilter& filter, const std::string& channel,
                             const concord::subsystem_solution_t& msg) {
    return filter.check(channel, msg, kSampleStages);
  });
}

// One ADMM exchange: the coordinator sends the front solver its iterate on ADMM_ITERATE_FRONT, the
// solver answers on SUBSYSTEM_SOLUTION_FRONT; the back solver's channel stays silent.
TEST(LcmMemq, IterateAndSolutionOnPerSubsystemChannels) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  const std::string iterate_front = channels::admm_iterate("front");
  const std::string iterate_back = channels::admm_iterate("back");
  const std::string solution_front = channels::subsystem_solution("front");
  ASSERT_EQ(iterate_front, "ADMM_ITERATE_FRONT");
  ASSERT_EQ(solution_front, "SUBSYSTEM_SOLUTION_FRONT");

  IterateReceiver front_solver = make_iterate_receiver();
  IterateReceiver back_solver = make_iterate_receiver();
  SolutionReceiver coordinator = make_solution_receiver();
  lcm::Subscription* s1 = lcm.subscribe(iterate_front, &IterateReceiver::on_message, &front_solver);
  lcm::Subscription* s2 = lcm.subscribe(iterate_back, &IterateReceiver::on_message, &back_solver);
  lcm::Subscription* s3 =
      lcm.subscribe(solution_front, &SolutionReceiver::on_message, &coordinator);
  ASSERT_NE(s1, nullptr);
  ASSERT_NE(s2, nullptr);
  ASSERT_NE(s3, nullptr);

  std::mt19937_64 rng(33);
  concord::admm_iterate_t iterate = random_admm_iterate(rng);
  iterate.subsystem = "front";
  ASSERT_EQ(lcm.publish(iterate_front, &iterate), 0);
  ASSERT_GT(lcm.handleTimeout(kTimeoutMs), 0);
  ASSERT_EQ(front_solver.accepted_.size(), 1u);
  expect_same(iterate, front_solver.accepted_.front());

  concord::subsystem_solution_t solution = random_subsystem_solution(rng);
  solution.subsystem = "front";
  solution.tick = iterate.tick;
  solution.iteration = iterate.iteration;
  ASSERT_EQ(lcm.publish(solution_front, &solution), 0);
  ASSERT_GT(lcm.handleTimeout(kTimeoutMs), 0);
  ASSERT_EQ(coordinator.accepted_.size(), 1u);
  expect_same(solution, coordinator.accepted_.front());

  EXPECT_EQ(lcm.handleTimeout(50), 0);  // nothing else queued
  EXPECT_TRUE(back_solver.accepted_.empty());
  EXPECT_EQ(back_solver.filter_.total_ok() + back_solver.filter_.total_dropped(), 0u);
  EXPECT_EQ(front_solver.filter_.counts(iterate_front).ok, 1u);
  EXPECT_EQ(coordinator.filter_.counts(solution_front).ok, 1u);
  lcm.unsubscribe(s1);
  lcm.unsubscribe(s2);
  lcm.unsubscribe(s3);
}

// Over the wire: a duplicate is stale; a NaN-carrying message, one with the wrong number of stages
// and one of another type are invalid; none is applied.
TEST(LcmMemq, BadIteratesAndSolutionsAreCountedAndDropped) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  const std::string iterate_channel = channels::admm_iterate("back");
  const std::string solution_channel = channels::subsystem_solution("back");
  IterateReceiver solver = make_iterate_receiver();
  SolutionReceiver coordinator = make_solution_receiver();
  lcm.subscribe(iterate_channel, &IterateReceiver::on_message, &solver);
  lcm.subscribe(solution_channel, &SolutionReceiver::on_message, &coordinator);

  std::mt19937_64 rng(34);
  concord::admm_iterate_t iterate = random_admm_iterate(rng);
  iterate.seq = 100;
  concord::admm_iterate_t nan_iterate = random_admm_iterate(rng);
  nan_iterate.seq = 101;
  nan_iterate.base_linear_velocity[3][1] = std::numeric_limits<double>::quiet_NaN();
  concord::admm_iterate_t short_horizon = random_admm_iterate(rng, 11);
  short_horizon.seq = 102;
  const concord::subsystem_solution_t wrong_type = random_subsystem_solution(rng);
  int published = 0;
  for (const concord::admm_iterate_t* msg : {&iterate, &iterate, &nan_iterate, &short_horizon}) {
    ASSERT_EQ(lcm.publish(iterate_channel, msg), 0);
    ++published;
  }
  ASSERT_EQ(lcm.publish(iterate_channel, &wrong_type), 0);
  ++published;

  concord::subsystem_solution_t solution = random_subsystem_solution(rng);
  solution.seq = 5;
  concord::subsystem_solution_t nan_solution = solution;
  nan_solution.seq = 6;
  nan_solution.mobility[14][20] = std::numeric_limits<double>::infinity();
  for (const concord::subsystem_solution_t* msg : {&solution, &solution, &nan_solution}) {
    ASSERT_EQ(lcm.publish(solution_channel, msg), 0);
    ++published;
  }
  for (int i = 0; i < published; ++i) {
    ASSERT_GT(lcm.handleTimeout(kTimeoutMs), 0) << i;
  }

  ASSERT_EQ(solver.accepted_.size(), 1u);
  expect_same(iterate, solver.accepted_.front());
  const lcmutil::StreamCounts& iterates = solver.filter_.counts(iterate_channel);
  EXPECT_EQ(iterates.ok, 1u);
  EXPECT_EQ(iterates.stale, 1u);
  EXPECT_EQ(iterates.invalid, 3u);
  EXPECT_EQ(iterates.last_seq, 100);
  EXPECT_NE(iterates.last_error.find("admm_iterate_t"), std::string::npos) << iterates.last_error;

  ASSERT_EQ(coordinator.accepted_.size(), 1u);
  const lcmutil::StreamCounts& solutions = coordinator.filter_.counts(solution_channel);
  EXPECT_EQ(solutions.ok, 1u);
  EXPECT_EQ(solutions.stale, 1u);
  EXPECT_EQ(solutions.invalid, 1u);
  EXPECT_NE(solutions.last_error.find("subsystem_solution_t.mobility[14][20] is inf"),
            std::string::npos)
      << solutions.last_error;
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

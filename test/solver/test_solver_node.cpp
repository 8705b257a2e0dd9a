// The solver node on memq://, with a real Ipopt solve: an iterate from the coordinator's logic is
// answered on the subsystem's channel with a valid solution for the same tick and iteration;
// iterates of the wrong size, stale ones, undecodable bytes and another run's iterates are counted
// and dropped unanswered.
#include <gtest/gtest.h>

#include "../fixtures/standing_state.hpp"
#include "common/clock/clock.hpp"
#include "common/messages/translate.hpp"
#include "concord/lcm/channels.hpp"
#include "concord/lcm/validate.hpp"
#include "coordinator/coordinator.hpp"
#include "solver/solver_node.hpp"

namespace concord {
namespace {

constexpr std::int64_t kRun = 4711;  ///< the test's run id

class SolverNodeTest : public ::testing::Test {
 protected:
  SolverNodeTest()
      : scenario_(config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                        "/scenarios/quadruped_trot_distributed.yaml")),
        core_(scenario_.config, "front"),
        node_(
            lcm_, core_, [this](const std::string& e) { events_.push_back(e); }, kRun) {
    lcm_.subscribe(channels::subsystem_solution("front"), &SolverNodeTest::on_answer, this);
    coordinator::Coordinator coordinator(scenario_);
    const control::RobotState s = test::standing_state(scenario_, coordinator.robot());
    coordinator.begin_tick(s, 3);
    messages::to_message(coordinator.iterate(0), iterate_);
    iterate_.utime = clock::wall_utime();
    iterate_.run_id = kRun;
  }

  void on_answer(const lcm::ReceiveBuffer*, const std::string&,
                 const concord::subsystem_solution_t* m) {
    answers_.push_back(*m);
  }
  /// Publishes and lets the node (and then this test) handle everything queued.
  void send(const concord::admm_iterate_t& m) {
    lcm_.publish(channels::admm_iterate("front"), &m);
    while (lcm_.handleTimeout(0) > 0) {
    }
  }

  lcm::LCM lcm_{"memq://"};
  config::Scenario scenario_;
  solver::SolverCore core_;
  solver::SolverNode node_;
  concord::admm_iterate_t iterate_;
  std::vector<concord::subsystem_solution_t> answers_;
  std::vector<std::string> events_;
};

TEST_F(SolverNodeTest, AnswersAnIterateWithAValidSolution) {
  iterate_.seq = 0;
  send(iterate_);
  ASSERT_EQ(answers_.size(), 1u);
  const concord::subsystem_solution_t& a = answers_[0];
  EXPECT_EQ(a.tick, 3);
  EXPECT_EQ(a.iteration, 0);
  EXPECT_EQ(a.subsystem, "front");
  EXPECT_EQ(a.run_id, kRun);
  EXPECT_TRUE(a.usable);
  EXPECT_EQ(lcmutil::find_error(a, iterate_.num_stages, 6), std::nullopt);
  EXPECT_GE(a.receive_to_send, a.solve_time);
  EXPECT_EQ(core_.answered(), 1);
  EXPECT_TRUE(events_.empty());
}

TEST_F(SolverNodeTest, DropsBadIteratesUnanswered) {
  iterate_.seq = 5;
  send(iterate_);
  ASSERT_EQ(answers_.size(), 1u);
  send(iterate_);  // the same seq again: stale
  concord::admm_iterate_t short_horizon = iterate_;
  short_horizon.seq = 6;
  short_horizon.num_stages -= 1;  // not this solver's horizon
  short_horizon.base_position.pop_back();
  short_horizon.base_quaternion.pop_back();
  short_horizon.base_linear_velocity.pop_back();
  short_horizon.base_angular_velocity.pop_back();
  short_horizon.nominal_force.pop_back();
  short_horizon.contact.pop_back();
  short_horizon.foot_position.pop_back();
  short_horizon.z.pop_back();
  short_horizon.y.pop_back();
  short_horizon.num_intervals -= 1;
  short_horizon.wrench.pop_back();
  send(short_horizon);
  const char garbage[7] = {1, 2, 3, 4, 5, 6, 7};
  lcm_.publish(channels::admm_iterate("front"), garbage, sizeof garbage);
  while (lcm_.handleTimeout(0) > 0) {
  }
  EXPECT_EQ(answers_.size(), 1u);
  EXPECT_EQ(node_.filter().total_dropped(), 3u);
  ASSERT_EQ(events_.size(), 3u);
  EXPECT_NE(events_[1].find("num_stages"), std::string::npos) << events_[1];
  EXPECT_EQ(core_.answered(), 1);
}

TEST_F(SolverNodeTest, DropsAnotherRunsIteratesWithoutMovingTheSeq) {
  iterate_.seq = 5;
  send(iterate_);
  ASSERT_EQ(answers_.size(), 1u);
  concord::admm_iterate_t replayed = iterate_;  // valid, but of another run
  replayed.run_id = kRun + 1;
  replayed.seq = 0;  // a replayed log starts at seq 0: not a restart of this run's coordinator
  send(replayed);
  replayed.seq = 6;
  send(replayed);
  EXPECT_EQ(answers_.size(), 1u);
  EXPECT_EQ(node_.filter().counts(channels::admm_iterate("front")).foreign, 2u);
  ASSERT_EQ(events_.size(), 2u);
  EXPECT_NE(events_[0].find("dropped an iterate of another run (seq 0, run id 4712, this run's "
                            "4711)"),
            std::string::npos)
      << events_[0];
  iterate_.seq = 6;  // the run's own next iterate: not stale
  send(iterate_);
  EXPECT_EQ(answers_.size(), 2u);  // (the same tick and iteration: its last answer again)
  EXPECT_NE(node_.summary().find("dropped 2 messages (2 of another run)"), std::string::npos)
      << node_.summary();
}

}  // namespace
}  // namespace concord

// The coordinator and solver nodes on memq:// (LCM's in-process transport), with real Ipopt
// solves: a tick's messages, a solver that dies (its joints keep their previous command, the tick
// is reported, the next one starts cold) and rejoins, a repeated tick (the command re-sent), a tick
// that goes back (a cold start), hostile answers (counted and dropped), and another run's
// messages (dropped as foreign, never moving a stream's seq).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../fixtures/standing_state.hpp"
#include "common/messages/translate.hpp"
#include "concord/lcm/channels.hpp"
#include "coordinator/coordinator_node.hpp"
#include "solver/solver_node.hpp"

namespace concord {
namespace {

constexpr std::int64_t kRun = 77;  ///< the test's run id (every node and message of the test)

class CoordinatorNodeTest : public ::testing::Test {
 protected:
  CoordinatorNodeTest()
      : scenario_(load()),
        coordinator_(scenario_),
        node_(lcm_, coordinator_, coordinator::Dispatch::kParallel,
              coordinator::Deadlines::lockstep(scenario_),
              {{}, [this](const std::string& e) { events_.push_back(e); }}, kRun) {
    for (const auto& name : scenario_.solvers)
      cores_.push_back(std::make_unique<solver::SolverCore>(scenario_.config, name));
    for (auto& core : cores_)
      solvers_.push_back(std::make_unique<solver::SolverNode>(lcm_, *core, nullptr, kRun));
    lcm_.subscribe(channels::JOINT_COMMAND, &CoordinatorNodeTest::on_command, this);
    lcm_.subscribe(channels::ADMM_STATUS, &CoordinatorNodeTest::on_status, this);
    lcm_.subscribe(channels::MOTION_COMMAND_ACTIVE, &CoordinatorNodeTest::on_active, this);
    state_ = test::standing_state(scenario_, coordinator_.robot());
  }

  static config::Scenario load() {
    config::Scenario sc = config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                                "/scenarios/quadruped_trot_distributed.yaml");
    sc.solver_timeout = 0.3;  // s: a silent solver costs this much of the test
    return sc;
  }

  /// Publishes the state of tick n and lets the coordinator handle it (the solvers answer inside
  /// its waits, on the same LCM instance).
  void tick(std::int64_t n) {
    state_.time = 0.01 * static_cast<double>(n);
    concord::robot_state_t msg;
    messages::to_message(state_, n, msg);
    msg.seq = seq_++;
    msg.run_id = kRun;
    lcm_.publish(channels::ROBOT_STATE, &msg);
    commands_.clear();
    for (int i = 0; i < 20 && commands_.empty(); ++i) node_.spin_once(10);
    // The command and status were published inside spin_once; deliver them to this test.
    while (lcm_.handleTimeout(0) > 0) {
    }
  }

  void on_command(const lcm::ReceiveBuffer*, const std::string&,
                  const concord::joint_command_t* m) {
    commands_.push_back(*m);
  }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const concord::admm_status_t* m) {
    status_ = *m;
  }
  void on_active(const lcm::ReceiveBuffer*, const std::string&,
                 const concord::motion_command_t* m) {
    active_.push_back(*m);
  }

  lcm::LCM lcm_{"memq://"};
  config::Scenario scenario_;
  coordinator::Coordinator coordinator_;
  coordinator::CoordinatorNode node_;
  std::vector<std::unique_ptr<solver::SolverCore>> cores_;
  std::vector<std::unique_ptr<solver::SolverNode>> solvers_;
  control::RobotState state_;
  std::int64_t seq_ = 0;
  std::vector<concord::joint_command_t> commands_;
  concord::admm_status_t status_;
  std::vector<std::string> events_;
  std::vector<concord::motion_command_t> active_;
};

TEST_F(CoordinatorNodeTest, SilentSolverFollowsItsPlanIsReportedAndRejoins) {
  ASSERT_EQ(scenario_.solvers, (std::vector<std::string>{"front", "hind"}));
  tick(0);
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(status_.stop_reason, concord::admm_status_t::STOP_ITERATION_CAP);
  EXPECT_EQ(status_.num_iterations, scenario_.admm.first_tick_iterations);
  tick(1);
  ASSERT_EQ(commands_.size(), 1u);
  const concord::joint_command_t before = commands_.back();
  EXPECT_EQ(status_.num_iterations, 1);

  // The hind solver dies; the front one answers a different state.
  solvers_[1].reset();
  state_.q[0] += 0.05;
  tick(2);
  ASSERT_EQ(commands_.size(), 1u);
  const concord::joint_command_t& c = commands_.back();
  EXPECT_EQ(status_.stop_reason, concord::admm_status_t::STOP_SOLVER_TIMEOUT);
  EXPECT_EQ(status_.missing_answers, 1);
  EXPECT_EQ(c.tick, 2);
  EXPECT_EQ(c.mode, concord::joint_command_t::MODE_NORMAL);
  ASSERT_EQ(events_.size(), 2u);
  EXPECT_NE(events_[0].find("no answer from hind"), std::string::npos) << events_[0];
  EXPECT_EQ(events_[1],
            "hind: no answer: its joints from its plan of t = 0.010 s (1 tick(s) from its plans "
            "since the last such line)");
  // Its joints follow its plan of tick 1, one stage on: its stage 2, not its stage-1 command.
  double hind_change = 0;
  for (const int j : cores_[1]->problem().robot_joint_index())
    hind_change += std::abs(c.q_des[j] - before.q_des[j]);
  EXPECT_GT(hind_change, 0.0);
  double front_change = 0;
  for (const int j : cores_[0]->problem().robot_joint_index())
    front_change += std::abs(c.tau_ff[j] - before.tau_ff[j]);
  EXPECT_GT(front_change, 0.0);  // the answering subsystem's joints did get their new command
  EXPECT_EQ(node_.runner().fallbacks(), 1);

  // It rejoins: the next tick runs ADMM again (the duals kept) and finishes normally.
  events_.clear();
  solvers_[1] = std::make_unique<solver::SolverNode>(lcm_, *cores_[1], nullptr, kRun);
  tick(3);
  EXPECT_EQ(status_.stop_reason, concord::admm_status_t::STOP_ITERATION_CAP);
  EXPECT_EQ(status_.missing_answers, 0);
  EXPECT_EQ(status_.num_iterations, 1);
  EXPECT_TRUE(events_.empty());  // one tick without: a missed deadline, not a silent solver
  EXPECT_FALSE(coordinator_.safe_stop());
}

// A solver silent for longer than plan_hold: the command becomes the safe stop, once, and the
// node stops.
TEST_F(CoordinatorNodeTest, APlanThatRunsOutMeansTheSafeStop) {
  tick(0);
  tick(1);
  solvers_[1].reset();
  std::int64_t n = 2;
  for (; n < 60 && !node_.safe_stopped(); ++n) tick(n);
  ASSERT_TRUE(node_.safe_stopped());
  ASSERT_FALSE(commands_.empty());
  EXPECT_EQ(commands_.back().mode, concord::joint_command_t::MODE_SAFE_STOP);
  // Stage 1 of the plan of t = 0.01 s is 0.01 s ahead: the last fallback tick has age + 0.01 <=
  // plan_hold (0.3 s), the safe stop comes one tick later.
  EXPECT_EQ(n - 1, 1 + static_cast<std::int64_t>(std::lround(scenario_.plan_hold / 0.01)));
  int safe_stop_lines = 0, silent_lines = 0;
  for (const auto& e : events_) {
    safe_stop_lines += e.find("its plan ran out") != std::string::npos;
    silent_lines += e.find("hind: no answer for 3 ticks") != std::string::npos;
  }
  EXPECT_EQ(safe_stop_lines, 1);
  EXPECT_EQ(silent_lines, 1);
}

TEST_F(CoordinatorNodeTest, RepeatedTickResendsTheCommandAndABackwardTickStartsCold) {
  tick(0);
  tick(1);
  ASSERT_EQ(commands_.size(), 1u);
  const concord::joint_command_t first = commands_.back();
  const std::int64_t answered = cores_[0]->answered();
  tick(1);  // the simulator did not get the command: the same one again, nothing solved
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(commands_.back().tau_ff, first.tau_ff);
  EXPECT_GT(commands_.back().seq, first.seq);
  EXPECT_EQ(cores_[0]->answered(), answered);
  tick(0);  // a new run: the first tick's iterations again
  EXPECT_EQ(status_.num_iterations, scenario_.admm.first_tick_iterations);
  EXPECT_EQ(node_.runner().ticks(), 3);
}

TEST_F(CoordinatorNodeTest, FollowsALiveMotionCommandAndLogsTheOneItFollows) {
  tick(0);
  ASSERT_EQ(active_.size(), 1u);  // the timeline's first command
  EXPECT_EQ(active_[0].source, "scenario");
  control::MotionCommand live;
  live.lateral = 0.2;
  live.source = "teleop";
  concord::motion_command_t m;
  messages::to_message(live, 0, m);
  m.seq = 0;
  m.run_id = kRun;
  lcm_.publish(channels::MOTION_COMMAND, &m);
  concord::motion_command_t bad = m;  // out of range: dropped, counted
  bad.seq = 1;
  bad.forward = 30;
  lcm_.publish(channels::MOTION_COMMAND, &bad);
  tick(1);
  ASSERT_EQ(active_.size(), 2u);
  EXPECT_EQ(active_[1].lateral, 0.2);
  EXPECT_EQ(active_[1].source, "teleop");
  EXPECT_DOUBLE_EQ(active_[1].sim_time, 0.01);
  EXPECT_EQ(coordinator_.iterate(0).reference[0].base_linear_velocity.y(), 0.2);
  EXPECT_EQ(node_.filter().total_dropped(), 1u);
  tick(2);
  EXPECT_EQ(active_.size(), 2u);  // published only when it changes
}

TEST_F(CoordinatorNodeTest, HostileAnswersAreCountedAndDropped) {
  tick(0);
  concord::subsystem_solution_t bad{};  // well formed, but its cost is not a number: invalid
  bad.seq = 1000;
  bad.run_id = kRun;
  bad.subsystem = "front";
  bad.tick = 1;
  bad.cost = std::nan("");
  lcm_.publish(channels::subsystem_solution("front"), &bad);
  const char garbage[5] = {1, 2, 3, 4, 5};
  lcm_.publish(channels::subsystem_solution("hind"), garbage, sizeof garbage);
  tick(1);
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(status_.missing_answers, 0);
  EXPECT_EQ(node_.filter().total_dropped(), 2u);
}

// A replayed log, or another launch on the URL: valid messages with fresh sequence numbers, but of
// another run. Dropped before the seq rules: nothing follows them, and the run's own next
// messages (with the very seqs the foreign ones carried) are taken.
TEST_F(CoordinatorNodeTest, AnotherRunsMessagesAreDroppedAsForeign) {
  tick(0);
  tick(1);
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(commands_.back().run_id, kRun);  // what it publishes carries its run id
  EXPECT_EQ(status_.run_id, kRun);
  events_.clear();
  control::RobotState other = state_;
  other.q[0] += 0.3;
  concord::robot_state_t replayed;
  messages::to_message(other, 7, replayed);
  replayed.run_id = kRun + 1;
  replayed.seq = 0;  // a replay starts at seq 0: the restart rule must not see it
  lcm_.publish(channels::ROBOT_STATE, &replayed);
  replayed.seq = seq_;  // the seq the run's next state has
  lcm_.publish(channels::ROBOT_STATE, &replayed);
  control::MotionCommand live;
  live.lateral = 0.2;
  live.source = "teleop";
  concord::motion_command_t m;
  messages::to_message(live, 0, m);
  m.seq = 0;
  m.run_id = 0;  // a teleop started without --run-id
  lcm_.publish(channels::MOTION_COMMAND, &m);
  concord::subsystem_solution_t answer{};  // also not a number: foreign before invalid
  answer.seq = 100;
  answer.run_id = kRun + 1;
  answer.subsystem = "front";
  answer.tick = 2;
  answer.cost = std::nan("");
  lcm_.publish(channels::subsystem_solution("front"), &answer);
  tick(2);
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(commands_.back().tick, 2);
  EXPECT_EQ(node_.runner().ticks(), 3);  // tick 7 never ran
  EXPECT_EQ(status_.missing_answers, 0);
  EXPECT_EQ(coordinator_.iterate(0).reference[0].base_linear_velocity.y(), 0.0);
  const lcmutil::MessageFilter& f = node_.filter();
  EXPECT_EQ(f.counts(channels::ROBOT_STATE).foreign, 2u);
  EXPECT_EQ(f.counts(channels::ROBOT_STATE).stale, 0u);
  EXPECT_EQ(f.counts(channels::ROBOT_STATE).restarts, 0u);
  EXPECT_EQ(f.counts(channels::ROBOT_STATE).last_seq, seq_ - 1);
  EXPECT_EQ(f.counts(channels::MOTION_COMMAND).foreign, 1u);
  EXPECT_EQ(f.counts(channels::subsystem_solution("front")).foreign, 1u);
  EXPECT_EQ(f.counts(channels::subsystem_solution("front")).invalid, 0u);
  EXPECT_EQ(f.total_foreign(), 4u);
  EXPECT_EQ(f.total_dropped(), 4u);
  int told = 0;
  for (const auto& e : events_) told += e.find("of another run") != std::string::npos;
  EXPECT_EQ(told, 4);
  EXPECT_NE(node_.summary().find("dropped 4 messages (4 of another run)"), std::string::npos)
      << node_.summary();
}

}  // namespace
}  // namespace concord

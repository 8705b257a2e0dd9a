// The simulator's LCM wiring and clocks, driven in one process over memq:// by a fake coordinator
// that answers each ROBOT_STATE from its handler (which the node's own receive loop runs).

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <concord/joint_command_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/sim_control_t.hpp>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "common/clock/clock.hpp"
#include "simulator/simulator_core.hpp"
#include "simulator/simulator_node.hpp"
#include "simulator_fixture.hpp"

namespace concord::test {
namespace {

using simulator::Clock;
using simulator::SimulatorCore;
using simulator::SimulatorNode;
using simulator::SimulatorOptions;

/// The fake coordinator: records every state; `reply` decides what to send for a state.
class Peer {
 public:
  explicit Peer(lcm::LCM& lcm) : lcm_(lcm) {
    sub_ = lcm_.subscribe(channels::ROBOT_STATE, &Peer::on_state, this);
  }
  ~Peer() { lcm_.unsubscribe(sub_); }

  /// The standing command for a tick (a fresh seq is given by send()).
  static concord::joint_command_t stand(std::int64_t tick) {
    const simulator::JointCommand c = stand_command(static_cast<int>(robot().joints.size()));
    concord::joint_command_t msg{};
    msg.utime = clock::wall_utime();
    msg.tick = tick;
    msg.num_joints = static_cast<int>(c.q_des.size());
    auto to_std = [](const Eigen::VectorXd& v) { return std::vector<double>(v.begin(), v.end()); };
    msg.tau_ff = to_std(c.tau_ff);
    msg.q_des = to_std(c.q_des);
    msg.v_des = to_std(c.v_des);
    msg.kp = to_std(c.kp);
    msg.kd = to_std(c.kd);
    msg.mode = concord::joint_command_t::MODE_NORMAL;
    return msg;
  }

  void send(concord::joint_command_t msg) {
    msg.seq = ++seq_;
    msg.run_id = run_id;
    ASSERT_EQ(lcm_.publish(channels::JOINT_COMMAND, &msg), 0);
  }
  /// Sends msg as of run `other` with the seq the next send() takes (a foreign message must not
  /// take it).
  void send_foreign(concord::joint_command_t msg, std::int64_t other) {
    msg.seq = seq_ + 1;
    msg.run_id = other;
    ASSERT_EQ(lcm_.publish(channels::JOINT_COMMAND, &msg), 0);
  }
  void send_same_seq(const concord::joint_command_t& msg) {
    ASSERT_EQ(lcm_.publish(channels::JOINT_COMMAND, &msg), 0);
  }
  void control(concord::sim_control_t msg) {
    msg.utime = clock::wall_utime();
    msg.seq = ++control_seq_;
    msg.run_id = run_id;
    ASSERT_EQ(lcm_.publish(channels::SIM_CONTROL, &msg), 0);
  }
  /// Publishes msg with its own seq and run id.
  void send_control_as_is(const concord::sim_control_t& msg) {
    ASSERT_EQ(lcm_.publish(channels::SIM_CONTROL, &msg), 0);
  }
  /// The last command sent (with its seq).
  concord::joint_command_t stand_sent(std::int64_t tick) {
    concord::joint_command_t msg = stand(tick);
    msg.seq = ++seq_;
    msg.run_id = run_id;
    EXPECT_EQ(lcm_.publish(channels::JOINT_COMMAND, &msg), 0);
    return msg;
  }

  std::int64_t run_id = 0;  ///< stamped on what send(), control() and stand_sent() publish

  std::vector<concord::robot_state_t> states;
  /// Called once per new tick (not for re-published states of a tick already seen), or for every
  /// state when every_state is set.
  std::function<void(const concord::robot_state_t&)> reply;
  bool every_state = false;

 private:
  void on_state(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    concord::robot_state_t msg{};
    ASSERT_FALSE(lcmutil::decode(rbuf->data, static_cast<int>(rbuf->data_size), msg));
    states.push_back(msg);
    if (every_state) {
      if (reply) reply(msg);
      return;
    }
    if (msg.tick <= last_tick_) return;
    last_tick_ = msg.tick;
    if (reply) reply(msg);
  }

  lcm::LCM& lcm_;
  lcm::Subscription* sub_ = nullptr;
  std::int64_t seq_ = 100, control_seq_ = 0;
  std::int64_t last_tick_ = -1;
};

class SimulatorNodeTest : public ::testing::Test {
 protected:
  SimulatorNodeTest()
      : lcm_("memq://"),
        plant_(robot().config.robot.mjcf, robot().joints, robot().config.robot.feet) {}

  /// Runs a node with options_ and the peer's reply; returns run()'s exit code.
  int run(std::function<void(Peer&, const concord::robot_state_t&)> reply,
          bool every_state = false) {
    core_ = std::make_unique<SimulatorCore>(
        plant_, options_,
        simulator::Output{[this](const std::string& l) { infos_.push_back(l); },
                          [this](const std::string& l) { events_.push_back(l); },
                          {}});
    peer_ = std::make_unique<Peer>(lcm_);
    peer_->reply = [this, reply](const concord::robot_state_t& s) { reply(*peer_, s); };
    peer_->every_state = every_state;
    peer_->run_id = run_id_;
    int code = 0;
    {
      SimulatorNode node(lcm_, *core_, run_id_);
      code = node.run();
      published_ = node.published();
    }
    // The last state to the peer (its answer goes nowhere: the node is gone).
    while (lcm_.handleTimeout(0) > 0) {
    }
    return code;
  }

  /// The first state received for each tick, by tick.
  std::map<std::int64_t, concord::robot_state_t> by_tick() const {
    std::map<std::int64_t, concord::robot_state_t> m;
    for (const auto& s : peer_->states) m.emplace(s.tick, s);
    return m;
  }

  int count_events(const std::string& part) const {
    int n = 0;
    for (const auto& e : events_) n += e.find(part) != std::string::npos;
    return n;
  }

  lcm::LCM lcm_;
  simulator::MujocoPlant plant_;
  SimulatorOptions options_;
  std::unique_ptr<SimulatorCore> core_;
  std::unique_ptr<Peer> peer_;
  std::vector<std::string> infos_, events_;
  std::int64_t published_ = 0;
  std::int64_t run_id_ = 0;  ///< the node's run id (and the peer's)
};

Eigen::VectorXd base_and_joints(const concord::robot_state_t& s) {
  Eigen::VectorXd x(7 + s.q.size());
  for (int k = 0; k < 3; ++k) x[k] = s.base_position[k];
  for (int k = 0; k < 4; ++k) x[3 + k] = s.base_quaternion[k];
  for (std::size_t i = 0; i < s.q.size(); ++i) x[7 + static_cast<Eigen::Index>(i)] = s.q[i];
  return x;
}

// (a) Lockstep: 50 ticks of standing commands.
TEST_F(SimulatorNodeTest, LockstepPublishesConsecutiveTicksAndTheRobotStands) {
  ASSERT_TRUE(lcm_.good());
  options_.duration = 0.5;
  ASSERT_EQ(run([](Peer& p, const concord::robot_state_t& s) { p.send(Peer::stand(s.tick)); }), 0);
  const auto states = by_tick();
  ASSERT_EQ(states.size(), 51u);  // ticks 0..50
  std::int64_t expected_tick = 0;
  for (const auto& [tick, s] : states) {
    EXPECT_EQ(tick, expected_tick++);
    EXPECT_NEAR(s.sim_time, 0.01 * static_cast<double>(tick), 1e-12) << tick;
    EXPECT_EQ(s.num_joints, 12);
    EXPECT_EQ(s.num_feet, 4);
    EXPECT_FALSE(simulator::fallen(base_and_joints(s))) << tick;
    // The keyframe's feet are a few mm above the floor: they land within 20 ms.
    if (tick >= 2) {
      for (int f = 0; f < 4; ++f) EXPECT_EQ(s.contact[f], 1) << "tick " << tick << " foot " << f;
    }
  }
  EXPECT_GT(states.rbegin()->second.base_position[2], 0.34);
  // Every message in order, seq strictly increasing, ticks never going back.
  for (std::size_t i = 1; i < peer_->states.size(); ++i) {
    EXPECT_GT(peer_->states[i].seq, peer_->states[i - 1].seq);
    EXPECT_GE(peer_->states[i].tick, peer_->states[i - 1].tick);
  }
  EXPECT_EQ(published_, static_cast<std::int64_t>(peer_->states.size()));
  const simulator::Statistics& st = core_->statistics();
  EXPECT_EQ(st.ticks, 50);
  EXPECT_EQ(st.applied, 50u);
  EXPECT_EQ(st.dropped(), 0u);
  EXPECT_EQ(st.falls, 0);
  EXPECT_NE(core_->summary_line().find("ticks 50, simulated 0.500 s, commands applied 50"),
            std::string::npos)
      << core_->summary_line();
  // tau is the PD law of the command (finite, within the actuator limits).
  for (double t : states.rbegin()->second.tau) {
    EXPECT_TRUE(std::isfinite(t));
    EXPECT_LE(std::abs(t), 44.4);
  }
}

// (b) Invalid, stale and mismatched commands are counted and dropped; the trajectory is the one
// of the clean run, bit for bit (the lockstep clock is deterministic).
TEST_F(SimulatorNodeTest, BadCommandsAreDroppedAndCountedAndChangeNothing) {
  options_.duration = 0.3;
  ASSERT_EQ(run([](Peer& p, const concord::robot_state_t& s) { p.send(Peer::stand(s.tick)); }), 0);
  const auto clean = by_tick();
  ASSERT_EQ(clean.size(), 31u);

  plant_.reset("stand");
  infos_.clear();
  events_.clear();
  concord::joint_command_t last{};
  ASSERT_EQ(run([&last](Peer& p, const concord::robot_state_t& s) {
              if (s.tick == 10) {
                concord::joint_command_t nan = Peer::stand(s.tick);
                nan.q_des[4] = std::numeric_limits<double>::quiet_NaN();
                p.send(nan);
                concord::joint_command_t short_one = Peer::stand(s.tick);
                short_one.num_joints = 11;
                for (auto* v : {&short_one.tau_ff, &short_one.q_des, &short_one.v_des,
                                &short_one.kp, &short_one.kd})
                  v->resize(11);
                p.send(short_one);
                p.send_same_seq(last);            // a duplicate: stale
                p.send(Peer::stand(s.tick - 1));  // for another tick: mismatched
                concord::joint_command_t wild = Peer::stand(s.tick);
                wild.kp.assign(12, -5.0);  // negative gains: invalid
                p.send(wild);
              }
              last = p.stand_sent(s.tick);
            }),
            0);
  const auto dirty = by_tick();
  ASSERT_EQ(dirty.size(), clean.size());
  for (const auto& [tick, s] : clean) {
    const concord::robot_state_t& d = dirty.at(tick);
    EXPECT_EQ(base_and_joints(d), base_and_joints(s)) << "tick " << tick;
    EXPECT_EQ(d.v, s.v) << "tick " << tick;
  }
  const simulator::Statistics& st = core_->statistics();
  EXPECT_EQ(st.applied, 30u);
  EXPECT_EQ(st.invalid, 3u);
  EXPECT_EQ(st.stale, 1u);
  EXPECT_EQ(st.mismatched, 1u);
  EXPECT_NE(core_->summary_line().find(
                "dropped 5 (invalid 3, stale 1, mismatched 1, ignored 0, foreign 0)"),
            std::string::npos)
      << core_->summary_line();
  // Told when each kind first occurs, once.
  EXPECT_EQ(count_events("dropped a invalid joint command"), 0);
  EXPECT_EQ(count_events("dropped an invalid joint command"), 1);
  EXPECT_EQ(count_events("is nan"), 1);
  EXPECT_EQ(count_events("dropped a stale joint command"), 1);
  EXPECT_EQ(count_events("dropped a mismatched joint command"), 1);
}

// Another run's commands and controls (a replayed log, another launch on the URL), valid and with
// the seq the run's next command takes, are dropped as foreign: the trajectory is the one of the
// clean run, bit for bit, and what the node publishes carries its run id.
TEST_F(SimulatorNodeTest, AnotherRunsMessagesAreDroppedAsForeign) {
  run_id_ = 99;
  options_.duration = 0.3;
  ASSERT_EQ(run([](Peer& p, const concord::robot_state_t& s) { p.send(Peer::stand(s.tick)); }), 0);
  const auto clean = by_tick();
  ASSERT_EQ(clean.size(), 31u);
  for (const auto& s : peer_->states) EXPECT_EQ(s.run_id, 99);

  plant_.reset("stand");
  events_.clear();
  ASSERT_EQ(run([](Peer& p, const concord::robot_state_t& s) {
              if (s.tick == 10) {
                concord::joint_command_t other = Peer::stand(s.tick);
                other.kp.assign(12, 0.0);  // valid, but not the standing command
                p.send_foreign(other, 98);
                p.send_foreign(other, 0);  // a process started without --run-id
                concord::sim_control_t reset{};
                reset.action = concord::sim_control_t::ACTION_RESET;
                reset.seq = 0;
                reset.run_id = 98;  // a replay of another run's reset
                p.send_control_as_is(reset);
              }
              p.send(Peer::stand(s.tick));
            }),
            0);
  const auto dirty = by_tick();
  ASSERT_EQ(dirty.size(), clean.size());
  for (const auto& [tick, s] : clean) {
    EXPECT_EQ(base_and_joints(dirty.at(tick)), base_and_joints(s)) << "tick " << tick;
  }
  const simulator::Statistics& st = core_->statistics();
  EXPECT_EQ(st.applied, 30u);
  EXPECT_EQ(st.foreign, 2u);
  EXPECT_EQ(st.stale, 0u);  // the foreign commands did not take the seq of the next one
  EXPECT_EQ(st.controls_dropped, 1u);
  EXPECT_EQ(st.resets, 0u);
  EXPECT_NE(core_->summary_line().find("dropped 2 (invalid 0, stale 0, mismatched 0, ignored 0, "
                                       "foreign 2)"),
            std::string::npos)
      << core_->summary_line();
  EXPECT_EQ(count_events("dropped a foreign joint command"), 1);
  EXPECT_EQ(count_events("run id 98, this run's 99"), 2);  // the command's and the control's
}

// An undecodable message (another type) on JOINT_COMMAND is invalid too.
TEST_F(SimulatorNodeTest, UndecodableCommandIsInvalid) {
  options_.duration = 0.05;
  ASSERT_EQ(run([this](Peer& p, const concord::robot_state_t& s) {
              if (s.tick == 2) lcm_.publish(channels::JOINT_COMMAND, &s);
              p.send(Peer::stand(s.tick));
            }),
            0);
  EXPECT_EQ(core_->statistics().invalid, 1u);
  EXPECT_EQ(core_->statistics().applied, 5u);
  EXPECT_EQ(count_events("joint_command_t: "), 1);
}

// Lockstep without a peer: the state is re-published (same tick, new seq) until the timeout,
// then the safe stop runs (the ticks go on) and run() returns 3.
TEST_F(SimulatorNodeTest, LockstepRepublishesAndTimesOut) {
  options_.republish_period = 0.05;
  options_.command_timeout = 0.3;
  ASSERT_EQ(run([](Peer&, const concord::robot_state_t&) {}), simulator::EXIT_COMMAND_TIMEOUT);
  std::size_t waiting = 0;
  while (waiting < peer_->states.size() && peer_->states[waiting].tick == 0) ++waiting;
  EXPECT_GE(waiting, 3u);  // about 6
  for (std::size_t i = 0; i < peer_->states.size(); ++i) {
    EXPECT_EQ(peer_->states[i].seq, static_cast<std::int64_t>(i));
    if (i >= waiting) {
      EXPECT_EQ(peer_->states[i].tick, static_cast<std::int64_t>(i - waiting + 1));
      EXPECT_EQ(peer_->states[i].mode, concord::robot_state_t::MODE_SAFE_STOP);
    }
  }
  EXPECT_EQ(count_events("no joint command for tick 0 in 0.3 s"), 1);
  EXPECT_TRUE(core_->at_rest());
}

// A command that comes only after the state was re-published (the first one "lost") is applied.
TEST_F(SimulatorNodeTest, LockstepWaitsForALateCommand) {
  options_.republish_period = 0.02;
  options_.duration = 0.05;
  std::map<std::int64_t, int> seen;
  ASSERT_EQ(run(
                [&seen](Peer& p, const concord::robot_state_t& s) {
                  if (++seen[s.tick] == 2) p.send(Peer::stand(s.tick));
                },
                true),
            0);
  EXPECT_EQ(core_->statistics().applied, 5u);
  EXPECT_EQ(core_->statistics().dropped(), 0u);
  EXPECT_EQ(seen.size(), 6u);
  for (const auto& [tick, n] : seen) EXPECT_GE(n, tick < 5 ? 2 : 1) << tick;
}

// (c) Realtime: commands for 0.3 s, then none: the safe stop after about the deadline, the robot
// lowered onto its belly (the states say so: mode, floor contact), never a fall.
TEST_F(SimulatorNodeTest, RealtimeStaleCommandMeansTheSafeStop) {
  options_.clock = Clock::kRealtime;
  options_.duration = 2.5;
  options_.deadline = 0.05;
  options_.safe_stop =
      simulator::safe_stop_options(robot().config.safe_stop, robot().joints, stand_joints());
  options_.quiet = true;
  ASSERT_EQ(run([](Peer& p, const concord::robot_state_t& s) {
              if (s.tick < 30) p.send(Peer::stand(s.tick));
            }),
            0);
  const auto states = by_tick();
  EXPECT_EQ(states.size(), 251u);  // every tick published, in order
  ASSERT_EQ(count_events("safe stop at"), 1);
  std::string line;
  for (const auto& e : events_)
    if (e.find("safe stop at") != std::string::npos) line = e;
  double t = 0, ms = 0;
  ASSERT_EQ(std::sscanf(line.c_str(),
                        "concord_simulator: safe stop at t = %lf s (no joint command for %lf ms)",
                        &t, &ms),
            2)
      << line;
  EXPECT_GE(ms, 50);
  EXPECT_LT(ms, 1000);  // generous: "within about the deadline" on a loaded machine
  EXPECT_GE(t, 0.29);
  EXPECT_LT(t, 1.0);
  const concord::robot_state_t& end = states.rbegin()->second;
  EXPECT_EQ(end.mode, concord::robot_state_t::MODE_SAFE_STOP);
  EXPECT_EQ(end.floor_contact, concord::robot_state_t::FLOOR_TRUNK);
  EXPECT_LT(end.base_position[2], 0.08);
  EXPECT_EQ(core_->statistics().falls, 0);
}

// Lockstep: no command within command_timeout: the safe stop runs until the robot rests (no
// command awaited), then exit 3.
TEST_F(SimulatorNodeTest, LockstepTimeoutEndsInTheSafeStop) {
  options_.command_timeout = 0.2;
  options_.safe_stop =
      simulator::safe_stop_options(robot().config.safe_stop, robot().joints, stand_joints());
  options_.quiet = true;
  EXPECT_EQ(run([](Peer& p, const concord::robot_state_t& s) {
              if (s.tick < 20) p.send(Peer::stand(s.tick));
            }),
            simulator::EXIT_COMMAND_TIMEOUT);
  EXPECT_EQ(
      count_events("(no joint command for tick 20 in 0.2 s (lockstep clock; exit 3 at rest))"), 1);
  EXPECT_TRUE(core_->at_rest());
  const concord::robot_state_t end = by_tick().rbegin()->second;  // a copy: the map is a temporary
  EXPECT_EQ(end.floor_contact, concord::robot_state_t::FLOOR_TRUNK);
  EXPECT_EQ(core_->statistics().falls, 0);
}

// Realtime: the clock starts with the first command (the controller's cold first tick takes
// seconds): before it, tick 0 is re-published, the robot holding its posture; without one within
// command_timeout, the safe stop and exit 3.
TEST_F(SimulatorNodeTest, RealtimeWaitsForTheFirstCommand) {
  options_.clock = Clock::kRealtime;
  options_.duration = 5;
  options_.command_timeout = 0.3;
  options_.quiet = true;
  ASSERT_EQ(run([](Peer&, const concord::robot_state_t&) {}), simulator::EXIT_COMMAND_TIMEOUT);
  std::size_t waiting = 0;
  while (waiting < peer_->states.size() && peer_->states[waiting].tick == 0) ++waiting;
  EXPECT_GE(waiting, 3u);  // re-published every 0.05 s
  EXPECT_GT(peer_->states[waiting - 1].base_position[2], 0.34);
  EXPECT_EQ(count_events("safe stop at t = 0.000 s"), 1);
  EXPECT_TRUE(core_->at_rest());
}

// Realtime: with a command for tick 0 the clock starts and runs to the duration.
TEST_F(SimulatorNodeTest, RealtimeStartsWithTheFirstCommand) {
  options_.clock = Clock::kRealtime;
  options_.duration = 0.3;
  options_.quiet = true;
  ASSERT_EQ(run([](Peer& p, const concord::robot_state_t& s) { p.send(Peer::stand(s.tick)); }), 0);
  EXPECT_EQ(count_events("safe stop"), 0);
  EXPECT_EQ(core_->tick(), 30);
  EXPECT_GT(by_tick().rbegin()->second.base_position[2], 0.34);
}

// Realtime at a real-time factor of 0.5: the same ticks take twice the wall-clock time (a lower
// bound: the clock sleeps to each timestep's due time).
TEST_F(SimulatorNodeTest, RealtimeAtHalfSpeedTakesTwiceTheWallClockTime) {
  options_.clock = Clock::kRealtime;
  options_.real_time_factor = 0.5;
  options_.duration = 0.3;
  options_.quiet = true;
  const auto start = clock::Steady::now();
  ASSERT_EQ(run([](Peer& p, const concord::robot_state_t& s) { p.send(Peer::stand(s.tick)); }), 0);
  const double wall = clock::seconds_since(start);
  EXPECT_EQ(core_->tick(), 30);
  EXPECT_EQ(count_events("safe stop"), 0);  // every tick commanded
  EXPECT_GE(wall, 0.6);
}

// (d) A push of 100 N for 0.2 s moves the trunk; a reset brings it back to the keyframe, the
// ticks and the sim time going on.
TEST_F(SimulatorNodeTest, PushMovesTheTrunkAndResetBringsItBack) {
  options_.duration = 1.0;
  concord::sim_control_t push{};
  push.action = concord::sim_control_t::ACTION_PUSH;
  push.force[0] = 100;
  push.force[1] = push.force[2] = 0;
  push.duration = 0.2;
  concord::sim_control_t reset{};
  reset.action = concord::sim_control_t::ACTION_RESET;
  reset.force[0] = reset.force[1] = reset.force[2] = 0;
  reset.duration = 0;
  concord::sim_control_t bad_reset = reset;
  bad_reset.keyframe = "no_such_keyframe";
  concord::sim_control_t bad_push = push;
  bad_push.duration = -1;
  ASSERT_EQ(run([&](Peer& p, const concord::robot_state_t& s) {
              if (s.tick == 20) p.control(push);
              if (s.tick == 50) {
                p.control(bad_reset);
                p.control(bad_push);
              }
              if (s.tick == 60) p.control(reset);
              p.send(Peer::stand(s.tick));
            }),
            0);
  const auto states = by_tick();
  const double x20 = states.at(20).base_position[0];
  const double x50 = states.at(50).base_position[0];
  EXPECT_GT(x50 - x20, 0.01) << "x " << x20 << " -> " << x50;

  // The state of tick 60 published again right after the reset: the keyframe.
  const concord::robot_state_t* after_reset = nullptr;
  for (const auto& s : peer_->states)
    if (s.tick == 60 && std::abs(s.base_position[0]) < 1e-9) after_reset = &s;
  ASSERT_NE(after_reset, nullptr);
  EXPECT_NEAR(after_reset->base_position[2], kStandHeight, 1e-9);
  EXPECT_NEAR(after_reset->sim_time, 0.6, 1e-12);
  EXPECT_NEAR(states.at(70).base_position[0], 0, 0.01);
  EXPECT_NEAR(states.at(70).base_position[2], kStandHeight, 0.03);
  // Ticks and time continue.
  std::int64_t expected = 0;
  for (const auto& [tick, s] : states) {
    EXPECT_EQ(tick, expected++);
    EXPECT_NEAR(s.sim_time, 0.01 * static_cast<double>(tick), 1e-12);
  }
  EXPECT_EQ(states.size(), 101u);
  const simulator::Statistics& st = core_->statistics();
  EXPECT_EQ(st.pushes, 1u);
  EXPECT_EQ(st.resets, 1u);
  EXPECT_EQ(st.controls_dropped, 2u);
  EXPECT_EQ(st.applied, 100u);
  EXPECT_EQ(count_events("push (100.0, 0.0, 0.0) N for 0.200 s"), 1);
  EXPECT_EQ(count_events("reset to keyframe 'stand'"), 1);
  EXPECT_EQ(count_events("no_such_keyframe"), 1);
}

}  // namespace
}  // namespace concord::test

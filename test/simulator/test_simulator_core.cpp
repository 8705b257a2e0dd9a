// The simulator's logic without LCM: command line, ticks and sim time, the hold, the realtime
// watchdog (driven with made-up wall times), counters, resets, falls, determinism.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "simulator/command_line.hpp"
#include "simulator/simulator_core.hpp"
#include "simulator_fixture.hpp"

namespace concord::test {
namespace {

using simulator::Clock;
using simulator::CommandLine;
using simulator::Drop;
using simulator::Mode;
using simulator::SimulatorCore;
using simulator::SimulatorOptions;

CommandLine parse(std::vector<const char*> args) {
  args.insert(args.begin(), "concord_simulator");
  return simulator::parse_command_line(static_cast<int>(args.size()), args.data());
}

std::string parse_error(std::vector<const char*> args) {
  try {
    parse(std::move(args));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SimulatorCommandLine, Defaults) {
  const CommandLine cl = parse({"--config", "robot.yaml"});
  EXPECT_EQ(cl.config, "robot.yaml");
  EXPECT_EQ(cl.options.clock, Clock::kLockstep);
  EXPECT_EQ(cl.options.rate, 100);
  EXPECT_EQ(cl.options.duration, 0);
  EXPECT_EQ(cl.options.deadline, 0.1);
  EXPECT_EQ(cl.options.command_timeout, 60);
  EXPECT_FALSE(cl.viewer);
  EXPECT_FALSE(cl.options.quiet);
  EXPECT_TRUE(cl.lcm_url.empty());
  EXPECT_EQ(cl.run_id, 0);
  EXPECT_FALSE(cl.help);
}

TEST(SimulatorCommandLine, EveryOption) {
  const CommandLine cl = parse({"--config=a.yaml",
                                "--clock",
                                "realtime",
                                "--rate",
                                "200",
                                "--duration=2.5",
                                "--real-time-factor",
                                "0.5",
                                "--deadline",
                                "0.2",
                                "--hold-kp",
                                "150",
                                "--hold-kd",
                                "6",
                                "--command-timeout",
                                "5",
                                "--viewer",
                                "--lcm-url",
                                "memq://",
                                "--quiet"});
  EXPECT_EQ(cl.config, "a.yaml");
  EXPECT_EQ(cl.options.clock, Clock::kRealtime);
  EXPECT_EQ(cl.options.rate, 200);
  EXPECT_EQ(cl.options.duration, 2.5);
  EXPECT_EQ(cl.options.real_time_factor, 0.5);
  EXPECT_EQ(cl.options.deadline, 0.2);
  EXPECT_EQ(cl.options.hold_kp, 150);
  EXPECT_EQ(cl.options.hold_kd, 6);
  EXPECT_EQ(cl.options.command_timeout, 5);
  EXPECT_TRUE(cl.viewer);
  EXPECT_EQ(cl.lcm_url, "memq://");
  EXPECT_TRUE(cl.options.quiet);
  // 2^62 - 1: the largest run id launch.sh draws.
  EXPECT_EQ(parse({"--config", "a", "--run-id", "4611686018427387903"}).run_id,
            4611686018427387903);
  EXPECT_TRUE(parse({"--help"}).help);  // no --config needed
}

TEST(SimulatorCommandLine, MismatchOptions) {
  const CommandLine cl =
      parse({"--config", "a", "--trunk-mass-scale", "1.05", "--payload", "1,0.1,-0.05,0.02",
             "--friction", "0.6", "--latency-ticks", "1", "--perturb-seed", "3"});
  EXPECT_EQ(cl.options.mismatch.trunk_mass_scale, 1.05);
  EXPECT_EQ(cl.options.mismatch.payload_mass, 1.0);
  EXPECT_EQ(cl.options.mismatch.payload_position, Eigen::Vector3d(0.1, -0.05, 0.02));
  EXPECT_EQ(cl.options.mismatch.friction, 0.6);
  EXPECT_EQ(cl.options.latency_ticks, 1);
  EXPECT_EQ(cl.options.perturbation_seed, 3u);
  EXPECT_FALSE(parse({"--config", "a"}).options.mismatch.any());
  EXPECT_NE(parse_error({"--config", "a", "--payload", "1,2,3"}).find("KG,X,Y,Z"),
            std::string::npos);
  EXPECT_NE(parse_error({"--config", "a", "--perturb-seed", "-1"}).find("--perturb-seed"),
            std::string::npos);
}

TEST(SimulatorCommandLine, ErrorsNameTheOption) {
  EXPECT_NE(parse_error({}).find("--config"), std::string::npos);
  EXPECT_NE(parse_error({"--config", "a", "--rate", "fast"}).find("--rate fast"),
            std::string::npos);
  EXPECT_NE(parse_error({"--config", "a", "--rate"}).find("--rate needs a value"),
            std::string::npos);
  EXPECT_NE(parse_error({"--config", "a", "--clock", "slow"}).find("--clock slow"),
            std::string::npos);
  EXPECT_NE(parse_error({"--config", "a", "--frobnicate"}).find("--frobnicate"), std::string::npos);
  EXPECT_NE(parse_error({"--config", "a", "--quiet=yes"}).find("--quiet"), std::string::npos);
  EXPECT_NE(parse_error({"--config", "a", "--duration", "nan"}).find("--duration"),
            std::string::npos);
}

class SimulatorCoreTest : public ::testing::Test {
 protected:
  SimulatorCoreTest()
      : plant_(robot().config.robot.mjcf, robot().joints, robot().config.robot.feet) {}

  SimulatorOptions options_;
  simulator::MujocoPlant plant_;
  std::vector<std::string> events_, infos_;
  simulator::Output output() {
    return {[this](const std::string& l) { infos_.push_back(l); },
            [this](const std::string& l) { events_.push_back(l); },
            {}};
  }
  int count_events(const std::string& part) const {
    int n = 0;
    for (const auto& e : events_) n += e.find(part) != std::string::npos;
    return n;
  }
};

TEST_F(SimulatorCoreTest, OptionsOutOfRangeAreRejected) {
  auto rejects = [&](SimulatorOptions o, const std::string& part) {
    try {
      SimulatorCore core(plant_, o);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << part;
  };
  SimulatorOptions o;
  o.rate = 300;  // 3.33 timesteps
  rejects(o, "--rate 300");
  o = {};
  o.rate = -1;
  rejects(o, "--rate");
  o = {};
  o.duration = -1;
  rejects(o, "--duration");
  o = {};
  o.real_time_factor = 0;
  rejects(o, "--real-time-factor 0");
  o = {};
  o.deadline = 0;
  rejects(o, "--deadline");
  o = {};
  o.safe_stop.lower_time = -1;
  rejects(o, "safe stop");
  o = {};
  o.safe_stop.rest = Eigen::VectorXd::Zero(3);
  rejects(o, "safe stop");
  o = {};
  o.rate = 200;
  EXPECT_EQ(SimulatorCore(plant_, o).substeps(), 5);
}

TEST_F(SimulatorCoreTest, ModelMismatchChangesThePlantOnly) {
  const mjModel_* m = plant_.model();
  const int trunk = plant_.trunk_body();
  const double mass = plant_.total_mass(), trunk_mass = m->body_mass[trunk];
  const Eigen::Vector3d com(m->body_ipos[3 * trunk], m->body_ipos[3 * trunk + 1],
                            m->body_ipos[3 * trunk + 2]);
  options_.mismatch.trunk_mass_scale = 1.05;
  options_.mismatch.payload_mass = 1.0;
  options_.mismatch.payload_position = Eigen::Vector3d(0.15, 0.05, 0.0);
  options_.mismatch.friction = 0.6;
  SimulatorCore core(plant_, options_, output());
  EXPECT_NEAR(plant_.total_mass(), mass + 0.05 * trunk_mass + 1.0, 1e-9);
  // The trunk's centre of mass moves toward the payload by its share of the new mass.
  const Eigen::Vector3d expected =
      (1.05 * trunk_mass * com + Eigen::Vector3d(0.15, 0.05, 0.0)) / (1.05 * trunk_mass + 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m->body_ipos[3 * trunk + i], expected[i], 1e-12);
  // Held in its posture, the heavier robot still stands (the hold's gains carry it).
  for (int k = 0; k < 100; ++k) core.advance_tick();
  EXPECT_GT(core.state().q[2], 0.3);
  // Out-of-range values are refused, naming what is wrong.
  simulator::MujocoPlant other(robot().config.robot.mjcf, robot().joints,
                               robot().config.robot.feet);
  SimulatorOptions bad;
  bad.mismatch.trunk_mass_scale = 0;
  EXPECT_THROW(SimulatorCore(other, bad), std::invalid_argument);
  bad = {};
  bad.mismatch.friction = -1;
  EXPECT_THROW(SimulatorCore(other, bad), std::invalid_argument);
  bad = {};
  bad.latency_ticks = -1;
  EXPECT_THROW(SimulatorCore(other, bad), std::invalid_argument);
  // One mismatch per plant: a second would compound the first.
  EXPECT_THROW(SimulatorCore(plant_, options_), std::invalid_argument);
}

TEST_F(SimulatorCoreTest, LatencyAppliesEachCommandOneTickLate) {
  options_.latency_ticks = 1;
  SimulatorCore core(plant_, options_, output());
  const int n = core.num_joints();
  auto torque = [&](double tau) {  // a pure feed-forward command, distinct per tick
    simulator::JointCommand c = stand_command(n, 0, 0);
    c.tau_ff.setConstant(n, tau);
    return c;
  };
  core.apply(torque(1.0), 0, 0);
  EXPECT_EQ(core.mode(), Mode::kHold);  // nothing applied yet: the hold goes on
  core.advance_tick();
  EXPECT_GT((core.state().tau.array() - 1.0).abs().maxCoeff(), 1e-3);
  core.apply(torque(2.0), 0, 1);
  EXPECT_EQ(core.mode(), Mode::kCommand);
  core.advance_tick();
  EXPECT_TRUE(core.state().tau.isApproxToConstant(1.0, 1e-12));  // the command of tick 0
  core.apply(torque(3.0), 0, 2);
  core.advance_tick();
  EXPECT_TRUE(core.state().tau.isApproxToConstant(2.0, 1e-12));
  EXPECT_EQ(core.state().command_age, 2);  // tick 3 now, the command in force is tick 1's
}

TEST_F(SimulatorCoreTest, PerturbedStartIsSeeded) {
  options_.perturbation_seed = 7;
  SimulatorCore a(plant_, options_, output());
  const simulator::PlantState sa = a.state();
  simulator::MujocoPlant other(robot().config.robot.mjcf, robot().joints,
                               robot().config.robot.feet);
  SimulatorCore b(other, options_, output());
  EXPECT_EQ(sa.q, b.state().q);  // the same seed, the same start
  const Eigen::VectorXd dq = sa.q.tail(a.num_joints()) - stand_joints();
  EXPECT_GT(dq.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LE(dq.cwiseAbs().maxCoeff(), 0.03 + 1e-12);
  EXPECT_LE(std::abs(sa.q[2] - kStandHeight), 0.005 + 1e-12);
  EXPECT_EQ(sa.v.norm(), 0.0);
}

TEST_F(SimulatorCoreTest, TicksAndSimTime) {
  options_.duration = 0.5;
  SimulatorCore core(plant_, options_, output());
  EXPECT_EQ(core.substeps(), 10);
  EXPECT_EQ(core.tick(), 0);
  EXPECT_EQ(core.sim_time(), 0.0);
  int ticks = 0;
  while (!core.finished()) {
    int steps = 1;
    while (!core.step()) ++steps;
    EXPECT_EQ(steps, 10);
    ++ticks;
    EXPECT_EQ(core.tick(), ticks);
    EXPECT_NEAR(core.sim_time(), 0.01 * ticks, 1e-12);
    EXPECT_EQ(core.state().time, core.sim_time());
  }
  EXPECT_EQ(ticks, 50);
  EXPECT_EQ(core.statistics().ticks, 50);
}

TEST_F(SimulatorCoreTest, HoldKeepsTheRobotStandingBeforeTheFirstCommand) {
  options_.progress_period = 0.5;
  SimulatorCore core(plant_, options_, output());
  EXPECT_NEAR(core.state().q[2], kStandHeight, 1e-9);
  EXPECT_TRUE(core.state().q.tail(core.num_joints()).isApprox(stand_joints(), 1e-12));
  for (int k = 0; k < 200; ++k) core.advance_tick();  // 2 s
  const simulator::PlantState s = core.state();
  EXPECT_EQ(core.mode(), Mode::kHold);
  EXPECT_FALSE(simulator::fallen(s.q));
  EXPECT_GT(s.q[2], 0.34);
  EXPECT_EQ(core.statistics().falls, 0);
  for (bool c : s.contact) EXPECT_TRUE(c);
  // Progress every 0.5 s simulated.
  ASSERT_EQ(infos_.size(), 4u);
  EXPECT_NE(infos_[0].find("t 0.500 s"), std::string::npos) << infos_[0];
  EXPECT_NE(infos_[3].find("tick 200  mode hold"), std::string::npos) << infos_[3];
}

TEST_F(SimulatorCoreTest, QuietPrintsNoProgress) {
  options_.quiet = true;
  SimulatorCore core(plant_, options_, output());
  for (int k = 0; k < 150; ++k) core.advance_tick();
  EXPECT_TRUE(infos_.empty());
}

/// The safe stop of config/aliengo.yaml.
simulator::SafeStopOptions config_safe_stop() {
  return simulator::safe_stop_options(robot().config.safe_stop, robot().joints, stand_joints());
}

TEST_F(SimulatorCoreTest, WatchdogStartsTheSafeStopAfterTheDeadlineOnlyOnceACommandCame) {
  options_.clock = Clock::kRealtime;
  options_.deadline = 0.05;
  std::vector<simulator::HealthEvent> health;
  simulator::Output out = output();
  out.health = [&](const simulator::HealthEvent& e) { health.push_back(e); };
  SimulatorCore core(plant_, options_, out);
  const int n = core.num_joints();
  core.check_deadline(10.0);  // no command yet: keep holding however long
  EXPECT_EQ(core.mode(), Mode::kHold);

  core.apply(stand_command(n), 100.0);
  EXPECT_EQ(core.mode(), Mode::kCommand);
  core.advance_tick();
  core.check_deadline(100.04);
  EXPECT_EQ(core.mode(), Mode::kCommand);
  core.check_deadline(100.07);
  EXPECT_EQ(core.mode(), Mode::kSafeStop);
  EXPECT_TRUE(core.in_safe_stop());
  ASSERT_EQ(count_events("safe stop at"), 1);
  EXPECT_EQ(events_.back(),
            "concord_simulator: safe stop at t = 0.010 s (no joint command for 70 ms): lowering "
            "the robot onto its belly");
  core.check_deadline(100.5);  // one line, not one per step
  EXPECT_EQ(count_events("safe stop at"), 1);
  ASSERT_EQ(health.size(), 2u);
  EXPECT_EQ(health[0].kind, control::HealthKind::kPeerSilent);
  EXPECT_EQ(health[0].subject, "coordinator");
  EXPECT_EQ(health[1].kind, control::HealthKind::kSafeStop);
  EXPECT_EQ(core.statistics().safe_stops, 1);
  EXPECT_NEAR(core.statistics().safe_stop_time, 0.01, 1e-12);

  // Commands are ignored from now on; only a reset ends the safe stop.
  core.apply(stand_command(n), 101.0);
  EXPECT_EQ(core.mode(), Mode::kSafeStop);
  EXPECT_EQ(core.statistics().ignored, 1u);
  EXPECT_EQ(core.statistics().watchdog_trips, 1u);
  EXPECT_EQ(core.statistics().applied, 1u);
  core.reset("stand");
  EXPECT_EQ(core.mode(), Mode::kHold);
  core.apply(stand_command(n), 102.0);
  EXPECT_EQ(core.mode(), Mode::kCommand);
}

// docs/faults.md: from standing, and from a limp fall in progress... the robot ends on its
// belly, legs folded, roll and pitch within 20 degrees, nothing but the feet and the trunk on the
// floor, and never counted as a fall.
TEST_F(SimulatorCoreTest, TheSafeStopLaysTheRobotOnItsBelly) {
  options_.safe_stop = config_safe_stop();
  std::vector<simulator::HealthEvent> health;
  simulator::Output out = output();
  out.health = [&](const simulator::HealthEvent& e) { health.push_back(e); };
  SimulatorCore core(plant_, options_, out);
  const int n = core.num_joints();
  core.apply(stand_command(n), 0);
  for (int k = 0; k < 50; ++k) core.advance_tick();
  simulator::JointCommand stop = stand_command(n);
  stop.safe_stop = true;
  core.apply(stop, 0.5);
  EXPECT_EQ(core.mode(), Mode::kSafeStop);
  EXPECT_EQ(count_events("commanded by the controller"), 1);
  for (int k = 0; k < 250; ++k) core.advance_tick();
  EXPECT_TRUE(core.at_rest());
  const simulator::PlantState s = core.state();
  double roll = 0, pitch = 0;
  control::roll_pitch(s.q[3], s.q[4], s.q[5], s.q[6], roll, pitch);
  EXPECT_LT(s.q[2], 0.08);  // the trunk box's half height is 0.056 m
  EXPECT_LT(std::abs(roll), 20 * M_PI / 180);
  EXPECT_LT(std::abs(pitch), 20 * M_PI / 180);
  EXPECT_EQ(s.mode, Mode::kSafeStop);
  EXPECT_EQ(s.floor_contact, control::FloorContact::kTrunk);
  EXPECT_EQ(s.floor_contacts, std::vector<std::string>{"trunk_geom"});
  EXPECT_FALSE(simulator::fallen(s));
  EXPECT_EQ(core.statistics().falls, 0);
  EXPECT_LT((s.q.tail(n) - config_safe_stop().rest).cwiseAbs().maxCoeff(), 0.15);
  // The floor-contact log: the trunk came down once.
  int trunk_down = 0;
  for (const auto& e : health) {
    if (e.kind == control::HealthKind::kFloorContact && e.subject == "trunk_geom") ++trunk_down;
  }
  EXPECT_EQ(trunk_down, 1);
}

TEST_F(SimulatorCoreTest, CommandedDampingMode) {
  SimulatorCore core(plant_, options_, output());
  simulator::JointCommand c = stand_command(core.num_joints(), 0, 7);
  c.damping = true;
  core.apply(c, 0);
  EXPECT_EQ(core.mode(), Mode::kDamping);
  for (int k = 0; k < 49; ++k) core.step();
  const simulator::PlantState before = core.state();
  core.step();
  const simulator::PlantState after = core.state();
  EXPECT_GT(before.v.tail(core.num_joints()).norm(), 0.1);  // sagging, so the law is visible
  for (int i = 0; i < core.num_joints(); ++i)
    EXPECT_NEAR(after.tau[i], -7.0 * before.v[6 + i], 1e-12) << i;
  EXPECT_NEAR(core.statistics().damping_time, 0.05, 1e-9);
}

TEST_F(SimulatorCoreTest, DropsAreCountedAndToldOncePerKind) {
  SimulatorCore core(plant_, options_, output());
  core.drop(Drop::kInvalid, "joint_command_t.q_des[0] is nan");
  core.drop(Drop::kInvalid, "joint_command_t.num_joints is 3");
  core.drop(Drop::kStale, "seq 4 after seq 4");
  core.drop(Drop::kMismatched, "tick 3 while awaiting tick 4");
  core.drop(Drop::kForeign, "run id 8, this run's 9");
  core.drop(Drop::kForeign, "run id 0, this run's 9");
  core.drop_control("sim_control_t.action is 9");
  const simulator::Statistics& st = core.statistics();
  EXPECT_EQ(st.invalid, 2u);
  EXPECT_EQ(st.stale, 1u);
  EXPECT_EQ(st.mismatched, 1u);
  EXPECT_EQ(st.foreign, 2u);
  EXPECT_EQ(st.dropped(), 6u);
  EXPECT_EQ(st.controls_dropped, 1u);
  ASSERT_EQ(events_.size(), 5u);
  EXPECT_NE(events_[0].find("invalid joint command"), std::string::npos);
  EXPECT_NE(events_[0].find("q_des[0] is nan"), std::string::npos);
  EXPECT_NE(events_[3].find("dropped a foreign joint command"), std::string::npos) << events_[3];
  EXPECT_NE(events_[3].find("run id 8, this run's 9"), std::string::npos) << events_[3];
  EXPECT_NE(core.summary_line().find(
                "dropped 6 (invalid 2, stale 1, mismatched 1, ignored 0, foreign 2)"),
            std::string::npos)
      << core.summary_line();
}

TEST_F(SimulatorCoreTest, ResetKeepsTicksAndTimeAndRejectsUnknownKeyframes) {
  SimulatorCore core(plant_, options_, output());
  core.push({0, 80, 0}, 0.3);
  for (int k = 0; k < 40; ++k) core.advance_tick();
  const simulator::PlantState pushed = core.state();
  EXPECT_GT(std::abs(pushed.q[1]), 0.02);  // moved sideways

  EXPECT_THROW(core.reset("no_such_keyframe"), std::runtime_error);
  EXPECT_EQ(core.state().q, pushed.q);  // unchanged

  core.reset("");  // "stand"
  const simulator::PlantState s = core.state();
  EXPECT_NEAR(s.q[1], 0, 1e-12);
  EXPECT_NEAR(s.q[2], kStandHeight, 1e-9);
  EXPECT_EQ(core.tick(), 40);
  EXPECT_NEAR(core.sim_time(), 0.4, 1e-12);
  EXPECT_EQ(core.mode(), Mode::kHold);
  core.advance_tick();
  EXPECT_EQ(core.tick(), 41);
  EXPECT_NEAR(core.sim_time(), 0.41, 1e-12);
  EXPECT_EQ(core.statistics().resets, 1u);
  EXPECT_EQ(core.statistics().pushes, 1u);
}

TEST_F(SimulatorCoreTest, FallsAreCountedOnce) {
  SimulatorCore core(plant_, options_, output());
  core.apply(stand_command(core.num_joints(), 0, 0), 0);  // limp: the robot collapses
  for (int k = 0; k < 150 && core.statistics().falls == 0; ++k) core.advance_tick();
  EXPECT_EQ(core.statistics().falls, 1);
  EXPECT_EQ(count_events("the robot fell"), 1);
  for (int k = 0; k < 30; ++k) core.advance_tick();
  EXPECT_EQ(core.statistics().falls, 1);  // still down: the same fall
  core.reset("stand");
  EXPECT_FALSE(simulator::fallen(core.state().q));
}

TEST(SimulatorFall, ThresholdsOfTheConventions) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(19);
  q[2] = 0.3;
  q[3] = 1;
  EXPECT_FALSE(simulator::fallen(q));
  q[2] = 0.19;
  EXPECT_TRUE(simulator::fallen(q));
  q[2] = 0.3;
  auto rotate = [&](double angle_deg, const Eigen::Vector3d& axis) {
    const Eigen::Quaterniond r(Eigen::AngleAxisd(angle_deg * M_PI / 180, axis));
    q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  };
  rotate(44, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(simulator::fallen(q));
  rotate(46, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(simulator::fallen(q));
  rotate(-46, Eigen::Vector3d::UnitY());
  EXPECT_TRUE(simulator::fallen(q));
  rotate(170, Eigen::Vector3d::UnitZ());  // yaw alone is no fall
  EXPECT_FALSE(simulator::fallen(q));
  // A scenario's own rule (the two-foot motions: roll alone): pitched 60 degrees is no fall,
  // rolled 46 still is.
  const control::FallRule roll_only = control::parse_fall_rule("0,45,90");
  rotate(-60, Eigen::Vector3d::UnitY());
  EXPECT_TRUE(simulator::fallen(q));
  EXPECT_FALSE(simulator::fallen(q, roll_only));
  rotate(46, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(simulator::fallen(q, roll_only));
  q[2] = 0.1;
  rotate(0, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(simulator::fallen(q, roll_only));  // no height limit
  // Roll is the sideways tilt, sound however far the trunk pitches: nearly upright (85 degrees
  // nose-up), tilted sideways about the world's x axis by 10 degrees is no fall (its Euler roll
  // is beyond 45), by 46 it is.
  auto upright_tilted = [&](double tilt_deg) {
    const Eigen::Quaterniond r =
        Eigen::Quaterniond(Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d::UnitX())) *
        Eigen::Quaterniond(Eigen::AngleAxisd(-85 * M_PI / 180, Eigen::Vector3d::UnitY()));
    q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
    double roll = 0, pitch = 0;
    control::roll_pitch(r.w(), r.x(), r.y(), r.z(), roll, pitch);
    return roll;
  };
  const double euler_roll = upright_tilted(10);
  EXPECT_GT(std::abs(euler_roll), 45 * M_PI / 180);
  EXPECT_NEAR(control::sideways_tilt(q[3], q[4], q[5], q[6]), 10 * M_PI / 180, 1e-9);
  EXPECT_FALSE(simulator::fallen(q, roll_only));
  upright_tilted(46);
  EXPECT_TRUE(simulator::fallen(q, roll_only));
  // At zero pitch the tilt is the roll.
  rotate(30, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(control::sideways_tilt(q[3], q[4], q[5], q[6]), 30 * M_PI / 180, 1e-12);
}

TEST(SimulatorDeterminism, SameCommandsGiveTheSameTrajectory) {
  auto run = [] {
    simulator::MujocoPlant plant(robot().config.robot.mjcf, robot().joints,
                                 robot().config.robot.feet);
    SimulatorCore core(plant, {});
    std::vector<Eigen::VectorXd> trajectory;
    for (int k = 0; k < 60; ++k) {
      simulator::JointCommand c = stand_command(core.num_joints());
      c.q_des[1] += 0.2 * std::sin(0.1 * k);
      core.apply(c, 0);
      if (k == 20) core.push({30, 0, 0}, 0.1);
      core.advance_tick();
      trajectory.push_back(core.state().q);
    }
    return trajectory;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << "tick " << k;
}

// The Z1's wrist roll has 1.8e-4 kg m^2 about its axis: one explicit step of the hold's kd 5 at
// the 1 ms step would reverse and amplify its velocity 26-fold (it chattered from limit to limit
// at +-10 N m and its reaction tipped the centralized stand). The plant caps kd at M_ii / dt.
TEST(MujocoPlantDamping, TheArmsWristHeldWithTheHoldGainsStaysStill) {
  const config::Config arm = config::load(CONCORD_CONFIG_DIR "/aliengo_z1.yaml");
  const std::vector<std::string> joints = rbd::build_model(arm.robot.urdf).joint_names();
  simulator::MujocoPlant plant(arm.robot.mjcf, joints, arm.robot.feet);
  const int n = plant.num_joints(), wrist = n - 1;
  ASSERT_EQ(joints[static_cast<std::size_t>(wrist)], "arm_joint6");
  EXPECT_LT(plant.damping_limit(wrist), 0.2);  // 1.8e-4 / 1e-3
  EXPECT_GT(plant.damping_limit(0), kHoldKd);  // a leg's joints are far from the limit
  simulator::JointCommand c;
  c.tau_ff.setZero(n);
  c.q_des = plant.state().q.tail(n);
  c.v_des.setZero(n);
  c.kp.setConstant(n, kHoldKp);
  c.kd.setConstant(n, kHoldKd);
  c.q_des[wrist] += 0.1;  // a step for the wrist to follow
  plant.set_command(c);
  double late_tau = 0, late_v = 0;
  for (int k = 0; k < 500; ++k) {
    plant.step(1);
    const simulator::PlantState s = plant.state();
    if (k >= 250) {
      late_tau = std::max(late_tau, std::abs(s.tau[wrist]));
      late_v = std::max(late_v, std::abs(s.v[6 + wrist]));
    }
  }
  EXPECT_NEAR(plant.state().q[7 + wrist], c.q_des[wrist], 0.01);
  EXPECT_LT(late_tau, 1.0) << "N m: the wrist chatters";
  EXPECT_LT(late_v, 0.05) << "rad/s: the wrist chatters";
}

}  // namespace
}  // namespace concord::test

// The re-solve library behind concord_resolve (tools/resolve_lib.hpp) on synthetic logs: which
// recorded states it takes, and that the comparison with the log finds identity and differences.
// The end-to-end replay of a real run is test_replay.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "common/config/scenario.hpp"
#include "in_process/in_process_controller.hpp"
#include "analysis/resolve.hpp"

namespace concord {
namespace {

constexpr int64_t kRun = 5;  ///< the synthetic logs' run id

config::Scenario scenario(const std::string& name) {
  return config::load_scenario(std::string(CONCORD_CONFIG_DIR) + "/scenarios/" + name + ".yaml");
}

/// The standing robot (trunk 0.3748 m, nominal joints, at rest) as the simulator publishes it.
robot_state_t standing(const config::Scenario& sc, const rbd::Model& robot, int64_t tick,
                       int64_t seq) {
  robot_state_t s;
  s.utime = 0;
  s.seq = seq;
  s.run_id = kRun;
  s.tick = tick;
  s.sim_time = 0.01 * static_cast<double>(tick);
  s.base_position[0] = 0.001 * static_cast<double>(tick);  // inputs differ from tick to tick
  s.base_position[1] = 0;
  s.base_position[2] = 0.3748;
  s.base_quaternion[0] = 1;
  s.base_quaternion[1] = s.base_quaternion[2] = s.base_quaternion[3] = 0;
  for (int i = 0; i < 3; ++i) s.base_linear_velocity[i] = s.base_angular_velocity[i] = 0;
  const auto names = robot.joint_names();
  s.num_joints = static_cast<int>(names.size());
  for (const auto& n : names) s.q.push_back(sc.config.robot.nominal_joints.at(n));
  s.v.assign(names.size(), 0.0);
  s.tau.assign(names.size(), 0.0);
  s.num_feet = static_cast<int>(sc.config.robot.feet.size());
  s.contact.assign(s.num_feet, 1);
  s.mode = robot_state_t::MODE_COMMAND;
  s.floor_contact = robot_state_t::FLOOR_FEET_ONLY;
  s.num_floor_contacts = 0;
  return s;
}

TEST(SelectTicks, TakesTheStatesTheCoordinatorWouldTake) {
  const config::Scenario sc = scenario("quadruped_trot_centralized");
  analysis::Resolver resolver(sc);
  const rbd::Model& robot = resolver.controller().coordinator().robot();
  analysis::RunLog log;
  log.run_id = {kRun, "given"};
  int64_t utime = 1000;
  auto add = [&](robot_state_t s) { log.robot_states.push_back({utime++, s}); };
  add(standing(sc, robot, 0, 0));
  add(standing(sc, robot, 0, 1));  // re-published: the same tick
  add(standing(sc, robot, 1, 2));
  robot_state_t bad = standing(sc, robot, 2, 3);
  bad.q[0] = std::nan("");
  add(bad);                        // invalid
  add(standing(sc, robot, 2, 2));  // stale seq
  add(standing(sc, robot, 2, 4));
  add(standing(sc, robot, 0, 5));  // the simulator was reset: the tick goes back
  add(standing(sc, robot, 1, 6));
  robot_state_t replayed = standing(sc, robot, 0, 0);  // another run's, replayed onto the bus
  replayed.run_id = kRun + 1;
  add(replayed);
  replayed.seq = 7;  // with the seq the run's next state has
  add(replayed);
  add(standing(sc, robot, 2, 7));

  analysis::SelectCounts counts;
  const int nj = robot.num_joints(), nf = static_cast<int>(sc.config.robot.feet.size());
  const auto ticks = analysis::select_ticks(log, nj, nf, {}, &counts);
  ASSERT_EQ(ticks.size(), 6u);
  EXPECT_EQ(ticks[0].state.tick, 0);
  EXPECT_EQ(ticks[0].state.seq, 0);  // the first state of a tick, not its repetition
  EXPECT_EQ(ticks[1].state.tick, 1);
  EXPECT_EQ(ticks[2].state.tick, 2);
  EXPECT_EQ(ticks[2].state.seq, 4);
  EXPECT_EQ(ticks[3].state.tick, 0);
  EXPECT_TRUE(ticks[3].reset_before);
  EXPECT_FALSE(ticks[4].reset_before);
  EXPECT_EQ(ticks[5].state.tick, 2);  // not stale: the foreign states did not take seq 7
  EXPECT_FALSE(ticks[5].reset_before);
  EXPECT_EQ(counts.robot_states, 11u);
  EXPECT_EQ(counts.foreign, 2u);
  EXPECT_EQ(counts.repeated, 1u);
  EXPECT_EQ(counts.invalid, 1u);
  EXPECT_EQ(counts.stale, 1u);
  EXPECT_EQ(counts.resets, 1u);

  // Only answered ticks; a cap on the count.
  joint_command_t c;
  c.tick = 1;
  log.joint_commands.push_back({utime++, c});
  analysis::SelectOptions only;
  only.answered_only = true;
  EXPECT_EQ(analysis::select_ticks(log, nj, nf, only, &counts).size(), 2u);
  EXPECT_EQ(counts.unanswered, 4u);
  EXPECT_EQ(analysis::select_ticks(log, nj, nf, {}, &counts).size(), 6u);
  EXPECT_EQ(counts.unanswered, 4u);  // counted, not left out
  analysis::SelectOptions capped;
  capped.max_ticks = 2;
  EXPECT_EQ(analysis::select_ticks(log, nj, nf, capped).size(), 2u);
  // A robot with other sizes: every state invalid.
  EXPECT_TRUE(analysis::select_ticks(log, nj + 7, nf, {}, &counts).empty());
  EXPECT_EQ(counts.invalid, 9u);  // the foreign ones are foreign still
}

TEST(TorqueDifference, MaxAndRms) {
  double mx = 0, rms = 0;
  analysis::torque_difference({1, 2, 3, 4}, {1, 2, 3, 4}, mx, rms);
  EXPECT_EQ(mx, 0);
  EXPECT_EQ(rms, 0);
  analysis::torque_difference({1, 2, 3, 4}, {1, 0, 3, 2}, mx, rms);
  EXPECT_DOUBLE_EQ(mx, 2);
  EXPECT_DOUBLE_EQ(rms, std::sqrt(2.0));
  analysis::torque_difference({1, 2}, {1}, mx, rms);
  EXPECT_TRUE(std::isnan(mx));
}

/// A "log" made by one Resolver pass over standing states: its commands, iterates and answers;
/// calls_on_first: how many times the solver answers the first tick's iterate (a re-send).
analysis::RunLog make_log(const config::Scenario& sc, int ticks, int calls_on_first = 1) {
  analysis::RunLog log;
  log.index.path = "synthetic";
  log.run_id = {kRun, "given"};
  analysis::Resolver first(sc);
  int64_t utime = 1;
  for (int64_t k = 0; k < ticks; ++k) {
    const robot_state_t s = standing(sc, first.controller().coordinator().robot(), k, k);
    log.robot_states.push_back({utime++, s});
    const auto t = first.tick(
        s,
        [&](int, const admm_iterate_t& it, const subsystem_solution_t& a) {
          log.iterates["WHOLE"].push_back({utime++, it});
          log.solutions["WHOLE"].push_back({utime++, a});
          analysis::SolveRecord r;
          r.log_utime = utime - 1;
          r.tick = a.tick;
          r.iteration = a.iteration;
          r.ipopt_iterations = a.ipopt_iterations;
          r.solve_time = a.solve_time;
          log.solves["WHOLE"].push_back(r);
        },
        [&](int, const admm_iterate_t& it) { return it.tick == 0 ? calls_on_first : 1; });
    log.joint_commands.push_back({utime++, t.command});
  }
  return log;
}

TEST(ResolveLog, IdenticalToAnEarlierPassAndFindsDifferences) {
  // A fresh Resolver on the states of an earlier pass: in one process everything must be
  // bit-identical.
  const config::Scenario sc = scenario("quadruped_trot_centralized");
  analysis::RunLog log = make_log(sc, 4);
  const analysis::ResolveReport same = analysis::resolve_log(log, sc);
  ASSERT_EQ(same.ticks.size(), 4u);
  EXPECT_EQ(same.ticks_with_command, 4u);
  EXPECT_EQ(same.tau_max_abs_diff, 0.0);
  EXPECT_EQ(same.tau_rms_diff, 0.0);
  EXPECT_EQ(same.iterates_compared, 4u);
  EXPECT_EQ(same.iterates_identical, 4u);
  EXPECT_EQ(same.answers_identical, 4u);
  EXPECT_EQ(same.first_answer_difference, -1);
  EXPECT_EQ(same.log_repeated_calls, 0u);
  EXPECT_GT(same.replay.solve_sum.median, 0.0);
  EXPECT_EQ(same.replay.admm_iterations.mean, 1.0);
  EXPECT_EQ(same.replay.first_tick_admm_iterations, 1);

  // A changed command and a changed answer are found, at their tick.
  log.joint_commands[2].msg.tau_ff[3] += 0.5;
  log.solutions["WHOLE"][1].msg.tau[0] += 1e-12;
  const analysis::ResolveReport changed = analysis::resolve_log(log, sc);
  EXPECT_DOUBLE_EQ(changed.tau_max_abs_diff, 0.5);
  EXPECT_EQ(changed.tau_max_tick, 2);
  EXPECT_DOUBLE_EQ(changed.tau_rms_diff, std::sqrt(0.25 / (4.0 * 12.0)));
  EXPECT_EQ(changed.answers_identical, 3u);
  EXPECT_EQ(changed.first_answer_difference, 1);
  EXPECT_EQ(changed.iterates_identical, 4u);

  // The text and the CSV.
  std::ostringstream text, csv;
  analysis::print_report(text, changed);
  analysis::write_csv(csv, changed);
  EXPECT_NE(text.str().find("max |diff| 5.000e-01 N m (tick 2)"), std::string::npos) << text.str();
  int lines = 0;
  for (char ch : csv.str()) lines += ch == '\n';
  EXPECT_EQ(lines, 5);  // header and 4 ticks
}

TEST(ResolveLog, RepeatsTheCallsTheLogRepeated) {
  // The run's solver answered the first tick's iterate twice (the coordinator re-sent it). The
  // replay repeats the call by default; the solver answers a re-sent iterate from its last answer
  // (SolverCore::solve), so that the warm start of the next ticks is the same either way.
  const config::Scenario sc = scenario("quadruped_trot_centralized");
  const analysis::RunLog log = make_log(sc, 3, 2);
  ASSERT_EQ(log.solutions.at("WHOLE").size(), 4u);
  const analysis::ResolveReport with = analysis::resolve_log(log, sc);
  EXPECT_EQ(with.log_repeated_calls, 1u);
  EXPECT_EQ(with.repeated_calls, 1u);
  EXPECT_EQ(with.tau_max_abs_diff, 0.0);
  EXPECT_EQ(with.answers_compared, 4u);
  EXPECT_EQ(with.answers_identical, 4u);
  analysis::ResolveOptions no_repeat;
  no_repeat.repeat_logged_calls = false;
  const analysis::ResolveReport without = analysis::resolve_log(log, sc, no_repeat);
  EXPECT_EQ(without.repeated_calls, 0u);
  EXPECT_EQ(without.answers_compared, 3u);
  EXPECT_EQ(without.tau_max_abs_diff, 0.0);
  EXPECT_EQ(without.first_answer_difference, -1);
}

}  // namespace
}  // namespace concord

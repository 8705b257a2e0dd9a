// The log reader and the run summary on a synthetic lcm-logger log with known figures, garbage
// events, a foreign channel and a truncated end, and on a log that holds two runs (no processes,
// no network).

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "concord/lcm/channels.hpp"
#include "analysis/log_reader.hpp"
#include "analysis/run_summary.hpp"

namespace concord::analysis {
namespace {

namespace fs = std::filesystem;

constexpr int kTicks = 301;  // ticks 0..300 at 100 Hz: 3 s of sim time
constexpr int kJoints = 12;
constexpr double kSpeed = 0.3;     // m/s along world x after 1 s
constexpr std::int64_t kRun = 31;  // the run id of the synthetic logs

class LogWriter {
 public:
  explicit LogWriter(const std::string& path) : log_(path, "w") {}
  bool good() const { return log_.good(); }

  void raw(std::int64_t utime, const std::string& channel, const std::vector<std::uint8_t>& bytes) {
    lcm::LogEvent event;
    event.eventnum = 0;
    event.timestamp = utime;
    event.channel = channel;
    event.datalen = static_cast<std::int32_t>(bytes.size());
    event.data = const_cast<std::uint8_t*>(bytes.data());
    ASSERT_EQ(log_.writeEvent(&event), 0);
  }
  /// Stamped on every message(), each run numbered on its own.
  std::int64_t run_id = kRun;

  template <class Msg>
  void message(std::int64_t utime, const std::string& channel, Msg msg) {
    // Numbered per channel as a publisher does (the log reader drops what does not move on).
    msg.seq = next_seq_[{channel, run_id}]++;
    msg.run_id = run_id;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(msg.getEncodedSize()));
    ASSERT_EQ(msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
              static_cast<int>(bytes.size()));
    raw(utime, channel, bytes);
  }

 private:
  lcm::LogFile log_;
  std::map<std::pair<std::string, std::int64_t>, std::int64_t> next_seq_;
};

concord::robot_state_t state_at(int tick) {
  concord::robot_state_t s{};
  s.tick = tick;
  s.seq = tick;
  s.sim_time = 0.01 * tick;
  s.base_position[0] = s.sim_time > 1.0 ? kSpeed * (s.sim_time - 1.0) : 0.0;
  s.base_position[1] = 0.0;
  s.base_position[2] = 0.35;
  s.base_quaternion[0] = 1.0;
  if (tick >= 250 && tick < 260) s.base_position[2] = 0.10;  // fall 1: trunk low
  if (tick >= 280) {                                         // fall 2: pitched 60 degrees
    const double half = 0.5 * 60.0 * M_PI / 180.0;
    s.base_quaternion[0] = std::cos(half);
    s.base_quaternion[2] = std::sin(half);
  }
  s.num_joints = kJoints;
  s.q.assign(kJoints, 0.5);
  s.v.assign(kJoints, tick >= 250 ? -0.25 : 1.0);
  s.tau.assign(kJoints, 0.0);
  s.num_feet = 4;
  s.contact.assign(4, 1);
  return s;
}

class LogSummaryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("concord_test_log_summary_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    path_ = (dir_ / "lcm.log").string();
    LogWriter w(path_);
    ASSERT_TRUE(w.good());
    std::int64_t t = 1'700'000'000'000'000;                   // us
    for (int tick = 0; tick < kTicks; ++tick, t += 20'000) {  // 50 Hz of wall clock
      w.message(t, channels::ROBOT_STATE, state_at(tick));
      concord::admm_iterate_t it{};
      it.tick = tick;
      it.seq = tick;
      it.subsystem = "whole";
      w.message(t + 100, channels::admm_iterate("whole"), it);
      concord::subsystem_solution_t sol{};
      sol.tick = tick;
      sol.seq = tick;
      sol.subsystem = "whole";
      sol.usable = tick != 7;
      sol.ipopt_iterations = 1;
      sol.solve_time = 1e-3 * (1 + tick % 10);  // 1..10 ms
      w.message(t + 200, channels::subsystem_solution("whole"), sol);
      if (tick != 10 && tick != 20) {
        concord::joint_command_t c{};
        c.tick = tick;
        c.seq = tick;
        c.num_joints = kJoints;
        c.tau_ff.assign(kJoints, 0.0);
        c.q_des.assign(kJoints, 0.0);
        c.v_des.assign(kJoints, 0.0);
        c.kp.assign(kJoints, 20.0);
        c.kd.assign(kJoints, 3.0);
        c.mode = tick >= 290 ? concord::joint_command_t::MODE_DAMPING
                             : concord::joint_command_t::MODE_NORMAL;
        w.message(t + 300, channels::JOINT_COMMAND, c);
      }
      if (tick != 30) {
        concord::admm_status_t st{};
        st.tick = tick;
        st.seq = tick;
        st.iteration = tick % 2 == 0 ? 1 : 3;
        st.stop_reason = tick == 100 ? concord::admm_status_t::STOP_SOLVER_TIMEOUT
                                     : concord::admm_status_t::STOP_CONVERGED;
        st.missing_answers = tick == 100 ? 1 : 0;
        st.dropped_messages = tick >= 200 ? 4 : 0;
        w.message(t + 400, channels::ADMM_STATUS, st);
        if (tick == 40) w.message(t + 450, channels::ADMM_STATUS, st);  // a second one
      }
      concord::mpc_timing_t timing{};
      timing.tick = tick;
      timing.seq = tick;
      timing.tick_time = 1e-3 * (tick % 10 == 9 ? 20.0 : 2.0);
      w.message(t + 500, channels::MPC_TIMING, timing);
      if (tick == 5) {
        w.raw(t + 600, channels::ROBOT_STATE, {1, 2, 3, 4, 5});  // garbage on a concord channel
        w.raw(t + 700, "SOMEONE_ELSES", {9, 9, 9});              // not a concord channel
        w.raw(t + 800, channels::ADMM_STATUS, {});               // empty payload
      }
    }
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path dir_;
  std::string path_;
};

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentile({}, 50), 0.0);
  EXPECT_DOUBLE_EQ(percentile({4}, 90), 4.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 90), 9.1);
  const Stats s = stats_of({3, 1, 2, NAN});
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
}

TEST(ClassifyChannel, KnowsEveryConcordChannel) {
  EXPECT_EQ(classify_channel("ROBOT_STATE").kind, MessageKind::kRobotState);
  EXPECT_EQ(classify_channel("ADMM_STATUS").kind, MessageKind::kAdmmStatus);
  const ChannelInfo it = classify_channel(channels::admm_iterate("front"));
  EXPECT_EQ(it.kind, MessageKind::kAdmmIterate);
  EXPECT_EQ(it.subsystem, "FRONT");
  const ChannelInfo sol = classify_channel(channels::subsystem_solution("hind"));
  EXPECT_EQ(sol.kind, MessageKind::kSubsystemSolution);
  EXPECT_EQ(sol.subsystem, "HIND");
  EXPECT_EQ(classify_channel("ADMM_ITERATE_").kind, MessageKind::kOther);
  EXPECT_EQ(classify_channel("LCM_SELF_TEST").kind, MessageKind::kOther);
}

TEST_F(LogSummaryTest, CountsEveryChannelAndTheUndecodableEvents) {
  const RunLog run = load_run(path_);
  EXPECT_EQ(run.robot_states.size(), static_cast<std::size_t>(kTicks));
  EXPECT_EQ(run.joint_commands.size(), static_cast<std::size_t>(kTicks - 2));
  EXPECT_TRUE(run.iterates.empty());  // not kept by default
  ASSERT_EQ(run.solves.count("WHOLE"), 1u);
  EXPECT_EQ(run.solves.at("WHOLE").size(), static_cast<std::size_t>(kTicks));
  EXPECT_EQ(run.index.undecodable, 2u);
  EXPECT_EQ(run.index.channels.at("ROBOT_STATE").events, static_cast<std::uint64_t>(kTicks + 1));
  EXPECT_EQ(run.index.channels.at("ROBOT_STATE").undecodable, 1u);
  EXPECT_EQ(run.index.channels.at("SOMEONE_ELSES").info.kind, MessageKind::kOther);
  EXPECT_NEAR(run.index.channels.at("MPC_TIMING").rate(), 50.0, 1e-6);
  EXPECT_NEAR(run.index.duration(), 6.0005, 1e-9);  // first state .. last tick's MPC_TIMING

  const RunLog full = load_run(path_, {true, true, std::nullopt});
  EXPECT_EQ(full.iterates.at("WHOLE").size(), static_cast<std::size_t>(kTicks));
  EXPECT_EQ(full.solutions.at("WHOLE").size(), static_cast<std::size_t>(kTicks));
}

TEST_F(LogSummaryTest, SummarizesTicksWalkingFallsTimingAndAdmm) {
  const RunSummary s = summarize(load_run(path_));
  EXPECT_EQ(s.ticks, static_cast<std::uint64_t>(kTicks));
  EXPECT_EQ(s.ticks_missed, 2u);
  EXPECT_EQ(s.damping_commands, 11u);  // ticks 290..300
  EXPECT_NEAR(s.control_rate, 100.0, 1e-6);
  EXPECT_NEAR(s.sim_time_end, 3.0, 1e-12);
  EXPECT_NEAR(s.distance, kSpeed * 2.0, 1e-9);
  EXPECT_NEAR(s.forward_distance, kSpeed * 2.0, 1e-9);
  EXPECT_NEAR(s.mean_forward_speed, kSpeed * 2.0 / 3.0, 1e-9);
  EXPECT_EQ(s.falls, 2u);
  EXPECT_NEAR(s.first_fall_time, 2.5, 1e-12);
  EXPECT_NEAR(s.min_height, 0.10, 1e-12);
  EXPECT_NEAR(s.max_abs_pitch, 60.0, 1e-6);
  EXPECT_NEAR(s.final_joint_speed, 0.25, 1e-12);

  EXPECT_EQ(s.tick_time.count, static_cast<std::size_t>(kTicks));
  EXPECT_NEAR(s.tick_time.median, 2e-3, 1e-12);
  EXPECT_NEAR(s.tick_time.max, 20e-3, 1e-12);
  ASSERT_EQ(s.solvers.size(), 1u);
  EXPECT_EQ(s.solvers[0].subsystem, "WHOLE");
  EXPECT_EQ(s.solvers[0].unusable, 1u);
  EXPECT_NEAR(s.solvers[0].solve_time.max, 10e-3, 1e-12);
  EXPECT_GT(s.solvers[0].solve_time.p90, s.solvers[0].solve_time.median);

  EXPECT_EQ(s.admm_status, static_cast<std::uint64_t>(kTicks));  // one missing, one doubled
  EXPECT_EQ(s.ticks_without_status, 1u);
  EXPECT_EQ(s.ticks_with_several_status, 1u);
  EXPECT_EQ(s.fallbacks, 1u);
  EXPECT_EQ(s.missing_answers, 1u);
  EXPECT_EQ(s.dropped_messages, 4);
  EXPECT_DOUBLE_EQ(s.admm_iterations.max, 3.0);
}

TEST_F(LogSummaryTest, JsonIsOneFlatObjectWithOneKeyPerLine) {
  std::ostringstream out;
  print_json(out, summarize(load_run(path_)));
  const std::string json = out.str();
  EXPECT_NE(json.find("\n  \"falls\": 2,"), std::string::npos) << json;
  EXPECT_NE(json.find("\n  \"ticks_missed\": 2,"), std::string::npos) << json;
  EXPECT_NE(json.find("\n  \"count_ROBOT_STATE\": 302,"), std::string::npos) << json;
  EXPECT_NE(json.find("\n  \"solve_time_WHOLE_max_s\": 0.01,"), std::string::npos) << json;
  std::istringstream lines(json);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "{");
  int keys = 0;
  while (std::getline(lines, line) && line != "}") {
    ++keys;
    EXPECT_EQ(line.rfind("  \"", 0), 0u) << line;
    EXPECT_NE(line.find("\": "), std::string::npos) << line;
    EXPECT_EQ(line.find('{'), std::string::npos) << line;  // flat
  }
  EXPECT_EQ(line, "}");
  EXPECT_GT(keys, 40);

  std::ostringstream text;
  print_text(text, summarize(load_run(path_)));
  EXPECT_NE(text.str().find("falls       2 (first at t = 2.500 s)"), std::string::npos)
      << text.str();
}

TEST_F(LogSummaryTest, OneSubsystemHasNoHorizonDisagreement) {
  const RunLog run = load_run(path_);
  EXPECT_TRUE(horizon_disagreement(run).empty());
  ASSERT_FALSE(run.solves.at("WHOLE").empty());
  EXPECT_TRUE(std::isnan(run.solves.at("WHOLE").front().end_position[0]));  // no stage logged
  const RunSummary s = summarize(run);
  EXPECT_EQ(s.subsystems, 1u);
  EXPECT_EQ(s.horizon_disagreement.count, 0u);
  std::ostringstream json, text;
  print_json(json, s);
  print_text(text, s);
  EXPECT_NE(json.str().find("\n  \"horizon_disagreement\": \"n/a (one subsystem)\","),
            std::string::npos)
      << json.str();
  EXPECT_NE(json.str().find("\n  \"horizon_disagreement_median_m\": null,"), std::string::npos);
  EXPECT_NE(text.str().find("base position disagreement n/a (one subsystem)"), std::string::npos)
      << text.str();
}

TEST(HorizonDisagreement, LastIterationOfEachTickLargestPairwiseDistance) {
  const fs::path dir = fs::temp_directory_path() /
                       ("concord_test_horizon_disagreement_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "lcm.log").string();
  {
    LogWriter w(path);
    ASSERT_TRUE(w.good());
    std::int64_t t = 1'700'000'000'000'000;
    // answer(tick, iteration, subsystem, end x, end y, usable)
    auto answer = [&](int tick, int iteration, const std::string& sub, double x, double y,
                      bool usable) {
      concord::subsystem_solution_t m{};
      m.tick = tick;
      m.iteration = iteration;
      m.subsystem = sub;
      m.usable = usable;
      m.num_stages = 2;
      m.base_twist.assign(2, std::vector<double>(6, 0.0));
      m.base_pose = {{9, 9, 9, 1, 0, 0, 0}, {x, y, 0.4, 1, 0, 0, 0}};
      m.free_twist.assign(2, std::vector<double>(6, 0.0));
      m.mobility.assign(2, std::vector<double>(36, 0.0));
      m.wrench.assign(2, std::vector<double>(6, 0.0));
      w.message(t += 10, channels::subsystem_solution(sub), m);
    };
    auto status = [&](int tick, int iterations) {
      concord::admm_status_t st{};
      st.tick = tick;
      st.iteration = iterations;
      w.message(t += 10, channels::ADMM_STATUS, st);
    };
    answer(0, 0, "front", 0, 0, true);  // tick 0: the cold start, left out of the statistics
    answer(0, 0, "hind", 1, 0, true);
    status(0, 1);
    answer(1, 0, "front", 0, 0, true);  // iteration 0 of 2: does not count
    answer(1, 0, "hind", 5, 0, true);
    answer(1, 1, "front", 0, 0, true);
    answer(1, 1, "hind", 0.003, 0.004, true);  // 5 mm
    status(1, 2);
    answer(2, 0, "front", 0, 0, true);
    answer(2, 0, "hind", 0.001, 0, true);  // 1 mm, no status: the highest iteration counts
    answer(3, 0, "front", 0, 0, true);
    answer(3, 0, "hind", 0.002, 0, false);  // unusable: fewer than 2 answers
    status(3, 1);
    answer(4, 0, "front", 0, 0.5, true);  // re-answered: the last one counts
    answer(4, 0, "front", 0, 0.002, true);
    answer(4, 0, "hind", 0, 0, true);  // 2 mm
    status(4, 1);
  }
  const RunLog run = load_run(path);
  ASSERT_EQ(run.solves.at("HIND").size(), 6u);
  EXPECT_DOUBLE_EQ(run.solves.at("HIND")[2].end_position[0], 0.003);
  EXPECT_DOUBLE_EQ(run.solves.at("HIND")[2].end_position[2], 0.4);
  const auto h = horizon_disagreement(run);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_NEAR(h[0].value, 1.0, 1e-12);
  EXPECT_EQ(h[1].iteration, 1);
  EXPECT_NEAR(h[1].value, 0.005, 1e-12);
  EXPECT_NEAR(h[2].value, 0.001, 1e-12);
  EXPECT_TRUE(std::isnan(h[3].value));
  EXPECT_EQ(h[3].answers, 1);
  EXPECT_NEAR(h[4].value, 0.002, 1e-12);
  const RunSummary s = summarize(run);
  EXPECT_EQ(s.subsystems, 2u);
  EXPECT_EQ(s.horizon_disagreement.count, 3u);  // ticks 1, 2, 4
  EXPECT_EQ(s.horizon_ticks_incomplete, 1u);    // tick 3
  EXPECT_NEAR(s.horizon_disagreement.median, 0.002, 1e-12);
  EXPECT_NEAR(s.horizon_disagreement.p90, 0.0044, 1e-12);  // 0.002 + 0.8 * 0.003
  EXPECT_NEAR(s.horizon_disagreement.max, 0.005, 1e-12);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST_F(LogSummaryTest, ATruncatedLogEndsAtItsLastWholeEvent) {
  const auto size = fs::file_size(path_);
  const std::string cut = (dir_ / "cut.log").string();
  fs::copy_file(path_, cut);
  fs::resize_file(cut, size - 7);  // inside the last event (MPC_TIMING of the last tick)
  const RunLog run = load_run(cut);
  EXPECT_EQ(run.robot_states.size(), static_cast<std::size_t>(kTicks));
  EXPECT_EQ(run.mpc_timing.size(), static_cast<std::size_t>(kTicks - 1));
  EXPECT_GT(run.index.unread_bytes, 0u);
  EXPECT_EQ(load_run(path_).index.unread_bytes, 0u);
}

TEST_F(LogSummaryTest, GarbageAfterTheLastEventIsNotFatal) {
  {
    std::ofstream f(path_, std::ios::binary | std::ios::app);
    for (int i = 0; i < 4096; ++i) f.put(static_cast<char>((i * 37 + 11) & 0xff));
  }
  const RunLog run = load_run(path_);
  EXPECT_EQ(run.robot_states.size(), static_cast<std::size_t>(kTicks));
  EXPECT_GT(run.index.unread_bytes, 0u);
}

// lcm-gen 1.3.1's decode checks sizeof(T) * count in an int: a corrupt count that overflows it
// would read past the payload. The reader must count such an event as undecodable, not crash.
TEST(LoadRun, ACountThatOverflowsTheGeneratedBoundsCheckIsUndecodable) {
  const fs::path p = fs::temp_directory_path() /
                     ("concord_test_log_summary_overflow_" + std::to_string(::getpid()) + ".log");
  concord::subsystem_solution_t sol{};
  sol.subsystem = "whole";
  sol.num_joints = 0;  // the last field: patched below
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(sol.getEncodedSize()));
  ASSERT_EQ(sol.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  const std::uint32_t count = 0x40000001;  // 4 * count wraps to 4 in an int
  for (int i = 0; i < 4; ++i) {
    bytes[bytes.size() - 4 + static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(count >> (24 - 8 * i));
  }
  bytes.insert(bytes.end(), 8, 0);
  {
    LogWriter w(p.string());
    ASSERT_TRUE(w.good());
    w.raw(1, channels::subsystem_solution("whole"), bytes);
    w.message(2, channels::ROBOT_STATE, state_at(0));
  }
  const RunLog run = load_run(p.string());
  EXPECT_EQ(run.index.undecodable, 1u);
  EXPECT_EQ(run.robot_states.size(), 1u);
  EXPECT_TRUE(run.solves.at("WHOLE").empty());
  fs::remove(p);
}

TEST(LoadRun, NamesTheFileItCannotRead) {
  const std::string missing = "/nonexistent/concord/lcm.log";
  try {
    load_run(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_run(fs::temp_directory_path().string()), std::runtime_error);
}

// A log that holds two runs (a replay onto a live bus): the live run's states, and interleaved
// with them a replay of another run, its streams starting at seq 0 again (on their own, the restart
// rule would take them). Only the run's own messages are kept; the others are counted as foreign.
class TwoRunsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("concord_test_log_summary_two_runs_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    path_ = (dir_ / "lcm.log").string();
    LogWriter w(path_);
    ASSERT_TRUE(w.good());
    std::int64_t t = 1'700'000'000'000'000;
    for (int tick = 0; tick < 200; ++tick, t += 20'000) {  // the live run: 2 s
      w.run_id = kRun;
      w.message(t, channels::ROBOT_STATE, state_at(tick));
      if (tick >= 50) {  // the replay, from half a second on: 150 states of ticks 120..269
        w.run_id = kOther;
        concord::robot_state_t replayed = state_at(tick + 70);
        replayed.base_position[1] = 5.0;  // far to the side: would show in the distance
        w.message(t + 100, channels::ROBOT_STATE, replayed);
      }
    }
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static constexpr std::int64_t kOther = 4242;
  fs::path dir_;
  std::string path_;
};

TEST_F(TwoRunsTest, KeepsTheFirstRobotStatesRunAndCountsTheOtherAsForeign) {
  const LogRunId id = log_run_id(path_);
  EXPECT_EQ(id.id, kRun);
  EXPECT_EQ(id.source, "the first ROBOT_STATE");
  const RunLog run = load_run(path_);
  EXPECT_EQ(run.run_id.id, kRun);
  ASSERT_EQ(run.robot_states.size(), 200u);
  for (const auto& s : run.robot_states) EXPECT_EQ(s.msg.run_id, kRun);
  EXPECT_EQ(run.foreign.at(channels::ROBOT_STATE), 150u);
  EXPECT_TRUE(run.dropped.empty());  // the foreign seqs never moved the stream: nothing stale
  EXPECT_EQ(run.index.channels.at(channels::ROBOT_STATE).events, 350u);

  const RunSummary s = summarize(run);
  EXPECT_EQ(s.ticks, 200u);
  EXPECT_NEAR(s.forward_distance, kSpeed * 0.99, 1e-9);  // ticks 100..199 of the live run
  EXPECT_TRUE(s.logger_lost.empty());
  EXPECT_EQ(s.falls, 0u);  // the replay's states of ticks 250.. fall: left out
  std::ostringstream text;
  print_text(text, s);
  EXPECT_NE(text.str().find("run id      31 (the first ROBOT_STATE)"), std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("left out    150 logged messages the receivers drop (duplicate, "
                            "replayed or forged seq; 150 foreign: of another run than 31): "
                            "ROBOT_STATE 150 (150 foreign)"),
            std::string::npos)
      << text.str();
  std::ostringstream json;
  print_json(json, s);
  EXPECT_NE(json.str().find("\n  \"run_id\": 31,"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\n  \"log_left_out\": 150,"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\n  \"log_foreign\": 150,"), std::string::npos) << json.str();
}

TEST_F(TwoRunsTest, TheRunIdGivenOrBesideTheLogDecides) {
  LoadOptions options;
  options.run_id = kOther;
  const RunLog given = load_run(path_, options);
  EXPECT_EQ(given.run_id.source, "given");
  ASSERT_EQ(given.robot_states.size(), 150u);
  EXPECT_EQ(given.robot_states.front().msg.tick, 120);
  EXPECT_EQ(given.foreign.at(channels::ROBOT_STATE), 200u);

  // In a run directory of tools/launch.sh, RUN_DIR/run_id names the run.
  std::ofstream(dir_ / "run_id") << kOther << "\n";
  const LogRunId id = log_run_id(path_);
  EXPECT_EQ(id.id, kOther);
  EXPECT_EQ(id.source, (dir_ / "run_id").string());
  EXPECT_EQ(load_run(path_).robot_states.size(), 150u);

  std::ofstream(dir_ / "run_id") << "not a number\n";
  try {
    log_run_id(path_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "run_id").string() + ": 'not a number' is not a "
                                                                      "run id"),
              std::string::npos)
        << e.what();
  }
}

TEST(LoadRun, AnEmptyLogHasNothing) {
  const fs::path p = fs::temp_directory_path() / "concord_test_log_summary_empty.log";
  { std::ofstream f(p); }
  const RunSummary s = summarize(load_run(p.string()));
  EXPECT_EQ(s.events, 0u);
  EXPECT_EQ(s.ticks, 0u);
  EXPECT_EQ(s.falls, 0u);
  fs::remove(p);
}

// A push scored in the robot's own heading frame: pushed sideways and turned by 20 degrees, the
// robot trots on along its new heading. Lateral velocity (heading frame) 0.4 m/s from the push at
// t = 1 s to 1.5 s, then down linearly to 0 at 2 s; heading from 0 to 20 degrees over 1..2 s;
// forward 0.3 m/s throughout. Drift: the integral, 0.2 + 0.1 m. Recovery: the trailing one-cycle
// mean (kPushCycle) is within kPushSettled once 0.4 (2 - a)^2 <= kPushSettled kPushCycle, a the
// window's start; from the push's end at 1.2 s. Measured along the heading at the push instead,
// the forward speed's 0.1 m/s share would never settle.
TEST(PushScore, TheLateralVelocityIsTheRobotsOwnAndTheDriftItsIntegral) {
  const fs::path dir =
      fs::temp_directory_path() / ("concord_test_push_score_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "lcm.log").string();
  {
    LogWriter w(path);
    ASSERT_TRUE(w.good());
    const std::int64_t t0 = 1'700'000'000'000'000;
    for (int tick = 0; tick <= 600; ++tick) {
      const double t = 0.01 * tick;
      const std::int64_t utime = t0 + 10'000 * tick;
      concord::robot_state_t s = state_at(0);
      s.tick = tick;
      s.sim_time = t;
      s.utime = utime;
      const double yaw = (20 * M_PI / 180) * std::clamp(t - 1.0, 0.0, 1.0);
      s.base_quaternion[0] = std::cos(yaw / 2);
      s.base_quaternion[3] = std::sin(yaw / 2);
      const double lateral = t < 1.0 ? 0.0 : t < 1.5 ? 0.4 : t < 2.0 ? 0.8 * (2.0 - t) : 0.0;
      s.base_linear_velocity[0] = 0.3;  // base frame
      s.base_linear_velocity[1] = lateral;
      s.v.assign(kJoints, 0.0);
      if (tick == 100) {
        concord::sim_control_t push{};
        push.utime = utime;
        push.action = concord::sim_control_t::ACTION_PUSH;
        push.force[1] = 100;
        push.duration = 0.2;
        w.message(utime, channels::SIM_CONTROL, push);
      }
      w.message(utime + 1, channels::ROBOT_STATE, s);
    }
  }
  const RunSummary s = summarize(load_run(path));
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_NEAR(s.pushes[0].time, 1.0, 1e-9);
  EXPECT_NEAR(s.pushes[0].max_lateral_drift, 0.3, 0.005);
  const double a = 2.0 - std::sqrt(kPushSettled * kPushCycle / 0.4);
  EXPECT_NEAR(s.pushes[0].recovery_time, a + kPushCycle - 1.2, 0.03);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace concord::analysis

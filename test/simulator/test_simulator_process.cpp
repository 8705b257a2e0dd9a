// The concord_simulator process itself: its command line and exit codes, and the lockstep and
// realtime clocks over UDP multicast on private ports (ttl=0), with this test as the coordinator.
// Timeouts bound the waits; no timing is a pass condition.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <concord/joint_command_t.hpp>
#include <concord/robot_state_t.hpp>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "common/clock/clock.hpp"
#include "simulator_fixture.hpp"

namespace concord::test {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kConfig = CONCORD_CONFIG_DIR "/aliengo.yaml";

std::string url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

/// concord_simulator as a child process, its stdout and stderr collected line by line.
class Process {
 public:
  explicit Process(std::vector<std::string> args, bool without_display = false) {
    args.insert(args.begin(), CONCORD_SIMULATOR_EXE);
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::dup2(fds[1], 1);
      ::dup2(fds[1], 2);
      ::close(fds[0]);
      ::close(fds[1]);
      if (without_display) {
        ::unsetenv("DISPLAY");
        ::unsetenv("WAYLAND_DISPLAY");
      }
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      std::_Exit(127);
    }
    ::close(fds[1]);
    reader_ = std::thread([this, fd = fds[0]] {
      std::string partial;
      char buffer[4096];
      for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof(buffer));
        if (n <= 0) break;
        partial.append(buffer, static_cast<std::size_t>(n));
        std::size_t eol;
        while ((eol = partial.find('\n')) != std::string::npos) {
          std::lock_guard<std::mutex> lock(mutex_);
          lines_.push_back(partial.substr(0, eol));
          partial.erase(0, eol + 1);
          changed_.notify_all();
        }
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (!partial.empty()) lines_.push_back(partial);
      eof_ = true;
      changed_.notify_all();
      ::close(fd);
    });
  }

  ~Process() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (reader_.joinable()) reader_.join();
  }

  bool running() const { return pid_ > 0 && !exited_; }

  /// Waits up to timeout_s for the exit; returns the exit code (-1: still running, killed).
  int wait(double timeout_s) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (Clock::now() < until) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        if (reader_.joinable()) reader_.join();
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    exited_ = true;
    return -1;
  }

  void signal(int sig) { ::kill(pid_, sig); }

  /// Waits up to timeout_s for a line containing part.
  bool wait_for(const std::string& part, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
      return eof_ || find_locked(part) >= 0;
    }) && find_locked(part) >= 0;
  }

  std::string output() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string all;
    for (const auto& l : lines_) all += l + "\n";
    return all;
  }

  /// The first line containing part, or "".
  std::string line(const std::string& part) {
    std::lock_guard<std::mutex> lock(mutex_);
    const int i = find_locked(part);
    return i < 0 ? "" : lines_[static_cast<std::size_t>(i)];
  }

  int count(const std::string& part) {
    std::lock_guard<std::mutex> lock(mutex_);
    int n = 0;
    for (const auto& l : lines_) n += l.find(part) != std::string::npos;
    return n;
  }

 private:
  int find_locked(const std::string& part) const {
    for (std::size_t i = 0; i < lines_.size(); ++i)
      if (lines_[i].find(part) != std::string::npos) return static_cast<int>(i);
    return -1;
  }

  pid_t pid_ = -1;
  bool exited_ = false;
  std::thread reader_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> lines_;
  bool eof_ = false;
};

concord::joint_command_t stand(std::int64_t tick, std::int64_t seq) {
  const simulator::JointCommand c = stand_command(static_cast<int>(robot().joints.size()));
  concord::joint_command_t msg{};
  msg.utime = clock::wall_utime();
  msg.seq = seq;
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

/// This test as the coordinator: a thread handling LCM; `reply` is called for every state.
class Coordinator {
 public:
  explicit Coordinator(const std::string& lcm_url) : lcm_(lcm_url) {
    if (!lcm_.good()) throw std::runtime_error("LCM on " + lcm_url);
    lcm_.subscribe(channels::ROBOT_STATE, &Coordinator::on_state, this);
  }
  ~Coordinator() { stop(); }

  void start() {
    thread_ = std::thread([this] {
      while (!done_) lcm_.handleTimeout(20);
    });
  }
  void stop() {
    done_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void send(concord::joint_command_t msg) {
    msg.seq = ++seq_;
    lcm_.publish(channels::JOINT_COMMAND, &msg);
  }

  std::function<void(Coordinator&, const concord::robot_state_t&)> reply;

  std::vector<concord::robot_state_t> states() {
    std::lock_guard<std::mutex> lock(mutex_);
    return states_;
  }

  std::int64_t next_seq() { return seq_ + 1; }

 private:
  void on_state(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    concord::robot_state_t msg{};
    if (lcmutil::decode(rbuf->data, static_cast<int>(rbuf->data_size), msg)) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      states_.push_back(msg);
    }
    if (reply) reply(*this, msg);
  }

  lcm::LCM lcm_;
  std::thread thread_;
  std::atomic<bool> done_{false};
  std::int64_t seq_ = 0;
  std::mutex mutex_;
  std::vector<concord::robot_state_t> states_;
};

TEST(SimulatorProcess, HelpAndCommandLineErrors) {
  {
    Process p({"--help"});
    EXPECT_EQ(p.wait(20), 0);
    EXPECT_NE(p.output().find("usage: concord_simulator --config FILE"), std::string::npos);
  }
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{}, "concord_simulator: --config FILE is required"},
      {{"--config", kConfig, "--rate", "fast"}, "concord_simulator: --rate fast: not a number"},
      {{"--config", kConfig, "--clock", "slow"}, "concord_simulator: --clock slow"},
      {{"--config", kConfig, "--rate", "300"}, "concord_simulator: --rate 300"},
      {{"--config", kConfig, "--bogus"}, "concord_simulator: unknown option '--bogus'"},
      {{"--config", "/nonexistent/robot.yaml"}, "concord_simulator: /nonexistent/robot.yaml"},
  };
  for (const Case& c : cases) {
    Process p(c.args);
    EXPECT_EQ(p.wait(20), 2) << p.output();
    EXPECT_NE(p.output().find(c.message), std::string::npos) << p.output();
  }
}

// Lockstep over UDP: consecutive ticks, sim time 0.01 s per tick, a NaN and a wrong-size command
// dropped and counted in the summary, the robot standing.
TEST(SimulatorProcess, LockstepOverUdp) {
  Coordinator coordinator(url(7781));
  std::mutex m;
  std::int64_t answered = -1;
  coordinator.reply = [&](Coordinator& c, const concord::robot_state_t& s) {
    std::lock_guard<std::mutex> lock(m);
    // Answer each tick once, and again if the state comes back (our command was lost).
    if (s.tick < answered) return;
    if (s.tick == 5 && answered < 5) {
      concord::joint_command_t nan = stand(s.tick, 0);
      nan.kd[0] = std::numeric_limits<double>::quiet_NaN();
      c.send(nan);
      concord::joint_command_t wrong = stand(s.tick, 0);
      wrong.num_joints = 13;
      for (auto* v : {&wrong.tau_ff, &wrong.q_des, &wrong.v_des, &wrong.kp, &wrong.kd})
        v->resize(13, 0.0);
      c.send(wrong);
    }
    answered = s.tick;
    c.send(stand(s.tick, 0));
  };
  coordinator.start();
  Process p({"--config", kConfig, "--duration", "0.3", "--lcm-url", url(7781)});
  ASSERT_EQ(p.wait(60), 0) << p.output();
  coordinator.stop();

  const std::string summary = p.line("summary:");
  EXPECT_NE(summary.find("ticks 30, simulated 0.300 s, commands applied 30"), std::string::npos)
      << p.output();
  EXPECT_NE(summary.find("invalid 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("falls 0"), std::string::npos) << summary;
  EXPECT_EQ(p.count("dropped an invalid joint command"), 1) << p.output();

  const auto states = coordinator.states();
  std::int64_t expected = 0;
  for (const auto& s : states) {
    if (s.tick < expected) continue;  // a re-published state
    EXPECT_EQ(s.tick, expected) << "a tick missing";
    EXPECT_NEAR(s.sim_time, 0.01 * static_cast<double>(s.tick), 1e-12);
    EXPECT_GT(s.base_position[2], 0.34);
    ++expected;
  }
  EXPECT_EQ(expected, 31);
  for (std::size_t i = 1; i < states.size(); ++i) EXPECT_GT(states[i].seq, states[i - 1].seq);
}

// Realtime: commands for 0.3 s, then silence: the safe stop's line; SIGTERM then ends the run
// with the summary and exit code 0.
TEST(SimulatorProcess, RealtimeSafeStopAndSigterm) {
  Coordinator coordinator(url(7782));
  coordinator.reply = [](Coordinator& c, const concord::robot_state_t& s) {
    if (s.tick < 30) c.send(stand(s.tick, 0));
  };
  coordinator.start();
  Process p(
      {"--config", kConfig, "--clock", "realtime", "--deadline", "0.05", "--lcm-url", url(7782)});
  ASSERT_TRUE(p.wait_for("safe stop at", 20)) << p.output();
  EXPECT_NE(p.line("safe stop at").find("(no joint command for "), std::string::npos);
  ASSERT_TRUE(p.wait_for("t 2.000 s", 20)) << p.output();  // progress lines once a second
  EXPECT_NE(p.line("t 2.000 s").find("mode safe stop"), std::string::npos) << p.output();
  p.signal(SIGTERM);
  EXPECT_EQ(p.wait(20), 0) << p.output();
  coordinator.stop();
  const std::string summary = p.line("summary:");
  EXPECT_NE(summary.find("commands applied"), std::string::npos) << p.output();
  EXPECT_NE(summary.find("safe stops 1, falls 0"), std::string::npos) << summary;
  EXPECT_FALSE(coordinator.states().empty());
}

TEST(SimulatorProcess, SigintEndsALockstepWaitCleanly) {
  Process p({"--config", kConfig, "--quiet", "--lcm-url", url(7783)});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  p.signal(SIGINT);
  EXPECT_EQ(p.wait(20), 0) << p.output();
  EXPECT_NE(p.output().find("summary: ticks 0"), std::string::npos) << p.output();
}

TEST(SimulatorProcess, LockstepWithoutCommandsExitsThree) {
  Process p({"--config", kConfig, "--command-timeout", "1", "--lcm-url", url(7784)});
  EXPECT_EQ(p.wait(30), 3) << p.output();
  EXPECT_NE(
      p.output().find("(no joint command for tick 0 in 1 s (lockstep clock; exit 3 at rest))"),
      std::string::npos)
      << p.output();
  EXPECT_NE(p.output().find("safe stops 1, falls 0"), std::string::npos) << p.output();
}

TEST(SimulatorProcess, ViewerWithoutDisplayRunsHeadless) {
  // No controller: the first command never comes, so the safe stop and exit 3 end the run.
  Process p({"--config", kConfig, "--clock", "realtime", "--duration", "5", "--viewer",
             "--command-timeout", "0.2", "--lcm-url", url(7785)},
            /*without_display=*/true);
  EXPECT_EQ(p.wait(30), 3) << p.output();
  EXPECT_NE(p.output().find("concord_simulator: no display, running headless"), std::string::npos)
      << p.output();
  EXPECT_NE(p.output().find("safe stops 1, falls 0"), std::string::npos) << p.output();
}

}  // namespace
}  // namespace concord::test

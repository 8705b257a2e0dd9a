// concord_coordinator: subscribes to the robot state, runs the gait and references, drives the
// ADMM iterations of the subsystem solvers, and publishes the joint command, ADMM status and
// timing.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "concord/lcm/message_filter.hpp"
#include "coordinator/coordinator.hpp"

using namespace concord;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void usage() {
  std::printf(
      "usage: concord_coordinator --scenario FILE [--lcm-url URL] [--dispatch "
      "parallel|sequential]\n"
      "                           [--quiet]\n"
      "       concord_coordinator --scenario FILE --list-solvers | --print-config\n"
      "Runs the MPC's coordinator: on every ROBOT_STATE it builds the references, sends each "
      "solver its\n"
      "admm_iterate_t (ADMM_ITERATE_<NAME>), waits for the answers (SUBSYSTEM_SOLUTION_<NAME>) "
      "with a\n"
      "timeout, runs the ADMM update, and publishes JOINT_COMMAND, ADMM_STATUS and MPC_TIMING.\n"
      "A solver that does not answer in time: its joints keep their previous command, the tick is\n"
      "reported (ADMM_STATUS stop_reason, missing_answers) and ADMM restarts cold. Runs until "
      "SIGINT/SIGTERM.\n"
      "--dispatch sequential (a measurement mode; default parallel) sends each solver its iterate\n"
      "only after the previous solver answered: the same iterates and answers, but every solver\n"
      "computes alone on the machine, as with a core per subsystem; MPC_TIMING's round trip is "
      "then\n"
      "the longest of the solvers' own round trips (what a parallel iteration would take).\n"
      "--list-solvers prints the scenario's solver subsystems, --print-config its robot config "
      "file.\n");
}

/// Raw subscription: keeps the bytes of the newest message (older unprocessed ones are dropped).
struct Latest {
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    bytes.assign(static_cast<const char*>(rbuf->data),
                 static_cast<const char*>(rbuf->data) + rbuf->data_size);
    pending = true;
  }
  std::string bytes;
  bool pending = false;
};

/// Raw subscription that queues every message (solver answers must not overwrite each other).
struct Queue {
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    items.emplace_back(channel,
                       std::string(static_cast<const char*>(rbuf->data),
                                   static_cast<const char*>(rbuf->data) + rbuf->data_size));
  }
  std::vector<std::pair<std::string, std::string>> items;
};
}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, url = lcmutil::lcm_url();
  bool quiet = false, list = false, print_config = false, sequential = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "concord_coordinator: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (a == "--scenario") {
      scenario_path = next();
    } else if (a == "--lcm-url") {
      url = next();
    } else if (a == "--dispatch") {
      const std::string d = next();
      if (d != "parallel" && d != "sequential") {
        std::fprintf(stderr, "concord_coordinator: --dispatch %s: parallel or sequential\n",
                     d.c_str());
        return 2;
      }
      sequential = d == "sequential";
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--list-solvers") {
      list = true;
    } else if (a == "--print-config") {
      print_config = true;
    } else {
      std::fprintf(stderr, "concord_coordinator: unknown argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (scenario_path.empty()) {
    std::fprintf(stderr, "concord_coordinator: --scenario is required (see --help)\n");
    return 2;
  }
  try {
    const config::Scenario scenario = config::load_scenario(scenario_path);
    if (list) {
      for (const auto& s : scenario.solvers) std::printf("%s\n", s.c_str());
      return 0;
    }
    if (print_config) {
      std::printf("%s\n",
                  std::filesystem::absolute(scenario.config_path).lexically_normal().c_str());
      return 0;
    }
    coordinator::Coordinator coord(scenario);
    const int nj = coord.robot().num_joints();
    const int nf = static_cast<int>(scenario.config.robot.feet.size());
    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + url);
    Latest state_sub;
    Queue answer_sub;
    lcm.subscribe(channels::ROBOT_STATE, &Latest::handle, &state_sub);
    for (const auto& s : scenario.solvers)
      lcm.subscribe(channels::subsystem_solution(s), &Queue::handle, &answer_sub);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);

    lcmutil::MessageFilter filter;
    concord::robot_state_t state;
    concord::subsystem_solution_t answer;
    concord::joint_command_t command;
    concord::admm_status_t status;
    concord::mpc_timing_t timing;
    int64_t seq_cmd = 0, seq_status = 0, seq_timing = 0, ticks = 0, fallbacks = 0, last_tick = -1;
    std::vector<int64_t> seq_iter(scenario.solvers.size(), 0);
    if (!quiet) {
      std::printf("concord_coordinator: scenario %s, solvers:", scenario.name.c_str());
      for (const auto& s : scenario.solvers) std::printf(" %s", s.c_str());
      std::printf(", %s dispatch, LCM %s\n", sequential ? "sequential" : "parallel", url.c_str());
      std::fflush(stdout);
    }
    auto publish_iterates = [&](const std::vector<std::string>& only) {
      for (std::size_t i = 0; i < scenario.solvers.size(); ++i) {
        if (!only.empty() && std::find(only.begin(), only.end(), scenario.solvers[i]) == only.end())
          continue;
        concord::admm_iterate_t m = coord.iterate(static_cast<int>(i));
        m.utime = now_us();
        m.seq = seq_iter[i]++;
        lcm.publish(channels::admm_iterate(scenario.solvers[i]), &m);
      }
    };
    auto take_answers = [&]() {
      for (const auto& [channel, bytes] : answer_sub.items) {
        if (auto err = lcmutil::decode(bytes.data(), static_cast<int>(bytes.size()), answer)) {
          filter.reject(channel, *err);
          continue;
        }
        if (filter.classify(channel, answer.seq, lcmutil::validate(answer, -1)) !=
            lcmutil::Verdict::kOk) {
          std::fprintf(stderr, "concord_coordinator: dropped a message on %s: %s\n",
                       channel.c_str(), filter.counts(channel).last_error.c_str());
          continue;
        }
        coord.accept(answer);  // answers to other ticks or iterations are late: ignored
      }
      answer_sub.items.clear();
    };

    while (!g_stop) {
      if (!state_sub.pending) {
        lcm.handleTimeout(100);
        take_answers();
        continue;
      }
      state_sub.pending = false;
      if (auto err = lcmutil::decode(state_sub.bytes.data(),
                                     static_cast<int>(state_sub.bytes.size()), state)) {
        filter.reject(channels::ROBOT_STATE, *err);
        continue;
      }
      const auto verdict = filter.check(channels::ROBOT_STATE, state, nj, nf);
      if (verdict == lcmutil::Verdict::kInvalid) {
        std::fprintf(stderr, "concord_coordinator: dropped a robot state: %s\n",
                     filter.counts(channels::ROBOT_STATE).last_error.c_str());
        continue;
      }
      if (verdict == lcmutil::Verdict::kStale) continue;
      if (state.tick == last_tick) {  // the simulator repeats a state whose command it did not get
        command.utime = now_us();
        command.seq = seq_cmd++;
        lcm.publish(channels::JOINT_COMMAND, &command);
        continue;
      }
      if (state.tick < last_tick) {
        std::printf(
            "concord_coordinator: the robot state's tick went back (%lld after %lld): starting "
            "cold\n",
            static_cast<long long>(state.tick), static_cast<long long>(last_tick));
        coord.reset();
      }
      const auto t_tick = Clock::now();
      coord.begin_tick(state);
      const double timeout =
          coord.first_tick() ? scenario.startup_timeout : scenario.solver_timeout;
      // Waits until solver `only` (empty: every solver) has answered or the iteration's timeout.
      auto await_answers = [&](const std::string& only, Clock::time_point t_iter) {
        auto last_send = Clock::now();
        auto pending = [&] { return only.empty() ? !coord.all_answered() : !coord.answered(only); };
        while (pending() && since(t_iter) < timeout && !g_stop) {
          const int wait_ms =
              std::max(1, static_cast<int>(1000 * std::min(0.1, timeout - since(t_iter))));
          lcm.handleTimeout(wait_ms);
          take_answers();
          if (coord.first_tick() && since(last_send) > 1.0 && pending()) {
            // Solvers may still be starting.
            publish_iterates(only.empty() ? coord.missing() : std::vector<std::string>{only});
            last_send = Clock::now();
          }
        }
      };
      bool more = true;
      while (more && !g_stop) {
        const auto t_iter = Clock::now();
        double round_trip = 0;
        if (sequential) {
          // One solver at a time, each with the whole timeout; the iteration's round trip is the
          // longest single one. A solver that does not answer in time ends the iteration (the
          // fallback below), so that no late answer is taken while the next solver computes.
          for (const auto& s : scenario.solvers) {
            const auto t_solver = Clock::now();
            publish_iterates({s});
            await_answers(s, t_solver);
            round_trip = std::max(round_trip, since(t_solver));
            if (g_stop || !coord.answered(s)) break;
          }
        } else {
          publish_iterates({});
          await_answers("", t_iter);
          round_trip = since(t_iter);
        }
        if (g_stop) break;  // stopping: do not report a fallback for a wait cut short
        if (!coord.all_answered()) {
          std::string who;
          for (const auto& m : coord.missing()) who += " " + m;
          std::fprintf(stderr,
                       "concord_coordinator: tick %lld iteration %d: no answer from%s within %.2f "
                       "s: fallback\n",
                       static_cast<long long>(coord.tick()), coord.iteration(), who.c_str(),
                       timeout);
          ++fallbacks;
        }
        more = coord.end_iteration(round_trip);
      }
      if (g_stop) break;
      coord.finish_tick(since(t_tick), command, status, timing);
      command.utime = now_us();
      command.seq = seq_cmd++;
      lcm.publish(channels::JOINT_COMMAND, &command);
      status.utime = now_us();
      status.seq = seq_status++;
      status.dropped_messages = static_cast<int64_t>(filter.total_dropped());
      lcm.publish(channels::ADMM_STATUS, &status);
      timing.utime = now_us();
      timing.seq = seq_timing++;
      lcm.publish(channels::MPC_TIMING, &timing);
      last_tick = state.tick;
      ++ticks;
      if (!quiet && ticks % 100 == 0) {
        std::printf(
            "concord_coordinator: tick %lld t %.2f s: %d ADMM iterations, tick %.2f ms, primal "
            "residual %.2e\n",
            static_cast<long long>(state.tick), state.sim_time, status.iteration,
            1e3 * timing.tick_time, status.num_iterations ? status.primal_residual.back() : 0.0);
        std::fflush(stdout);
      }
    }
    std::printf(
        "concord_coordinator: %lld ticks, %lld with a solver fallback, dropped %llu messages\n",
        static_cast<long long>(ticks), static_cast<long long>(fallbacks),
        static_cast<unsigned long long>(filter.total_dropped()));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_coordinator: %s\n", e.what());
    return 2;
  }
}

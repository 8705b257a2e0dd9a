// integration_log_probe: figures the integration scripts need from a log beyond the summary.
//
//   integration_log_probe LOG joint-speed T0 T1   mean |v_joint| (rad/s) over the robot states with
//                                                 T0 <= sim_time <= T1 (all joints), and their
//                                                 count
//   integration_log_probe LOG sim-time            first and last sim time of the robot states
//   integration_log_probe LOG forward-speed T0 T1 mean forward speed (m/s) between the first and
//                                                 the last robot state with T0 <= sim_time <= T1:
//                                                 their base displacement along the first one's
//                                                 heading over their sim-time difference; and
//                                                 the count of states in the window
//   integration_log_probe LOG horizon-disagreement
//                                                 end-of-horizon base position disagreement,
//                                                 computed here from the raw messages (not the
//                                                 tools' library): per tick after the first, the
//                                                 largest pairwise distance of the subsystems'
//                                                 base_pose[num_stages-1][0..2] in their usable
//                                                 answers to the tick's last ADMM iteration
//                                                 (ADMM_STATUS.iteration - 1); prints
//                                                 "<median m> <p90 m> <ticks>"
//   integration_log_probe LOG solver-overlap      per ADMM iteration answered by two or more
//                                                 solvers, whether one solver's iterate was
//                                                 published (utime) before another solver's
//                                                 answer to the same iteration was: prints
//                                                 "<overlapping iterations> <iterations>"
//   integration_log_probe LOG safe-stop           "<t_command> <t_safe_stop>": the sim time of the
//                                                 tick of the last joint command before the
//                                                 first robot state in the safe stop, and that
//                                                 state's sim time (exit 1 without a safe stop)
//   integration_log_probe LOG answer-gap SUB      the longest run of ticks (ADMM_STATUS) without
//                                                 an answer of subsystem SUB (its channel suffix,
//                                                 e.g. HIND) in time, i.e. logged before the
//                                                 tick's status (a late answer was not used):
//                                                 "<t_last_answer> <t_first_status with missing
//                                                 answers> <ticks>" (sim times; exit 1 without
//                                                 a gap)
//
// Prints "<value> <count>" on one line; exit 1 when no state falls in the window or the log cannot
// be read, 2 on bad usage.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "analysis/log_reader.hpp"

namespace {

class JointSpeed : public concord::analysis::LogVisitor {
 public:
  JointSpeed(double t0, double t1) : t0_(t0), t1_(t1) {}
  void on_robot_state(std::int64_t, const concord::robot_state_t& m) override {
    if (!(m.sim_time >= t0_ && m.sim_time <= t1_)) return;
    ++states;
    for (const double v : m.v) {
      sum += std::abs(v);
      ++values;
    }
  }
  double sum = 0;
  long values = 0, states = 0;

 private:
  double t0_, t1_;
};

class SimTime : public concord::analysis::LogVisitor {
 public:
  void on_robot_state(std::int64_t, const concord::robot_state_t& m) override {
    if (states == 0) first = m.sim_time;
    last = m.sim_time;
    ++states;
  }
  double first = 0, last = 0;
  long states = 0;
};

class ForwardSpeed : public concord::analysis::LogVisitor {
 public:
  ForwardSpeed(double t0, double t1) : t0_(t0), t1_(t1) {}
  void on_robot_state(std::int64_t, const concord::robot_state_t& m) override {
    if (!(m.sim_time >= t0_ && m.sim_time <= t1_)) return;
    if (states == 0) first = m;
    last = m;
    ++states;
  }
  double speed() const {
    const double w = first.base_quaternion[0], x = first.base_quaternion[1],
                 y = first.base_quaternion[2], z = first.base_quaternion[3];
    const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
    const double dx = last.base_position[0] - first.base_position[0];
    const double dy = last.base_position[1] - first.base_position[1];
    const double dt = last.sim_time - first.sim_time;
    return dt > 0 ? (dx * std::cos(yaw) + dy * std::sin(yaw)) / dt : NAN;
  }
  concord::robot_state_t first{}, last{};
  long states = 0;

 private:
  double t0_, t1_;
};

class Disagreement : public concord::analysis::LogVisitor {
 public:
  void on_subsystem_solution(std::int64_t, const std::string& subsystem,
                             const concord::subsystem_solution_t& m) override {
    std::vector<double> p;
    if (m.usable && m.num_stages >= 1 && static_cast<int>(m.base_pose.size()) >= m.num_stages) {
      const auto& pose = m.base_pose[static_cast<std::size_t>(m.num_stages - 1)];
      if (pose.size() >= 3) p.assign(pose.begin(), pose.begin() + 3);
    }
    answers[{m.tick, m.iteration}][subsystem] = p;  // the last answer counts; empty: not usable
    ++subsystems[subsystem];
  }
  void on_admm_status(std::int64_t, const concord::admm_status_t& m) override {
    last_iteration[m.tick] = m.iteration - 1;
  }
  std::map<std::tuple<long, int>, std::map<std::string, std::vector<double>>> answers;
  std::map<std::string, long> subsystems;
  std::map<long, int> last_iteration;
};

class Overlap : public concord::analysis::LogVisitor {
 public:
  void on_admm_iterate(std::int64_t, const std::string& subsystem,
                       const concord::admm_iterate_t& m) override {
    // A re-sent iterate (a solver still starting) counts from its first publication.
    spans[{m.tick, m.iteration}].try_emplace(subsystem, m.utime, -1);
  }
  void on_subsystem_solution(std::int64_t, const std::string& subsystem,
                             const concord::subsystem_solution_t& m) override {
    // The first answer counts, as in Coordinator::accept (a re-sent iterate can be answered twice).
    auto& span = spans[{m.tick, m.iteration}];
    const auto it = span.find(subsystem);
    if (it != span.end() && it->second.second < 0) it->second.second = m.utime;
  }
  /// [published iterate, published answer] per solver, per (tick, iteration).
  std::map<std::tuple<long, int>, std::map<std::string, std::pair<std::int64_t, std::int64_t>>>
      spans;
};

/// numpy's default percentile of sorted values.
double percentile(const std::vector<double>& v, double q) {
  const double pos = q / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

int usage() {
  std::fprintf(stderr,
               "usage: integration_log_probe LOG joint-speed T0 T1\n"
               "       integration_log_probe LOG sim-time\n"
               "       integration_log_probe LOG forward-speed T0 T1\n"
               "       integration_log_probe LOG horizon-disagreement\n"
               "       integration_log_probe LOG solver-overlap\n"
               "       integration_log_probe LOG motion-commands\n"
               "       integration_log_probe LOG safe-stop\n"
               "       integration_log_probe LOG answer-gap SUBSYSTEM\n");
  return 2;
}

bool number(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

/// Ticks and sim times of the states, commands and statuses, answers per subsystem.
class Ticks : public concord::analysis::LogVisitor {
 public:
  void on_robot_state(std::int64_t, const concord::robot_state_t& m) override {
    time[m.tick] = m.sim_time;
    if (m.mode == concord::robot_state_t::MODE_SAFE_STOP && safe_stop_tick < 0)
      safe_stop_tick = m.tick;
  }
  void on_joint_command(std::int64_t, const concord::joint_command_t& m) override {
    if (m.mode != concord::joint_command_t::MODE_SAFE_STOP) commands.push_back(m.tick);
  }
  void on_admm_status(std::int64_t, const concord::admm_status_t& m) override {
    status[m.tick] = std::max(status[m.tick], static_cast<int>(m.missing_answers));
    for (auto& [sub, ticks] : seen) {
      if (ticks.count(m.tick)) answered[sub].insert(m.tick);
    }
  }
  void on_subsystem_solution(std::int64_t, const std::string& sub,
                             const concord::subsystem_solution_t& m) override {
    seen[sub].insert(m.tick);
  }
  std::map<std::int64_t, double> time;
  std::int64_t safe_stop_tick = -1;
  std::vector<std::int64_t> commands;
  std::map<std::int64_t, int> status;                      ///< per tick, missing answers
  std::map<std::string, std::set<std::int64_t>> seen;      ///< answers logged, per tick
  std::map<std::string, std::set<std::int64_t>> answered;  ///< of those, logged before the status
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string log = argv[1], what = argv[2];
  try {
    if (what == "joint-speed" && argc == 5) {
      double t0 = 0, t1 = 0;
      if (!number(argv[3], t0) || !number(argv[4], t1)) return usage();
      JointSpeed probe(t0, t1);
      concord::analysis::read_log(log, probe);
      if (probe.values == 0) {
        std::fprintf(stderr, "integration_log_probe: no robot state with %g <= t <= %g s in %s\n",
                     t0, t1, log.c_str());
        return 1;
      }
      std::printf("%.6f %ld\n", probe.sum / static_cast<double>(probe.values), probe.states);
      return 0;
    }
    if (what == "forward-speed" && argc == 5) {
      double t0 = 0, t1 = 0;
      if (!number(argv[3], t0) || !number(argv[4], t1)) return usage();
      ForwardSpeed probe(t0, t1);
      concord::analysis::read_log(log, probe);
      if (probe.states < 2) {
        std::fprintf(stderr,
                     "integration_log_probe: under 2 robot states with %g <= t <= %g s in %s\n", t0,
                     t1, log.c_str());
        return 1;
      }
      std::printf("%.6f %ld\n", probe.speed(), probe.states);
      return 0;
    }
    if (what == "solver-overlap" && argc == 3) {
      Overlap probe;
      concord::analysis::read_log(log, probe);
      long iterations = 0, overlapping = 0;
      for (const auto& [key, per_solver] : probe.spans) {
        std::vector<std::pair<std::int64_t, std::int64_t>> answered;
        for (const auto& [name, span] : per_solver) {
          if (span.second >= 0) answered.push_back(span);
        }
        if (answered.size() < 2) continue;
        std::sort(answered.begin(), answered.end());
        ++iterations;
        for (std::size_t i = 1; i < answered.size(); ++i) {
          if (answered[i].first < answered[i - 1].second) {
            ++overlapping;
            break;
          }
        }
      }
      if (iterations == 0) {
        std::fprintf(stderr, "integration_log_probe: no iteration with two answers in %s\n",
                     log.c_str());
        return 1;
      }
      std::printf("%ld %ld\n", overlapping, iterations);
      return 0;
    }
    if (what == "horizon-disagreement" && argc == 3) {
      Disagreement probe;
      concord::analysis::read_log(log, probe);
      // The ticks in order; the first one (the cold start) left out.
      std::map<long, int> highest;
      for (const auto& [key, per_subsystem] : probe.answers) {
        const long tick = std::get<0>(key);
        const int it = std::get<1>(key);
        if (!highest.count(tick) || it > highest[tick]) highest[tick] = it;
      }
      std::vector<double> values;
      bool first = true;
      for (const auto& [tick, top] : highest) {
        if (first) {
          first = false;
          continue;
        }
        const int last = probe.last_iteration.count(tick) ? probe.last_iteration[tick] : top;
        const auto found = probe.answers.find({tick, last});
        if (found == probe.answers.end()) continue;
        double worst = -1;
        for (const auto& [a, pa] : found->second) {
          for (const auto& [b, pb] : found->second) {
            if (a >= b || pa.empty() || pb.empty()) continue;
            worst = std::max(worst, std::hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]));
          }
        }
        if (worst >= 0 && std::isfinite(worst)) values.push_back(worst);
      }
      if (probe.subsystems.size() < 2 || values.empty()) {
        std::fprintf(stderr, "integration_log_probe: no tick with 2 usable answers in %s\n",
                     log.c_str());
        return 1;
      }
      std::sort(values.begin(), values.end());
      std::printf("%.9g %.9g %zu\n", percentile(values, 50), percentile(values, 90), values.size());
      return 0;
    }
    if (what == "motion-commands" && argc == 3) {
      // One line per live command (MOTION_COMMAND) of the log's run (log_run_id): forward
      // lateral yaw_rate trunk_height stop deadman_timeout source run_id.
      concord::analysis::LoadOptions options;
      const concord::analysis::RunLog run = concord::analysis::load_run(log, options);
      for (const auto& c : run.live_commands) {
        const auto& m = c.msg;
        std::printf("%.3f %.3f %.3f %.3f %d %.3f %s %lld\n", m.forward, m.lateral, m.yaw_rate,
                    m.trunk_height, m.stop ? 1 : 0, m.deadman_timeout, m.source.c_str(),
                    static_cast<long long>(m.run_id));
      }
      return 0;
    }
    if (what == "safe-stop" && argc == 3) {
      Ticks probe;
      concord::analysis::read_log(log, probe);
      if (probe.safe_stop_tick < 0) {
        std::fprintf(stderr, "integration_log_probe: no robot state in the safe stop in %s\n",
                     log.c_str());
        return 1;
      }
      std::int64_t last = -1;
      for (std::int64_t t : probe.commands) {
        if (t <= probe.safe_stop_tick) last = std::max(last, t);
      }
      const double t_command = probe.time.count(last) ? probe.time[last] : -1.0;
      std::printf("%.6f %.6f\n", t_command, probe.time[probe.safe_stop_tick]);
      return 0;
    }
    if (what == "answer-gap" && argc == 4) {
      Ticks probe;
      concord::analysis::read_log(log, probe);
      const std::set<std::int64_t>& answers = probe.answered[argv[3]];
      std::int64_t best_len = 0, best_last = -1, best_first = -1, len = 0, last = -1, first = -1;
      for (const auto& [tick, missing] : probe.status) {
        if (answers.count(tick)) {
          last = tick;
          len = 0;
          continue;
        }
        if (len++ == 0) first = tick;
        if (len > best_len && missing > 0) {
          best_len = len;
          best_last = last;
          best_first = first;
        }
      }
      if (best_len == 0 || !probe.time.count(best_last) || !probe.time.count(best_first)) {
        std::fprintf(stderr, "integration_log_probe: no gap in the answers of %s in %s\n", argv[3],
                     log.c_str());
        return 1;
      }
      std::printf("%.6f %.6f %lld\n", probe.time[best_last], probe.time[best_first],
                  static_cast<long long>(best_len));
      return 0;
    }
    if (what == "sim-time" && argc == 3) {
      SimTime probe;
      concord::analysis::read_log(log, probe);
      if (probe.states == 0) {
        std::fprintf(stderr, "integration_log_probe: no robot state in %s\n", log.c_str());
        return 1;
      }
      std::printf("%.6f %.6f\n", probe.first, probe.last);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "integration_log_probe: %s\n", e.what());
    return 1;
  }
  return usage();
}

#include "analysis/log_reader.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "concord/lcm/message_filter.hpp"

namespace concord::analysis {

namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

/// Decodes one payload into a fresh Msg; on success calls f(msg), otherwise counts the failure.
template <class Msg, class F>
void decode_and(const lcm::LogEvent& event, ChannelStats& stats, LogIndex& index,
                LogVisitor& visitor, F&& f) {
  Msg msg;
  std::optional<std::string> error;
  error = lcmutil::decode(event.data, event.datalen, msg);  // caps allocations itself
  if (error) {
    ++stats.undecodable;
    ++index.undecodable;
    stats.last_error = *error;
    visitor.on_undecodable(event.timestamp, event.channel, *error);
    return;
  }
  f(msg);
}

}  // namespace

const char* type_name(MessageKind kind) {
  switch (kind) {
    case MessageKind::kRobotState:
      return concord::robot_state_t::getTypeName();
    case MessageKind::kJointCommand:
      return concord::joint_command_t::getTypeName();
    case MessageKind::kAdmmIterate:
      return concord::admm_iterate_t::getTypeName();
    case MessageKind::kSubsystemSolution:
      return concord::subsystem_solution_t::getTypeName();
    case MessageKind::kSimControl:
      return concord::sim_control_t::getTypeName();
    case MessageKind::kAdmmStatus:
      return concord::admm_status_t::getTypeName();
    case MessageKind::kMpcTiming:
      return concord::mpc_timing_t::getTypeName();
    case MessageKind::kMotionCommand:
      return concord::motion_command_t::getTypeName();
    case MessageKind::kHealth:
      return concord::health_t::getTypeName();
    case MessageKind::kOther:
      break;
  }
  return "";
}

ChannelInfo classify_channel(const std::string& channel) {
  ChannelInfo info;
  const std::string iterate_prefix = std::string(channels::ADMM_ITERATE) + "_";
  const std::string solution_prefix = std::string(channels::SUBSYSTEM_SOLUTION) + "_";
  if (channel == channels::ROBOT_STATE) {
    info.kind = MessageKind::kRobotState;
  } else if (channel == channels::JOINT_COMMAND) {
    info.kind = MessageKind::kJointCommand;
  } else if (channel == channels::SIM_CONTROL) {
    info.kind = MessageKind::kSimControl;
  } else if (channel == channels::ADMM_STATUS) {
    info.kind = MessageKind::kAdmmStatus;
  } else if (channel == channels::MPC_TIMING) {
    info.kind = MessageKind::kMpcTiming;
  } else if (channel == channels::MOTION_COMMAND || channel == channels::MOTION_COMMAND_ACTIVE) {
    info.kind = MessageKind::kMotionCommand;
  } else if (channel == channels::HEALTH) {
    info.kind = MessageKind::kHealth;
  } else if (starts_with(channel, iterate_prefix)) {
    info.kind = MessageKind::kAdmmIterate;
    info.subsystem = channel.substr(iterate_prefix.size());
  } else if (starts_with(channel, solution_prefix)) {
    info.kind = MessageKind::kSubsystemSolution;
    info.subsystem = channel.substr(solution_prefix.size());
  }
  return info;
}

double ChannelStats::rate() const {
  if (events < 2 || last_utime <= first_utime) return 0.0;
  return static_cast<double>(events - 1) / (1e-6 * static_cast<double>(last_utime - first_utime));
}

double LogIndex::duration() const {
  return events == 0 ? 0.0 : 1e-6 * static_cast<double>(last_utime - first_utime);
}

void LogVisitor::on_robot_state(std::int64_t, const concord::robot_state_t&) {}
void LogVisitor::on_joint_command(std::int64_t, const concord::joint_command_t&) {}
void LogVisitor::on_admm_iterate(std::int64_t, const std::string&, const concord::admm_iterate_t&) {
}
void LogVisitor::on_subsystem_solution(std::int64_t, const std::string&,
                                       const concord::subsystem_solution_t&) {}
void LogVisitor::on_sim_control(std::int64_t, const concord::sim_control_t&) {}
void LogVisitor::on_health(std::int64_t, const concord::health_t&) {}
void LogVisitor::on_admm_status(std::int64_t, const concord::admm_status_t&) {}
void LogVisitor::on_mpc_timing(std::int64_t, const concord::mpc_timing_t&) {}
void LogVisitor::on_motion_command(std::int64_t, bool, const concord::motion_command_t&) {}
void LogVisitor::on_undecodable(std::int64_t, const std::string&, const std::string&) {}
void LogVisitor::on_other(std::int64_t, const std::string&, int) {}

LogIndex read_log(const std::string& path, LogVisitor& visitor) {
  // lcm::LogFile "opens" a directory (reading it then finds no event): say what is wrong instead.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    const bool other = ec && ec != std::errc::no_such_file_or_directory;
    throw std::runtime_error(path + ": " +
                             (other ? ec.message() : std::string("no such log file")));
  }
  if (std::filesystem::is_directory(status)) {
    throw std::runtime_error(path + ": is a directory, not an lcm-logger log");
  }
  lcm::LogFile log(path, "r");
  if (!log.good()) {
    throw std::runtime_error(path + ": cannot open the log (" + std::strerror(errno) + ")");
  }

  LogIndex index;
  index.path = path;
  std::FILE* file = log.getFilePtr();
  off_t end_of_last_event = 0;  // file offset after the last whole event read
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    if (event->datalen < 0) break;  // a corrupt event header: nothing after it can be trusted
    end_of_last_event = file != nullptr ? ftello(file) : -1;
    auto [it, inserted] = index.channels.try_emplace(event->channel);
    ChannelStats& stats = it->second;
    if (inserted) {
      stats.info = classify_channel(event->channel);
      stats.first_utime = event->timestamp;
    }
    ++stats.events;
    stats.bytes += static_cast<std::uint64_t>(event->datalen);
    stats.last_utime = event->timestamp;
    if (index.events == 0) index.first_utime = event->timestamp;
    ++index.events;
    index.last_utime = event->timestamp;

    const std::int64_t t = event->timestamp;
    const std::string& sub = stats.info.subsystem;
    switch (stats.info.kind) {
      case MessageKind::kRobotState:
        decode_and<concord::robot_state_t>(*event, stats, index, visitor,
                                           [&](const auto& m) { visitor.on_robot_state(t, m); });
        break;
      case MessageKind::kJointCommand:
        decode_and<concord::joint_command_t>(
            *event, stats, index, visitor, [&](const auto& m) { visitor.on_joint_command(t, m); });
        break;
      case MessageKind::kAdmmIterate:
        decode_and<concord::admm_iterate_t>(*event, stats, index, visitor, [&](const auto& m) {
          visitor.on_admm_iterate(t, sub, m);
        });
        break;
      case MessageKind::kSubsystemSolution:
        decode_and<concord::subsystem_solution_t>(
            *event, stats, index, visitor,
            [&](const auto& m) { visitor.on_subsystem_solution(t, sub, m); });
        break;
      case MessageKind::kSimControl:
        decode_and<concord::sim_control_t>(*event, stats, index, visitor,
                                           [&](const auto& m) { visitor.on_sim_control(t, m); });
        break;
      case MessageKind::kHealth:
        decode_and<concord::health_t>(*event, stats, index, visitor,
                                      [&](const auto& m) { visitor.on_health(t, m); });
        break;
      case MessageKind::kAdmmStatus:
        decode_and<concord::admm_status_t>(*event, stats, index, visitor,
                                           [&](const auto& m) { visitor.on_admm_status(t, m); });
        break;
      case MessageKind::kMpcTiming:
        decode_and<concord::mpc_timing_t>(*event, stats, index, visitor,
                                          [&](const auto& m) { visitor.on_mpc_timing(t, m); });
        break;
      case MessageKind::kMotionCommand: {
        const bool active = event->channel == channels::MOTION_COMMAND_ACTIVE;
        decode_and<concord::motion_command_t>(*event, stats, index, visitor, [&](const auto& m) {
          visitor.on_motion_command(t, active, m);
        });
        break;
      }
      case MessageKind::kOther:
        visitor.on_other(t, event->channel, event->datalen);
        break;
    }
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && end_of_last_event >= 0 && static_cast<std::uintmax_t>(end_of_last_event) < size) {
    index.unread_bytes = size - static_cast<std::uintmax_t>(end_of_last_event);
  }
  return index;
}

namespace {

/// The first run id in a log: of the first valid ROBOT_STATE, else of the first decodable concord
/// message.
class FirstRunId : public LogVisitor {
 public:
  /// Thrown to stop reading at the first valid robot state.
  struct Found {};

  void on_robot_state(std::int64_t, const concord::robot_state_t& m) override {
    if (lcmutil::find_error(m, -1)) return any(m);
    state = m.run_id;
    throw Found{};
  }
  void on_joint_command(std::int64_t, const concord::joint_command_t& m) override { any(m); }
  void on_admm_iterate(std::int64_t, const std::string&,
                       const concord::admm_iterate_t& m) override {
    any(m);
  }
  void on_subsystem_solution(std::int64_t, const std::string&,
                             const concord::subsystem_solution_t& m) override {
    any(m);
  }
  void on_sim_control(std::int64_t, const concord::sim_control_t& m) override { any(m); }
  void on_health(std::int64_t, const concord::health_t& m) override { any(m); }
  void on_admm_status(std::int64_t, const concord::admm_status_t& m) override { any(m); }
  void on_mpc_timing(std::int64_t, const concord::mpc_timing_t& m) override { any(m); }
  void on_motion_command(std::int64_t, bool, const concord::motion_command_t& m) override {
    any(m);
  }

  std::optional<std::int64_t> state, first;

 private:
  template <class Msg>
  void any(const Msg& m) {
    if (!first) first = m.run_id;
  }
};

/// Keeps, of the run run.run_id, on each stream (a channel, and for HEALTH and MOTION_COMMAND a
/// publisher) only the messages whose sequence numbers move on, as the run's receivers do
/// (lcmutil::MessageFilter), so that a duplicate, replayed or forged message in the log does not
/// enter the figures; they are counted in RunLog::dropped, the messages of another run in
/// RunLog::foreign. Robot states and joint commands are validated as well.
class Loader : public LogVisitor {
 public:
  Loader(RunLog& run, const LoadOptions& options)
      : run_(run), options_(options), filter_(run.run_id.id) {}

  template <class Msg>
  bool keep(const std::string& key, const Msg& m,
            const std::optional<std::string>& invalid = std::nullopt) {
    const lcmutil::Verdict verdict = filter_.classify(key, m.run_id, m.seq, invalid);
    if (verdict == lcmutil::Verdict::kOk) return true;
    ++(verdict == lcmutil::Verdict::kForeign ? run_.foreign : run_.dropped)[key];
    return false;
  }

  // States and commands are validated too, as their receivers do: an invalid one with the next
  // seq must not take the seq of the valid one that follows.
  void on_robot_state(std::int64_t t, const concord::robot_state_t& m) override {
    if (keep(channels::ROBOT_STATE, m, lcmutil::find_error(m, -1)))
      run_.robot_states.push_back({t, m});
  }
  void on_joint_command(std::int64_t t, const concord::joint_command_t& m) override {
    if (keep(channels::JOINT_COMMAND, m, lcmutil::find_error(m, -1)))
      run_.joint_commands.push_back({t, m});
  }
  void on_admm_iterate(std::int64_t t, const std::string& sub,
                       const concord::admm_iterate_t& m) override {
    if (!keep(std::string(channels::ADMM_ITERATE) + "_" + sub, m)) return;
    IterateStamp& last = last_iterate_[sub];
    if (last.tick != m.tick || last.iteration != m.iteration) last = {m.tick, m.iteration, {}};
    last.utimes.push_back(m.utime);  // a re-send of the same iterate adds its time
    if (options_.keep_iterates) run_.iterates[sub].push_back({t, m});
  }
  void on_subsystem_solution(std::int64_t t, const std::string& sub,
                             const concord::subsystem_solution_t& m) override {
    if (!keep(std::string(channels::SUBSYSTEM_SOLUTION) + "_" + sub, m)) return;
    SolveRecord r;
    r.log_utime = t;
    r.tick = m.tick;
    r.iteration = m.iteration;
    r.status = m.status;
    r.ipopt_iterations = m.ipopt_iterations;
    r.usable = m.usable != 0;
    r.cost = m.cost;
    r.max_dynamics_residual = m.max_dynamics_residual;
    r.solve_time = m.solve_time;
    r.eval_time = m.eval_time;
    r.receive_to_send = m.receive_to_send;
    r.send_utime = m.utime;
    const auto it = last_iterate_.find(sub);  // an answer follows its iterate in the log
    if (it != last_iterate_.end() && it->second.tick == m.tick &&
        it->second.iteration == m.iteration && !it->second.utimes.empty()) {
      // Of the iterate's sends, the latest before the solver received it (the answer's send time
      // less its receive-to-send time; LCM's utime is in microseconds).
      const std::int64_t received =
          m.utime - static_cast<std::int64_t>(1e6 * m.receive_to_send) + 2;
      r.iterate_utime = it->second.utimes.front();
      for (std::int64_t u : it->second.utimes) {
        if (u <= received) r.iterate_utime = u;
      }
    }
    if (m.num_stages >= 1 && m.base_pose.size() >= static_cast<std::size_t>(m.num_stages) &&
        m.base_pose[static_cast<std::size_t>(m.num_stages) - 1].size() >= 3) {
      const auto& last = m.base_pose[static_cast<std::size_t>(m.num_stages) - 1];
      for (int i = 0; i < 3; ++i) r.end_position[i] = last[static_cast<std::size_t>(i)];
    }
    run_.solves[sub].push_back(r);
    if (options_.keep_solutions) run_.solutions[sub].push_back({t, m});
  }
  void on_motion_command(std::int64_t t, bool active, const concord::motion_command_t& m) override {
    const std::string key =
        std::string(active ? channels::MOTION_COMMAND_ACTIVE : channels::MOTION_COMMAND) + "/" +
        m.source;
    if (keep(key, m)) (active ? run_.active_commands : run_.live_commands).push_back({t, m});
  }
  void on_health(std::int64_t t, const concord::health_t& m) override {
    if (keep(std::string(channels::HEALTH) + "/" + m.source, m)) run_.health.push_back({t, m});
  }
  void on_sim_control(std::int64_t t, const concord::sim_control_t& m) override {
    if (keep(channels::SIM_CONTROL, m)) run_.sim_control.push_back({t, m});
  }
  void on_admm_status(std::int64_t t, const concord::admm_status_t& m) override {
    if (keep(channels::ADMM_STATUS, m)) run_.admm_status.push_back({t, m});
  }
  void on_mpc_timing(std::int64_t t, const concord::mpc_timing_t& m) override {
    if (keep(channels::MPC_TIMING, m)) run_.mpc_timing.push_back({t, m});
  }

 private:
  RunLog& run_;
  const LoadOptions& options_;
  lcmutil::MessageFilter filter_;
  struct IterateStamp {
    std::int64_t tick = -1;
    std::int32_t iteration = -1;
    std::vector<std::int64_t> utimes;  ///< every send of it (re-sends after a lost datagram)
  };
  std::map<std::string, IterateStamp> last_iterate_;  // per subsystem, the latest iterate
};

}  // namespace

LogRunId log_run_id(const std::string& path) {
  const std::filesystem::path file = std::filesystem::path(path).parent_path() / "run_id";
  std::error_code ec;
  if (std::filesystem::is_regular_file(file, ec)) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    const auto begin = line.find_first_not_of(" \t\r");
    const auto end = line.find_last_not_of(" \t\r");
    const std::string text =
        begin == std::string::npos ? std::string() : line.substr(begin, end - begin + 1);
    char* stop = nullptr;
    errno = 0;
    const long long id = std::strtoll(text.c_str(), &stop, 10);
    if (!in.good() && !in.eof()) throw std::runtime_error(file.string() + ": cannot be read");
    if (text.empty() || *stop != '\0' || errno == ERANGE) {
      throw std::runtime_error(file.string() + ": '" + text +
                               "' is not a run id (an integer, as tools/launch.sh writes)");
    }
    return {static_cast<std::int64_t>(id), file.string()};
  }
  FirstRunId first;
  try {
    read_log(path, first);
  } catch (const FirstRunId::Found&) {
  }
  if (first.state) return {*first.state, "the first ROBOT_STATE"};
  if (first.first) return {*first.first, "the first message"};
  return {0, "none"};
}

RunLog load_run(const std::string& path, const LoadOptions& options) {
  RunLog run;
  run.run_id = options.run_id ? LogRunId{*options.run_id, "given"} : log_run_id(path);
  Loader loader(run, options);
  run.index = read_log(path, loader);
  // Solvers that answered nothing decodable still get their (empty) entry.
  for (const auto& [channel, stats] : run.index.channels) {
    if (stats.info.kind == MessageKind::kSubsystemSolution) run.solves[stats.info.subsystem];
  }
  return run;
}

}  // namespace concord::analysis

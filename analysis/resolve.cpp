#include "analysis/resolve.hpp"

#include "common/paths/data_dir.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <stdexcept>
#include <tuple>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/message_filter.hpp"
#include "concord/lcm/validate.hpp"
#include "common/messages/translate.hpp"
#include "in_process/in_process_controller.hpp"

namespace concord::analysis {
namespace {

std::string upper(const std::string& s) {
  std::string u;
  for (char c : s) u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

/// The encoded bytes of a message (the LCM wire format: exact doubles).
template <class Msg>
std::vector<char> bytes_of(const Msg& m) {
  std::vector<char> b(static_cast<std::size_t>(m.getEncodedSize()));
  if (m.encode(b.data(), 0, static_cast<int>(b.size())) < 0) b.clear();
  return b;
}

/// The iterate without what legitimately differs between a run and a replay.
std::vector<char> comparable(concord::admm_iterate_t m) {
  m.utime = 0;
  m.seq = 0;
  m.run_id = 0;
  return bytes_of(m);
}
std::vector<char> comparable(concord::subsystem_solution_t m) {
  m.utime = 0;
  m.seq = 0;
  m.run_id = 0;
  m.solve_time = 0;
  m.eval_time = 0;
  m.receive_to_send = 0;
  m.receive_to_send_cpu = 0;
  return bytes_of(m);
}

/// Positions of the log's messages by key, in file order, with the logger's times: lookups take
/// the first one inside a time window (a segment of the run between resets of the tick counter).
template <class Key>
class TimedIndex {
 public:
  void add(const Key& key, std::int64_t log_utime, std::size_t position) {
    entries_[key].push_back({log_utime, position});
  }
  /// Positions of key logged in [from, to).
  std::vector<std::size_t> find(const Key& key, std::int64_t from, std::int64_t to) const {
    std::vector<std::size_t> out;
    const auto it = entries_.find(key);
    if (it == entries_.end()) return out;
    for (const auto& [t, p] : it->second) {
      if (t >= from && t < to) out.push_back(p);
    }
    return out;
  }

 private:
  std::map<Key, std::vector<std::pair<std::int64_t, std::size_t>>> entries_;
};

using CallKey = std::tuple<std::string, std::int64_t, int>;  // SUBSYSTEM, tick, iteration

ConfigFigures figures(const std::string& label, const std::vector<ResolvedTick>& ticks, bool log) {
  ConfigFigures f;
  f.label = label;
  std::vector<double> sum, crit, tick, admm, ipopt;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const ResolvedTick& t = ticks[i];
    const bool cold = i == 0 || t.reset_before;
    if (i == 0) {
      f.first_tick_solve_sum = log ? t.log_solve_sum : t.replay.solve_sum;
      f.first_tick_admm_iterations = log ? t.log_admm_iterations : t.replay.admm_iterations;
    }
    if (cold) continue;
    if (log) {
      if (t.has_timing) {
        sum.push_back(t.log_solve_sum);
        tick.push_back(t.log_tick_time);
      }
      if (t.has_status) admm.push_back(t.log_admm_iterations);
      if (t.log_solve_critical > 0 || t.log_ipopt_iterations > 0) {
        crit.push_back(t.log_solve_critical);
        ipopt.push_back(t.log_ipopt_iterations);
      }
    } else {
      sum.push_back(t.replay.solve_sum);
      crit.push_back(t.replay.solve_critical);
      tick.push_back(t.replay.tick_time);
      admm.push_back(t.replay.admm_iterations);
      ipopt.push_back(t.replay.ipopt_iterations);
    }
  }
  f.solve_sum = stats_of(std::move(sum));
  f.solve_critical = stats_of(std::move(crit));
  f.tick_time = stats_of(std::move(tick));
  f.admm_iterations = stats_of(std::move(admm));
  f.ipopt_iterations = stats_of(std::move(ipopt));
  return f;
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

const char* stop_name(int reason) {
  switch (reason) {
    case concord::admm_status_t::STOP_CONVERGED:
      return "converged";
    case concord::admm_status_t::STOP_ITERATION_CAP:
      return "iteration_cap";
    case concord::admm_status_t::STOP_TIME_BUDGET:
      return "time_budget";
    case concord::admm_status_t::STOP_SOLVER_TIMEOUT:
      return "solver_timeout";
    case concord::admm_status_t::STOP_SOLVER_FAILED:
      return "solver_failed";
    default:
      return "unknown";
  }
}

}  // namespace

std::vector<RecordedTick> select_ticks(const RunLog& log, int num_joints, int num_feet,
                                       const SelectOptions& options, SelectCounts* counts) {
  SelectCounts c;
  std::set<std::int64_t> answered;
  for (const auto& cmd : log.joint_commands) answered.insert(cmd.msg.tick);
  lcmutil::MessageFilter filter(log.run_id.id);  // the log's run: other runs' states are foreign
  std::vector<RecordedTick> out;
  std::int64_t last_tick = -1;
  for (const auto& s : log.robot_states) {
    ++c.robot_states;
    // As concord_coordinator's loop: invalid and stale states are dropped, a repeated tick only
    // re-publishes the command, a tick going back starts cold.
    const auto verdict = filter.check(channels::ROBOT_STATE, s.msg, num_joints, num_feet);
    if (verdict == lcmutil::Verdict::kForeign) {
      ++c.foreign;
      continue;
    }
    if (verdict == lcmutil::Verdict::kInvalid) {
      ++c.invalid;
      continue;
    }
    if (verdict == lcmutil::Verdict::kStale) {
      ++c.stale;
      continue;
    }
    if (s.msg.tick == last_tick) {
      ++c.repeated;
      continue;
    }
    const bool reset = s.msg.tick < last_tick;
    last_tick = s.msg.tick;
    if (reset) ++c.resets;
    if (!answered.count(s.msg.tick)) {
      ++c.unanswered;
      if (options.answered_only) continue;
    }
    if (options.max_ticks >= 0 && static_cast<std::int64_t>(out.size()) >= options.max_ticks)
      continue;  // keep counting
    out.push_back({s.msg, s.log_utime, reset});
  }
  if (counts) *counts = c;
  return out;
}

void torque_difference(const std::vector<double>& a, const std::vector<double>& b, double& max_abs,
                       double& rms) {
  if (a.size() != b.size()) {
    max_abs = rms = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  max_abs = 0;
  double sq = 0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    const double d = a[j] - b[j];
    max_abs = std::max(max_abs, std::abs(d));
    sq += d * d;
  }
  rms = a.empty() ? 0 : std::sqrt(sq / static_cast<double>(a.size()));
}

// ---- Resolver ----------------------------------------------------------------------------

Resolver::Resolver(const config::Scenario& scenario)
    : controller_(std::make_unique<in_process::InProcessController>(scenario)) {}

Resolver::~Resolver() = default;

const config::Scenario& Resolver::scenario() const { return controller_->coordinator().scenario(); }

int Resolver::horizon() const {
  return controller_->num_solvers() == 0 ? 0 : controller_->solver(0).problem().num_stages();
}

Resolver::Tick Resolver::tick(const concord::robot_state_t& state, const CallObserver& observer,
                              const CallCount& calls) {
  Tick out;
  in_process::DirectLink& link = controller_->link();
  // Per ADMM iteration, the slowest solver's first call.
  std::vector<double> slowest;
  link.set_call_count([&](int i, const control::AdmmIterate& it) {
    if (!calls) return 1;
    messages::to_message(it, iterate_msg_);
    return calls(i, iterate_msg_);
  });
  int last_solver = -1, last_iteration = -1;
  link.set_observer(
      [&](int i, const control::AdmmIterate& it, const control::SubsystemSolution& a) {
        const bool first_call = i != last_solver || it.iteration != last_iteration;
        last_solver = i;
        last_iteration = it.iteration;
        if (observer) {
          messages::to_message(it, iterate_msg_);
          messages::to_message(a, answer_msg_);
          observer(i, iterate_msg_, answer_msg_);
        }
        if (!first_call) return;  // the coordinator took the first answer
        out.usable = out.usable && a.usable;
        out.solve_sum += a.solve_time;
        out.ipopt_iterations += a.ipopt_iterations;
        if (static_cast<int>(slowest.size()) <= it.iteration) slowest.resize(it.iteration + 1, 0.0);
        slowest[it.iteration] = std::max(slowest[it.iteration], a.solve_time);
      });
  control::RobotState s;
  messages::from_message(state, s);
  const control::TickRecord& r = controller_->tick(s, state.tick);
  link.set_observer({});
  link.set_call_count({});
  for (double t : slowest) out.solve_critical += t;
  messages::to_message(r.command, r.tick, out.command);
  out.tick = state.tick;
  out.sim_time = state.sim_time;
  out.admm_iterations = r.iterations;
  out.stop_reason = static_cast<std::int8_t>(r.stop_reason);
  out.primal_residual = r.primal_residual.empty() ? 0.0 : r.primal_residual.back();
  out.tick_time = r.tick_time;
  return out;
}

// ---- the comparison ----------------------------------------------------------------------

namespace {

/// The log's messages by tick (and by subsystem and iteration).
struct MessageIndex {
  explicit MessageIndex(const RunLog& log) {
    for (std::size_t i = 0; i < log.joint_commands.size(); ++i)
      commands.add(log.joint_commands[i].msg.tick, log.joint_commands[i].log_utime, i);
    for (std::size_t i = 0; i < log.admm_status.size(); ++i)
      status.add(log.admm_status[i].msg.tick, log.admm_status[i].log_utime, i);
    for (std::size_t i = 0; i < log.mpc_timing.size(); ++i)
      timing.add(log.mpc_timing[i].msg.tick, log.mpc_timing[i].log_utime, i);
    for (const auto& [sub, v] : log.iterates) {
      for (std::size_t i = 0; i < v.size(); ++i)
        iterates.add({sub, v[i].msg.tick, v[i].msg.iteration}, v[i].log_utime, i);
    }
    for (const auto& [sub, v] : log.solutions) {
      for (std::size_t i = 0; i < v.size(); ++i)
        answers.add({sub, v[i].msg.tick, v[i].msg.iteration}, v[i].log_utime, i);
    }
    for (const auto& [sub, v] : log.solves) {
      for (std::size_t i = 0; i < v.size(); ++i)
        solves.add({sub, v[i].tick, v[i].iteration}, v[i].log_utime, i);
    }
  }
  TimedIndex<std::int64_t> commands, status, timing;
  TimedIndex<CallKey> iterates, answers, solves;
};

/// Per selected tick, the logger-time window [from, to) of its segment (the run between resets of
/// the tick counter): lookups stay inside it.
struct Segments {
  explicit Segments(const std::vector<RecordedTick>& ticks) : from(ticks.size()), to(ticks.size()) {
    std::int64_t start = std::numeric_limits<std::int64_t>::min();
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      if (ticks[i].reset_before) start = ticks[i].log_utime;
      from[i] = start;
    }
    std::int64_t end = std::numeric_limits<std::int64_t>::max();
    for (std::size_t i = ticks.size(); i-- > 0;) {
      to[i] = end;
      if (ticks[i].reset_before) end = ticks[i].log_utime;
    }
  }
  std::vector<std::int64_t> from, to;
};

/// The log's subsystems: its ADMM_STATUS, else the suffixes of its solution channels.
std::vector<std::string> log_subsystems(const RunLog& log) {
  std::vector<std::string> subs;
  if (!log.admm_status.empty()) {
    for (const auto& s : log.admm_status.front().msg.subsystems) subs.push_back(s);
  } else {
    for (const auto& [sub, records] : log.solves) subs.push_back(sub);
  }
  return subs;
}

/// One tick's replay against the log: the observer compares every call's iterate and answer with
/// the logged ones, the call count repeats what the log shows repeated.
class TickComparison {
 public:
  TickComparison(const RunLog& log, const MessageIndex& index, std::int64_t from, std::int64_t to,
                 ResolvedTick& out)
      : log_(log), index_(index), from_(from), to_(to), out_(out) {}

  void observe(const concord::admm_iterate_t& it, const concord::subsystem_solution_t& answer) {
    const CallKey key{upper(it.subsystem), it.tick, it.iteration};
    call_index_ = key == current_ ? call_index_ + 1 : 0;  // repeated calls come one after another
    current_ = key;
    const auto li = log_.iterates.find(std::get<0>(key));
    if (li != log_.iterates.end() && call_index_ == 0) {
      if (const auto pos = index_.iterates.find(key, from_, to_); !pos.empty()) {
        ++out_.iterates_compared;
        if (comparable(li->second[pos.front()].msg) == comparable(it)) ++out_.iterates_identical;
      }
    }
    const auto ls = log_.solutions.find(std::get<0>(key));
    if (ls != log_.solutions.end()) {
      const auto pos = index_.answers.find(key, from_, to_);
      const auto n = static_cast<std::size_t>(call_index_);
      if (n < pos.size()) {
        ++out_.answers_compared;
        if (comparable(ls->second[pos[n]].msg) == comparable(answer)) ++out_.answers_identical;
      }
    }
  }

  int calls(const concord::admm_iterate_t& it, bool repeat_logged_calls) {
    if (!repeat_logged_calls) return 1;
    const auto n =
        index_.answers.find({upper(it.subsystem), it.tick, it.iteration}, from_, to_).size();
    if (n > 1) out_.repeated_calls += static_cast<int>(n) - 1;
    return std::max<int>(1, static_cast<int>(n));
  }

  /// What the log recorded for the tick: command (and the torque difference), status, timing,
  /// and the solver calls of each ADMM iteration (the first answer per subsystem and iteration is
  /// the one the coordinator took; more are answers to re-sent iterates).
  void take_logged(std::int64_t tick) {
    if (const auto pos = index_.commands.find(tick, from_, to_); !pos.empty()) {
      const concord::joint_command_t& c = log_.joint_commands[pos.front()].msg;
      out_.has_command = true;
      torque_difference(out_.replay.command.tau_ff, c.tau_ff, out_.tau_max_abs_diff,
                        out_.tau_rms_diff);
    }
    if (const auto pos = index_.status.find(tick, from_, to_); !pos.empty()) {
      const concord::admm_status_t& s = log_.admm_status[pos.front()].msg;
      out_.has_status = true;
      out_.log_admm_iterations = s.iteration;
      out_.log_stop_reason = s.stop_reason;
    }
    if (const auto pos = index_.timing.find(tick, from_, to_); !pos.empty()) {
      const concord::mpc_timing_t& t = log_.mpc_timing[pos.front()].msg;
      out_.has_timing = true;
      for (double s : t.solve_time) out_.log_solve_sum += s;
      out_.log_tick_time = t.tick_time;
    }
    const int log_iterations = out_.has_status ? out_.log_admm_iterations : 1;
    for (int k = 0; k < std::max(1, log_iterations); ++k) {
      double slowest = 0;
      bool any = false;
      for (const auto& [sub, v] : log_.solves) {
        const auto pos = index_.solves.find({sub, tick, k}, from_, to_);
        if (pos.empty()) continue;
        any = true;
        slowest = std::max(slowest, v[pos.front()].solve_time);
        out_.log_ipopt_iterations += v[pos.front()].ipopt_iterations;
        out_.log_repeated_calls += static_cast<int>(pos.size()) - 1;
      }
      if (any) out_.log_solve_critical += slowest;
    }
  }

 private:
  const RunLog& log_;
  const MessageIndex& index_;
  std::int64_t from_, to_;
  ResolvedTick& out_;
  CallKey current_;
  int call_index_ = 0;
};

/// Adds one tick's comparison to the report's totals.
void add_to_totals(const ResolvedTick& t, ResolveReport& rep, double& tau_sq,
                   std::uint64_t& tau_n) {
  const std::int64_t tick = t.replay.tick;
  if (!t.replay.usable) ++rep.unusable_ticks;
  if (t.has_command) {
    if (!(t.tau_max_abs_diff <= rep.tau_max_abs_diff)) {  // NaN too
      rep.tau_max_abs_diff = t.tau_max_abs_diff;
      rep.tau_max_tick = tick;
    }
    const auto joints = static_cast<double>(t.replay.command.tau_ff.size());
    tau_sq += t.tau_rms_diff * t.tau_rms_diff * joints;
    tau_n += t.replay.command.tau_ff.size();
    ++rep.ticks_with_command;
  }
  if (t.has_timing) rep.log_has_timing = true;
  if (t.has_status && t.log_stop_reason >= concord::admm_status_t::STOP_SOLVER_TIMEOUT)
    ++rep.log_fallback_ticks;
  rep.iterates_compared += static_cast<std::uint64_t>(t.iterates_compared);
  rep.iterates_identical += static_cast<std::uint64_t>(t.iterates_identical);
  rep.answers_compared += static_cast<std::uint64_t>(t.answers_compared);
  rep.answers_identical += static_cast<std::uint64_t>(t.answers_identical);
  if (t.iterates_identical < t.iterates_compared && rep.first_iterate_difference < 0)
    rep.first_iterate_difference = tick;
  if (t.answers_identical < t.answers_compared && rep.first_answer_difference < 0)
    rep.first_answer_difference = tick;
  rep.log_repeated_calls += static_cast<std::uint64_t>(t.log_repeated_calls);
  rep.repeated_calls += static_cast<std::uint64_t>(t.repeated_calls);
}

}  // namespace

ResolveReport resolve_log(const RunLog& log, const config::Scenario& scenario,
                          const ResolveOptions& options) {
  ResolveReport rep;
  rep.log_path = log.index.path;
  rep.run_id = log.run_id;
  rep.scenario = scenario.name;
  rep.solvers = scenario.solvers;
  rep.answered_only = options.select.answered_only;
  Resolver resolver(scenario);
  rep.horizon = resolver.horizon();
  const int nj = resolver.controller().coordinator().robot().num_joints();
  const int nf = static_cast<int>(scenario.config.robot.feet.size());
  const std::vector<RecordedTick> ticks = select_ticks(log, nj, nf, options.select, &rep.counts);
  if (ticks.empty()) {
    throw std::runtime_error(log.index.path + ": no robot state to re-solve (" +
                             std::to_string(rep.counts.robot_states) + " ROBOT_STATE messages, " +
                             std::to_string(rep.counts.invalid) + " invalid for the scenario's " +
                             std::to_string(nj) + "-joint robot)");
  }
  rep.log_subsystems = log_subsystems(log);
  const MessageIndex index(log);
  const Segments segments(ticks);
  double tau_sq = 0;
  std::uint64_t tau_n = 0;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ResolvedTick rt;
    rt.reset_before = ticks[i].reset_before;
    TickComparison compare(log, index, segments.from[i], segments.to[i], rt);
    rt.replay = resolver.tick(
        ticks[i].state,
        [&](int, const concord::admm_iterate_t& it, const concord::subsystem_solution_t& a) {
          compare.observe(it, a);
        },
        [&](int, const concord::admm_iterate_t& it) {
          return compare.calls(it, options.repeat_logged_calls);
        });
    compare.take_logged(ticks[i].state.tick);
    add_to_totals(rt, rep, tau_sq, tau_n);
    rep.ticks.push_back(std::move(rt));
    if (options.progress) options.progress(i, rep.ticks.back());
  }
  rep.tau_rms_diff = tau_n ? std::sqrt(tau_sq / static_cast<double>(tau_n)) : 0.0;
  rep.log = figures("log [" + join(rep.log_subsystems, ",") + "]", rep.ticks, true);
  rep.replay = figures(scenario.name + " [" + join(scenario.solvers, ",") + "]", rep.ticks, false);
  return rep;
}

// ---- output ------------------------------------------------------------------------------

namespace {

/// The log and the states re-solved.
void print_selection(std::ostream& out, const ResolveReport& r) {
  char line[512];
  const SelectCounts& c = r.counts;
  out << "log         " << r.log_path << " (run id " << r.run_id.id << ", " << r.run_id.source
      << ")\n";
  std::snprintf(
      line, sizeof line,
      "states      %llu ROBOT_STATE, %zu ticks re-solved (foreign %llu, invalid %llu, stale %llu, "
      "repeated %llu, without a logged command %llu, resets %llu)\n",
      static_cast<unsigned long long>(c.robot_states), r.ticks.size(),
      static_cast<unsigned long long>(c.foreign), static_cast<unsigned long long>(c.invalid),
      static_cast<unsigned long long>(c.stale), static_cast<unsigned long long>(c.repeated),
      static_cast<unsigned long long>(c.unanswered), static_cast<unsigned long long>(c.resets));
  out << line;
  if (c.unanswered > 0 && !r.answered_only) {
    out << "            (the log's coordinator did not answer every tick, e.g. a realtime run "
           "skips states that\n            arrive while it is busy: --answered-only re-solves "
           "only the ticks the run solved)\n";
  }
  out << "log's MPC   subsystems " << (r.log_subsystems.empty() ? "?" : join(r.log_subsystems))
      << "\n";
  out << "replay      scenario " << r.scenario << ", solvers " << join(r.solvers) << ", horizon "
      << r.horizon << " stages; solvers run one after another in this process\n";
}

/// Solve and tick times per configuration, and the first tick.
void print_timing(std::ostream& out, const ResolveReport& r) {
  char line[512];
  out << "\nper tick (the first tick, a cold start, left out; critical = per ADMM iteration the "
         "slowest solver)\n";
  std::snprintf(line, sizeof line, "  %-40s %21s %21s %21s %14s %8s\n", "configuration",
                "solve sum ms", "solve critical ms", "tick ms", "ADMM it/tick", "Ipopt it");
  out << line;
  std::snprintf(line, sizeof line, "  %-40s %10s %10s %10s %10s %10s %10s %7s %6s %8s\n", "",
                "median", "p90", "median", "p90", "median", "p90", "mean", "max", "mean");
  out << line;
  for (const ConfigFigures* f : {&r.log, &r.replay}) {
    std::snprintf(line, sizeof line,
                  "  %-40s %10.3f %10.3f %10.3f %10.3f %10.3f %10.3f %7.2f %6.0f %8.2f\n",
                  f->label.c_str(), 1e3 * f->solve_sum.median, 1e3 * f->solve_sum.p90,
                  1e3 * f->solve_critical.median, 1e3 * f->solve_critical.p90,
                  1e3 * f->tick_time.median, 1e3 * f->tick_time.p90, f->admm_iterations.mean,
                  f->admm_iterations.max, f->ipopt_iterations.mean);
    out << line;
  }
  out << "  (log tick: MPC_TIMING tick_time, with the messaging; replay tick: in-process wall "
         "time)\n";
  std::snprintf(line, sizeof line,
                "first tick  log: solve %.1f ms, %d ADMM iteration(s); replay: solve %.1f ms, %d "
                "ADMM iteration(s)\n",
                1e3 * r.log.first_tick_solve_sum, r.log.first_tick_admm_iterations,
                1e3 * r.replay.first_tick_solve_sum, r.replay.first_tick_admm_iterations);
  out << "\n" << line;
}

/// The torques against the log's JOINT_COMMAND.
void print_torques(std::ostream& out, const ResolveReport& r) {
  char line[512];
  if (r.ticks_with_command > 0) {
    const std::string at =
        r.tau_max_abs_diff == 0 ? "" : " (tick " + std::to_string(r.tau_max_tick) + ")";
    std::snprintf(line, sizeof line,
                  "torques     first-stage tau against the log's JOINT_COMMAND tau_ff, %llu ticks: "
                  "max |diff| %.3e N m%s, RMS %.3e N m\n",
                  static_cast<unsigned long long>(r.ticks_with_command), r.tau_max_abs_diff,
                  at.c_str(), r.tau_rms_diff);
  } else {
    std::snprintf(line, sizeof line, "torques     the log has no JOINT_COMMAND for these ticks\n");
  }
  out << line;
}

/// Bit-identity of the iterates and answers with the logged ones.
void print_identity(std::ostream& out, const ResolveReport& r) {
  char line[512];
  if (r.iterates_compared + r.answers_compared > 0) {
    std::snprintf(line, sizeof line,
                  "messages    bit-identical to the log's: iterates %llu of %llu, answers %llu of "
                  "%llu",
                  static_cast<unsigned long long>(r.iterates_identical),
                  static_cast<unsigned long long>(r.iterates_compared),
                  static_cast<unsigned long long>(r.answers_identical),
                  static_cast<unsigned long long>(r.answers_compared));
    out << line;
    if (r.first_iterate_difference >= 0)
      out << "; first iterate difference at tick " << r.first_iterate_difference;
    if (r.first_answer_difference >= 0)
      out << "; first answer difference at tick " << r.first_answer_difference;
    out << "\n";
  } else {
    out << "messages    not compared (the log has no iterates or answers of the replay's "
           "subsystems)\n";
  }
}

/// Fallbacks, repeated calls, unusable answers.
void print_notes(std::ostream& out, const ResolveReport& r) {
  char line[512];
  std::snprintf(line, sizeof line,
                "notes       log: %llu tick(s) with a solver fallback, %llu repeated solver "
                "call(s) (answers to re-sent iterates; %llu repeated in the replay); replay: %llu "
                "tick(s) with an unusable answer\n",
                static_cast<unsigned long long>(r.log_fallback_ticks),
                static_cast<unsigned long long>(r.log_repeated_calls),
                static_cast<unsigned long long>(r.repeated_calls),
                static_cast<unsigned long long>(r.unusable_ticks));
  out << line;
}

}  // namespace

void print_report(std::ostream& out, const ResolveReport& r) {
  print_selection(out, r);
  print_timing(out, r);
  print_torques(out, r);
  print_identity(out, r);
  print_notes(out, r);
}

void print_progress(std::size_t n, const ResolvedTick& t) {
  if ((n + 1) % 100 != 0) return;
  std::fprintf(
      stderr,
      "concord_resolve: %zu ticks (tick %lld, t %.2f s): solve %.2f ms, %d ADMM it, torque "
      "diff %.2e N m\n",
      n + 1, static_cast<long long>(t.replay.tick), t.replay.sim_time, 1e3 * t.replay.solve_sum,
      t.replay.admm_iterations, t.tau_max_abs_diff);
}

bool within_tolerance(std::ostream& out, const ResolveReport& report, double tolerance) {
  const bool all = report.ticks_with_command == report.ticks.size();
  const bool ok = all && report.tau_max_abs_diff <= tolerance;
  out << "tolerance   " << (ok ? "met" : "EXCEEDED") << ": max |diff| " << report.tau_max_abs_diff
      << " N m against " << tolerance << " N m"
      << (all ? "" : " (some ticks have no logged command)") << "\n";
  return ok;
}

void write_csv(std::ostream& out, const ResolveReport& r) {
  out << "tick,sim_time_s,reset,admm_iterations,ipopt_iterations,stop_reason,primal_residual,"
         "solve_sum_s,solve_critical_s,tick_time_s,usable,log_admm_iterations,log_stop_reason,"
         "log_ipopt_iterations,log_solve_sum_s,log_solve_critical_s,log_tick_time_s,has_command,"
         "tau_max_abs_diff_Nm,tau_rms_diff_Nm,iterates_identical,iterates_compared,"
         "answers_identical,answers_compared,log_repeated_calls,repeated_calls\n";
  char line[1024];
  for (const ResolvedTick& t : r.ticks) {
    const Resolver::Tick& p = t.replay;
    std::snprintf(line, sizeof line,
                  "%lld,%.6f,%d,%d,%d,%s,%.9g,%.9g,%.9g,%.9g,%d,%d,%s,%d,%.9g,%.9g,%.9g,%d,%.9g,%."
                  "9g,%d,%d,%d,%d,%d,%d\n",
                  static_cast<long long>(p.tick), p.sim_time, t.reset_before ? 1 : 0,
                  p.admm_iterations, p.ipopt_iterations, stop_name(p.stop_reason),
                  p.primal_residual, p.solve_sum, p.solve_critical, p.tick_time, p.usable ? 1 : 0,
                  t.log_admm_iterations, t.has_status ? stop_name(t.log_stop_reason) : "",
                  t.log_ipopt_iterations, t.log_solve_sum, t.log_solve_critical, t.log_tick_time,
                  t.has_command ? 1 : 0, t.tau_max_abs_diff, t.tau_rms_diff, t.iterates_identical,
                  t.iterates_compared, t.answers_identical, t.answers_compared,
                  t.log_repeated_calls, t.repeated_calls);
    out << line;
  }
}

int run_resolve(const ResolveCommand& c, std::ostream& out, std::ostream& err) {
  try {
    const config::Scenario sc = config::load_scenario(paths::scenario_file(c.scenario));
    LoadOptions load{true, true, c.run_id};
    const RunLog log = load_run(c.log_path, load);
    ResolveOptions options = c.options;
    if (!c.quiet) options.progress = print_progress;
    const ResolveReport report = resolve_log(log, sc, options);
    print_report(out, report);
    if (!c.csv_path.empty()) {
      std::ofstream csv(c.csv_path);
      if (csv) write_csv(csv, report);
      if (!csv) throw std::runtime_error("cannot write " + c.csv_path);
      out << "csv         " << c.csv_path << " (" << report.ticks.size() << " ticks)\n";
    }
    return c.tolerance >= 0 && !within_tolerance(out, report, c.tolerance) ? 3 : 0;
  } catch (const std::exception& e) {
    err << "concord_resolve: " << e.what() << "\n";
    return dynamic_cast<const std::invalid_argument*>(&e) ? 2 : 1;  // no such scenario: usage
  }
}

}  // namespace concord::analysis

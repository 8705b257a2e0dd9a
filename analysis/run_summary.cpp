#include "analysis/run_summary.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "analysis/text.hpp"
#include "common/control/fall.hpp"
#include "concord/lcm/channels.hpp"
#include "concord/lcm/validate.hpp"

namespace concord::analysis {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
constexpr double kFinalWindow = 0.5;  // s of sim time for final_joint_speed

const char* const kStopNames[5] = {"converged", "iteration_cap", "time_budget", "solver_timeout",
                                   "solver_failed"};

using text::fmt;
using text::ms;

double yaw_of(const concord::robot_state_t& s) {
  const double w = s.base_quaternion[0], x = s.base_quaternion[1], y = s.base_quaternion[2],
               z = s.base_quaternion[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

/// The base's linear velocity in the world frame (the state's is in the base frame).
Eigen::Vector3d world_velocity(const concord::robot_state_t& s) {
  const Eigen::Quaterniond r(s.base_quaternion[0], s.base_quaternion[1], s.base_quaternion[2],
                             s.base_quaternion[3]);
  return r.normalized() * Eigen::Vector3d(s.base_linear_velocity[0], s.base_linear_velocity[1],
                                          s.base_linear_velocity[2]);
}

/// JSON writer of one flat object, one key per line.
class JsonObject {
 public:
  explicit JsonObject(std::ostream& out) : out_(out) { out_ << "{"; }
  ~JsonObject() { out_ << "\n}\n"; }
  JsonObject(const JsonObject&) = delete;
  JsonObject& operator=(const JsonObject&) = delete;

  void number(const std::string& key, double value) {
    if (!std::isfinite(value)) {
      raw(key, "null");
      return;
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", value);
    raw(key, buf);
  }
  void integer(const std::string& key, std::int64_t value) { raw(key, std::to_string(value)); }
  void boolean(const std::string& key, bool value) { raw(key, value ? "true" : "false"); }
  void string(const std::string& key, const std::string& value) { raw(key, quote(value)); }

 private:
  static std::string quote(const std::string& s) {
    std::string q = "\"";
    for (const char c : s) {
      switch (c) {
        case '"':
          q += "\\\"";
          break;
        case '\\':
          q += "\\\\";
          break;
        case '\n':
          q += "\\n";
          break;
        case '\t':
          q += "\\t";
          break;
        default:
          // Control characters, and bytes beyond ASCII (channel names of a corrupt log need not
          // be UTF-8) as \u00XX, so that the output is always valid JSON.
          if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
            q += buf;
          } else {
            q += c;
          }
      }
    }
    return q + "\"";
  }
  void raw(const std::string& key, const std::string& value) {
    out_ << (first_ ? "\n  " : ",\n  ") << quote(key) << ": " << value;
    first_ = false;
  }

  std::ostream& out_;
  bool first_ = true;
};

void stats_json(JsonObject& json, const std::string& prefix, const Stats& s, const char* unit) {
  json.integer(prefix + "_count", static_cast<std::int64_t>(s.count));
  json.number(prefix + "_mean" + unit, s.mean);
  json.number(prefix + "_median" + unit, s.median);
  json.number(prefix + "_p90" + unit, s.p90);
  json.number(prefix + "_max" + unit, s.max);
}

}  // namespace

std::vector<HorizonDisagreement> horizon_disagreement(const RunLog& run) {
  std::vector<HorizonDisagreement> out;
  if (run.solves.size() < 2) return out;
  // The last ADMM iteration of each tick: from its (last) ADMM_STATUS, else the highest answered.
  std::map<std::int64_t, std::int32_t> last_iteration;
  for (const auto& logged : run.admm_status) {
    if (logged.msg.iteration >= 1) last_iteration[logged.msg.tick] = logged.msg.iteration - 1;
  }
  std::map<std::int64_t, std::int32_t> highest;
  for (const auto& [subsystem, records] : run.solves) {
    for (const auto& r : records) {
      auto it = highest.find(r.tick);
      if (it == highest.end() || r.iteration > it->second) highest[r.tick] = r.iteration;
    }
  }
  // Per tick, per subsystem: the last logged answer to the tick's last iteration.
  std::map<std::int64_t, std::map<std::string, const SolveRecord*>> answers;
  for (const auto& [tick, top] : highest) {
    const auto it = last_iteration.find(tick);
    out.push_back({tick, it != last_iteration.end() ? it->second : top, 0, 0.0});
    answers[tick];
  }
  std::map<std::int64_t, std::size_t> row;
  for (std::size_t i = 0; i < out.size(); ++i) row[out[i].tick] = i;
  for (const auto& [subsystem, records] : run.solves) {
    for (const auto& r : records) {
      if (r.iteration == out[row[r.tick]].iteration) answers[r.tick][subsystem] = &r;
    }
  }
  for (auto& d : out) {
    std::vector<const SolveRecord*> good;
    for (const auto& [subsystem, r] : answers[d.tick]) {
      if (r->usable && std::isfinite(r->end_position[0]) && std::isfinite(r->end_position[1]) &&
          std::isfinite(r->end_position[2])) {
        good.push_back(r);
      }
    }
    d.answers = static_cast<int>(good.size());
    if (good.size() < 2) {
      d.value = std::nan("");
      continue;
    }
    double worst = 0;
    for (std::size_t i = 0; i < good.size(); ++i) {
      for (std::size_t j = i + 1; j < good.size(); ++j) {
        const double* a = good[i]->end_position;
        const double* b = good[j]->end_position;
        worst = std::max(worst,
                         std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                   (a[2] - b[2]) * (a[2] - b[2])));
      }
    }
    d.value = worst;
  }
  return out;
}

namespace {

/// Robot states and commands: ticks, the valid states (returned, in log order) and their ticks.
std::vector<const concord::robot_state_t*> summarize_ticks(const RunLog& run, RunSummary& s,
                                                           std::set<std::int64_t>& state_ticks) {
  std::vector<const concord::robot_state_t*> states;
  states.reserve(run.robot_states.size());
  for (const auto& logged : run.robot_states) {
    if (lcmutil::find_error(logged.msg, -1)) {
      ++s.invalid_robot_states;
    } else {
      states.push_back(&logged.msg);
    }
  }
  s.robot_states = run.robot_states.size();
  for (const auto* st : states) state_ticks.insert(st->tick);
  s.ticks = state_ticks.size();

  std::set<std::int64_t> command_ticks;
  for (const auto& logged : run.joint_commands) {
    command_ticks.insert(logged.msg.tick);
    if (logged.msg.mode == concord::joint_command_t::MODE_DAMPING) ++s.damping_commands;
  }
  s.joint_commands = run.joint_commands.size();
  for (const std::int64_t t : state_ticks) s.ticks_missed += command_ticks.count(t) == 0 ? 1 : 0;
  std::set<std::int64_t> controlled;  // ticks before the safe stop
  for (const auto* st : states) {
    if (st->mode == concord::robot_state_t::MODE_SAFE_STOP) break;
    controlled.insert(st->tick);
  }
  std::size_t answered = 0;
  for (const std::int64_t t : controlled) answered += command_ticks.count(t);
  s.commanded_fraction =
      controlled.empty() ? 1.0
                         : static_cast<double>(answered) / static_cast<double>(controlled.size());
  return states;
}

/// Walking: first -> last valid robot state (states not empty).
void summarize_walking(const std::vector<const concord::robot_state_t*>& states, RunSummary& s) {
  const auto& first = *states.front();
  const auto& last = *states.back();
  s.sim_time_start = first.sim_time;
  s.sim_time_end = last.sim_time;
  const double span = last.sim_time - first.sim_time;
  if (states.size() >= 2 && span > 0) {
    s.control_rate = static_cast<double>(states.size() - 1) / span;
  }
  s.displacement_x = last.base_position[0] - first.base_position[0];
  s.displacement_y = last.base_position[1] - first.base_position[1];
  s.distance = std::hypot(s.displacement_x, s.displacement_y);
  const double yaw = yaw_of(first);
  s.forward_distance = s.displacement_x * std::cos(yaw) + s.displacement_y * std::sin(yaw);
  if (span > 0) s.mean_forward_speed = s.forward_distance / span;
}

/// Gaps in a publisher's sequence numbers, in log order (a restart, seq going back, is no gap).
template <class Msg>
std::uint64_t seq_gaps(const std::vector<Logged<Msg>>& logged) {
  std::uint64_t lost = 0;
  for (std::size_t i = 1; i < logged.size(); ++i) {
    const std::int64_t gap = logged[i].msg.seq - logged[i - 1].msg.seq - 1;
    if (gap > 0 && gap < 1000) lost += static_cast<std::uint64_t>(gap);
  }
  return lost;
}

void summarize_logger_losses(const RunLog& run, RunSummary& s) {
  const std::pair<const char*, std::uint64_t> counts[] = {
      {channels::ROBOT_STATE, seq_gaps(run.robot_states)},
      {channels::JOINT_COMMAND, seq_gaps(run.joint_commands)},
      {channels::ADMM_STATUS, seq_gaps(run.admm_status)},
      {channels::MPC_TIMING, seq_gaps(run.mpc_timing)}};
  for (const auto& [channel, n] : counts) {
    if (n > 0) s.logger_lost.emplace_back(channel, n);
  }
}

/// The safe stop and the last state (states not empty).
void summarize_end(const RunLog& run, const std::vector<const concord::robot_state_t*>& states,
                   RunSummary& s) {
  for (const auto* st : states) {
    if (st->mode == concord::robot_state_t::MODE_SAFE_STOP) {
      s.safe_stop = true;
      s.safe_stop_time = st->sim_time;
      break;
    }
  }
  const auto& last = *states.back();
  double roll = 0, pitch = 0;
  const double* q = last.base_quaternion;
  control::roll_pitch(q[0], q[1], q[2], q[3], roll, pitch);
  s.final_height = last.base_position[2];
  s.final_roll = roll * kDeg;
  s.final_pitch = pitch * kDeg;
  for (const auto& g : last.floor_contacts)
    s.final_floor_contacts += (s.final_floor_contacts.empty() ? "" : " ") + g;
  const control::FallRule rule;
  s.at_rest = last.mode == concord::robot_state_t::MODE_SAFE_STOP &&
              last.floor_contact == concord::robot_state_t::FLOOR_TRUNK &&
              std::abs(s.final_roll) <= rule.rest_tilt && std::abs(s.final_pitch) <= rule.rest_tilt;
  static const char* const kKinds[] = {"?",       "silent",        "back", "fallback", "safe stop",
                                       "dropped", "floor contact", "fall", "late"};
  for (const auto& logged : run.health) {
    const concord::health_t& h = logged.msg;
    const int kind = h.kind >= 1 && h.kind <= concord::health_t::KIND_LATE ? h.kind : 0;
    ++s.health_counts[static_cast<std::size_t>(kind)];
    char line[400];
    std::snprintf(line, sizeof line, "t %.3f s  %-11s %-13s %s%s%s", h.sim_time, h.source.c_str(),
                  kKinds[kind], h.subject.c_str(), h.subject.empty() ? "" : ": ", h.detail.c_str());
    s.health_lines.push_back(line);
  }
}

/// Falls (concord::control::fallen), trunk height and tilt, final joint speed (states not empty).
void summarize_falls(const std::vector<const concord::robot_state_t*>& states,
                     const control::FallRule& fall, RunSummary& s) {
  const auto& last = *states.back();
  s.min_height = states.front()->base_position[2];
  bool fallen = false;
  double speed_sum = 0;
  std::size_t speed_count = 0;
  for (const auto* st : states) {
    double roll = 0, pitch = 0;
    const double* q = st->base_quaternion;
    control::roll_pitch(q[0], q[1], q[2], q[3], roll, pitch);
    s.min_height = std::min(s.min_height, st->base_position[2]);
    s.max_abs_roll = std::max(s.max_abs_roll, std::abs(roll) * kDeg);
    s.max_abs_pitch = std::max(s.max_abs_pitch, std::abs(pitch) * kDeg);
    const bool now = control::fallen(
        st->base_position[2], st->base_quaternion, static_cast<control::PlantMode>(st->mode),
        static_cast<control::FloorContact>(st->floor_contact), fall);  // validated
    if (now && !fallen) {
      ++s.falls;
      if (s.first_fall_time < 0) s.first_fall_time = st->sim_time;
    }
    fallen = now;
    if (st->sim_time >= last.sim_time - kFinalWindow) {
      for (const double v : st->v) {
        speed_sum += std::abs(v);
        ++speed_count;
      }
    }
  }
  if (speed_count > 0) s.final_joint_speed = speed_sum / static_cast<double>(speed_count);
}

/// Command tracking: the heading-frame velocities of the robot states against the last command
/// the coordinator followed, from kTrackingDelay s after it to the end.
void summarize_tracking(const RunLog& run, const std::vector<const concord::robot_state_t*>& states,
                        RunSummary& s) {
  if (run.active_commands.empty()) return;
  const concord::motion_command_t& c = run.active_commands.back().msg;
  s.has_command = true;
  s.command_time = c.sim_time;
  s.command_stop = c.stop;
  s.command_forward = c.stop ? 0 : c.forward;
  s.command_lateral = c.stop ? 0 : c.lateral;
  s.command_yaw_rate = c.stop ? 0 : c.yaw_rate;
  double e_f = 0, e_l = 0, e_y = 0, m_f = 0, m_l = 0, m_y = 0, t0 = -1, t1 = 0;
  int n = 0;
  for (const auto* st : states) {
    if (st->sim_time < s.command_time + kTrackingDelay) continue;
    const Eigen::Quaterniond r(st->base_quaternion[0], st->base_quaternion[1],
                               st->base_quaternion[2], st->base_quaternion[3]);
    const Eigen::Vector3d v_world = world_velocity(*st);
    const double yaw = yaw_of(*st);
    const double forward = std::cos(yaw) * v_world.x() + std::sin(yaw) * v_world.y();
    const double lateral = -std::sin(yaw) * v_world.x() + std::cos(yaw) * v_world.y();
    const double yaw_rate = (r.normalized() * Eigen::Vector3d(st->base_angular_velocity[0],
                                                              st->base_angular_velocity[1],
                                                              st->base_angular_velocity[2]))
                                .z();
    e_f += (forward - s.command_forward) * (forward - s.command_forward);
    e_l += (lateral - s.command_lateral) * (lateral - s.command_lateral);
    e_y += (yaw_rate - s.command_yaw_rate) * (yaw_rate - s.command_yaw_rate);
    m_f += forward;
    m_l += lateral;
    m_y += yaw_rate;
    if (t0 < 0) t0 = st->sim_time;
    t1 = st->sim_time;
    ++n;
  }
  if (n < 2) return;
  s.tracking_window = t1 - t0;
  s.forward_rms_error = std::sqrt(e_f / n);
  s.lateral_rms_error = std::sqrt(e_l / n);
  s.yaw_rate_rms_error = std::sqrt(e_y / n);
  s.mean_forward = m_f / n;
  s.mean_lateral = m_l / n;
  s.mean_yaw_rate = m_y / n;
}

/// Pose holds: every command in force for at least kHoldMinimum s that sets a trunk height, roll or
/// pitch, against the trunk over the last kHoldScore s it was in force.
void summarize_holds(const RunLog& run, const std::vector<const concord::robot_state_t*>& states,
                     RunSummary& s) {
  const auto& cmds = run.active_commands;
  const double end = states.back()->sim_time;
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    const concord::motion_command_t& c = cmds[i].msg;
    RunSummary::Hold h;
    h.from = c.sim_time;
    h.to = i + 1 < cmds.size() ? cmds[i + 1].msg.sim_time : end;
    h.height = c.trunk_height;
    h.roll = c.roll;
    h.pitch = c.pitch;
    if (h.to - h.from < kHoldMinimum || (h.height == 0 && h.roll == 0 && h.pitch == 0)) continue;
    for (const auto* st : states) {
      if (st->sim_time < h.to - kHoldScore || st->sim_time >= h.to) continue;
      double roll = 0, pitch = 0;
      const double* q = st->base_quaternion;
      control::roll_pitch(q[0], q[1], q[2], q[3], roll, pitch);
      if (h.height > 0)
        h.max_height_error =
            std::max(h.max_height_error, std::abs(st->base_position[2] - h.height));
      h.max_angle_error =
          std::max({h.max_angle_error, std::abs(roll - h.roll), std::abs(pitch - h.pitch)});
    }
    s.holds.push_back(h);
  }
}

/// Pushes: each SIM_CONTROL push, its lateral drift and recovery time (RunSummary::Push).
void summarize_pushes(const RunLog& run, const std::vector<const concord::robot_state_t*>& states,
                      RunSummary& s) {
  std::vector<const concord::sim_control_t*> pushes;
  for (const auto& logged : run.sim_control) {
    if (logged.msg.action == concord::sim_control_t::ACTION_PUSH) pushes.push_back(&logged.msg);
  }
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    const concord::sim_control_t& m = *pushes[i];
    const std::int64_t until = i + 1 < pushes.size() ? pushes[i + 1]->utime : INT64_MAX;
    std::vector<const concord::robot_state_t*> span;  // from the push to the next one
    for (const auto* st : states) {
      if (st->utime >= m.utime && st->utime < until) span.push_back(st);
    }
    if (span.empty()) continue;
    RunSummary::Push p;
    p.time = span.front()->sim_time;
    for (int d = 0; d < 3; ++d) p.force[d] = m.force[d];
    p.duration = m.duration;
    std::vector<std::pair<double, double>> velocity;  // (sim time, lateral velocity)
    double drift = 0;  // m, the lateral velocity integrated (trapezoid) since the push
    for (const auto* st : span) {
      // The robot's own lateral velocity (its heading now): a push that also turned the robot
      // leaves it trotting forward along a new heading, which is not a lateral drift.
      const double heading = yaw_of(*st);
      const double v =
          world_velocity(*st).dot(Eigen::Vector3d(-std::sin(heading), std::cos(heading), 0));
      if (!velocity.empty())
        drift += 0.5 * (v + velocity.back().second) * (st->sim_time - velocity.back().first);
      p.max_lateral_drift = std::max(p.max_lateral_drift, std::abs(drift));
      velocity.emplace_back(st->sim_time, v);
    }
    // The trailing one-cycle mean at each state from the push's end; recovered from the last
    // state after which every mean is within the bound.
    const double end = p.time + p.duration;
    double recovered = std::nan("");
    std::size_t from = 0;
    double sum = 0;
    for (std::size_t j = 0; j < velocity.size(); ++j) {
      sum += velocity[j].second;
      while (velocity[j].first - velocity[from].first > kPushCycle) sum -= velocity[from++].second;
      if (velocity[j].first < end + kPushCycle) continue;  // a full cycle after the push's end
      const bool settled = std::abs(sum / static_cast<double>(j - from + 1)) <= kPushSettled;
      if (!settled) {
        recovered = std::nan("");
      } else if (std::isnan(recovered)) {
        recovered = velocity[j].first;
      }
    }
    p.recovery_time = recovered - end;
    s.pushes.push_back(p);
  }
}

/// Timing: tick time (MPC_TIMING) and every solver's answers.
void summarize_timing(const RunLog& run, RunSummary& s) {
  std::vector<double> tick_times;
  tick_times.reserve(run.mpc_timing.size());
  for (const auto& logged : run.mpc_timing) tick_times.push_back(logged.msg.tick_time);
  s.tick_time = stats_of(std::move(tick_times));
  for (const auto& [subsystem, records] : run.solves) {
    SolverSummary solver;
    solver.subsystem = subsystem;
    std::vector<double> times, iterations;
    for (const auto& r : records) {
      times.push_back(r.solve_time);
      iterations.push_back(r.ipopt_iterations);
      if (!r.usable) ++solver.unusable;
    }
    solver.solve_time = stats_of(std::move(times));
    solver.ipopt_iterations = stats_of(std::move(iterations));
    s.solvers.push_back(std::move(solver));
  }
}

/// ADMM: ADMM_STATUS against the robot states' ticks.
void summarize_admm(const RunLog& run, const std::set<std::int64_t>& state_ticks, RunSummary& s) {
  s.admm_status = run.admm_status.size();
  std::map<std::int64_t, int> status_per_tick;
  std::vector<double> iterations;
  for (const auto& logged : run.admm_status) {
    const auto& m = logged.msg;
    ++status_per_tick[m.tick];
    iterations.push_back(m.iteration);
    if (m.stop_reason >= 0 && m.stop_reason < 5) {
      ++s.stop_reasons[m.stop_reason];
    } else {
      ++s.stop_other;
    }
    if (m.missing_answers > 0) s.missing_answers += static_cast<std::uint64_t>(m.missing_answers);
    s.dropped_messages = std::max(s.dropped_messages, m.dropped_messages);
  }
  s.admm_iterations = stats_of(std::move(iterations));
  s.fallbacks = s.stop_reasons[concord::admm_status_t::STOP_SOLVER_TIMEOUT] +
                s.stop_reasons[concord::admm_status_t::STOP_SOLVER_FAILED];
  for (const std::int64_t t : state_ticks) {
    s.ticks_without_status += status_per_tick.count(t) == 0 ? 1 : 0;
  }
  for (const auto& [tick, n] : status_per_tick) s.ticks_with_several_status += n > 1 ? 1 : 0;
}

/// Consensus: the first tick (the cold start) left out.
void summarize_consensus(const RunLog& run, RunSummary& s) {
  s.subsystems = run.solves.size();
  const std::vector<HorizonDisagreement> horizon = horizon_disagreement(run);
  std::vector<double> values;
  for (std::size_t i = 1; i < horizon.size(); ++i) {
    if (std::isfinite(horizon[i].value)) {
      values.push_back(horizon[i].value);
    } else {
      ++s.horizon_ticks_incomplete;
    }
  }
  s.horizon_disagreement = stats_of(std::move(values));
}

}  // namespace

RunSummary summarize(const RunLog& run, const control::FallRule& fall) {
  RunSummary s;
  s.path = run.index.path;
  s.run_id = run.run_id;
  s.duration = run.index.duration();
  s.events = run.index.events;
  s.undecodable = run.index.undecodable;
  s.unread_bytes = run.index.unread_bytes;
  for (const auto& entry : run.index.channels) s.channels.emplace_back(entry);
  std::set<std::int64_t> state_ticks;
  const std::vector<const concord::robot_state_t*> states = summarize_ticks(run, s, state_ticks);
  if (!states.empty()) {
    summarize_walking(states, s);
    summarize_falls(states, fall, s);
    summarize_end(run, states, s);
    summarize_tracking(run, states, s);
    summarize_holds(run, states, s);
    summarize_pushes(run, states, s);
  }
  summarize_logger_losses(run, s);
  s.log_dropped = run.dropped;
  s.log_foreign = run.foreign;
  summarize_timing(run, s);
  summarize_admm(run, state_ticks, s);
  summarize_consensus(run, s);
  return s;
}

void print_text(std::ostream& out, const RunSummary& s) {
  std::ostringstream o;
  o << "log         " << s.path << "\n";
  o << "run id      " << s.run_id.id << " (" << s.run_id.source << ")\n";
  o << "duration    " << fmt("%.2f", s.duration) << " s logged; sim time "
    << fmt("%.3f", s.sim_time_start) << " .. " << fmt("%.3f", s.sim_time_end) << " s, control rate "
    << fmt("%.1f", s.control_rate) << " Hz\n";
  o << "messages    " << s.events << " events, " << s.undecodable << " undecodable";
  if (s.unread_bytes > 0 && s.events == 0) {
    o << "; no event in its " << s.unread_bytes << " bytes: not an lcm-logger log?";
  } else if (s.unread_bytes > 0) {
    o << "; the log stops " << s.unread_bytes
      << " bytes before its end (logger killed mid-write, or corrupt)";
  }
  o << "\n";
  for (const auto& [channel, c] : s.channels) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-30s %8llu  %8.1f Hz", channel.c_str(),
                  static_cast<unsigned long long>(c.events), c.rate());
    o << line;
    if (c.undecodable > 0) o << "  (" << c.undecodable << " undecodable: " << c.last_error << ")";
    if (c.info.kind == MessageKind::kOther) o << "  (not a concord channel)";
    o << "\n";
  }
  o << "ticks       " << s.ticks << " (robot states " << s.robot_states;
  if (s.invalid_robot_states > 0) o << ", " << s.invalid_robot_states << " invalid";
  o << "), commands " << s.joint_commands;
  if (s.damping_commands > 0) o << " (" << s.damping_commands << " damping)";
  o << ", missed " << s.ticks_missed << " (ticks without a command)";
  if (s.commanded_fraction < 1) {
    o << "; " << fmt("%.1f", 100 * s.commanded_fraction) << " % of the ticks"
      << (s.safe_stop ? " before the safe stop" : "") << " commanded";
  }
  o << "\n";
  o << "walked      " << fmt("%.2f", s.distance) << " m (dx " << fmt("%.2f", s.displacement_x)
    << ", dy " << fmt("%.2f", s.displacement_y) << "), forward " << fmt("%.2f", s.forward_distance)
    << " m, mean forward speed " << fmt("%.3f", s.mean_forward_speed) << " m/s\n";
  o << "falls       " << s.falls;
  if (s.falls > 0) o << " (first at t = " << fmt("%.3f", s.first_fall_time) << " s)";
  o << "; lowest trunk " << fmt("%.3f", s.min_height) << " m, max |roll| "
    << fmt("%.1f", s.max_abs_roll) << " deg, max |pitch| " << fmt("%.1f", s.max_abs_pitch)
    << " deg\n";
  if (s.safe_stop) {
    o << "safe stop   from t = " << fmt("%.3f", s.safe_stop_time) << " s; at the end trunk "
      << fmt("%.3f", s.final_height) << " m, roll " << fmt("%.1f", s.final_roll) << " deg, pitch "
      << fmt("%.1f", s.final_pitch) << " deg, on the floor: "
      << (s.final_floor_contacts.empty() ? "the feet only" : s.final_floor_contacts)
      << (s.at_rest ? " (at rest on its belly)" : " (not at rest)") << "\n";
  }
  if (!s.log_dropped.empty() || !s.log_foreign.empty()) {
    std::uint64_t n = 0, foreign = 0;
    std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> streams;  // all, foreign
    for (const auto& [stream, count] : s.log_dropped) streams[stream].first += count;
    for (const auto& [stream, count] : s.log_foreign) {
      streams[stream].first += count;
      streams[stream].second += count;
      foreign += count;
    }
    for (const auto& entry : streams) n += entry.second.first;
    o << "left out    " << n << " logged messages the receivers drop (duplicate, replayed or forged"
      << " seq; " << foreign << " foreign: of another run than " << s.run_id.id << "):";
    for (const auto& [stream, count] : streams) {
      o << " " << stream << " " << count.first;
      if (count.second > 0) o << " (" << count.second << " foreign)";
    }
    o << "\n";
  }
  if (!s.logger_lost.empty()) {
    o << "logger lost";
    for (const auto& [channel, n] : s.logger_lost) o << " " << n << " " << channel;
    o << " (gaps in their sequence numbers: the log misses them, the run may not have)\n";
  }
  if (!s.health_lines.empty()) {
    const std::size_t shown = std::min<std::size_t>(s.health_lines.size(), 12);
    o << "health      " << s.health_lines.size() << " event(s)";
    if (shown < s.health_lines.size()) o << ", the first " << shown;
    o << ":\n";
    for (std::size_t i = 0; i < shown; ++i) o << "  " << s.health_lines[i] << "\n";
  }
  if (s.has_command) {
    o << "command     " << (s.command_stop ? "stop: " : "") << "forward "
      << fmt("%.2f", s.command_forward) << " m/s, lateral " << fmt("%.2f", s.command_lateral)
      << " m/s, yaw rate " << fmt("%.2f", s.command_yaw_rate)
      << " rad/s from t = " << fmt("%.2f", s.command_time)
      << " s (the last MOTION_COMMAND_ACTIVE)\n";
    o << "tracking    ";
    if (s.tracking_window <= 0) {
      o << "n/a (the log ends within " << fmt("%.0f", kTrackingDelay) << " s of the command)\n";
    } else {
      o << "RMS error forward " << fmt("%.3f", s.forward_rms_error) << " m/s, lateral "
        << fmt("%.3f", s.lateral_rms_error) << " m/s, yaw rate "
        << fmt("%.3f", s.yaw_rate_rms_error) << " rad/s; mean " << fmt("%.3f", s.mean_forward)
        << ", " << fmt("%.3f", s.mean_lateral) << ", " << fmt("%.3f", s.mean_yaw_rate) << " over "
        << fmt("%.2f", s.tracking_window)
        << " s from t = " << fmt("%.2f", s.command_time + kTrackingDelay) << " s\n";
    }
  }
  for (const auto& h : s.holds) {
    o << "hold        t " << fmt("%.2f", h.from) << " .. " << fmt("%.2f", h.to) << " s: height ";
    if (h.height > 0) {
      o << fmt("%.3f", h.height) << " m (max error " << fmt("%.1f", 100 * h.max_height_error)
        << " cm)";
    } else {
      o << "the config's";
    }
    o << ", roll " << fmt("%.1f", h.roll * kDeg) << ", pitch " << fmt("%.1f", h.pitch * kDeg)
      << " deg (max error " << fmt("%.1f", h.max_angle_error * kDeg) << " deg) over its last "
      << fmt("%.0f", kHoldScore) << " s\n";
  }
  for (const auto& p : s.pushes) {
    o << "push        t " << fmt("%.2f", p.time) << " s: (" << fmt("%.0f", p.force[0]) << ", "
      << fmt("%.0f", p.force[1]) << ", " << fmt("%.0f", p.force[2]) << ") N for "
      << fmt("%.2f", p.duration) << " s: largest lateral drift " << fmt("%.3f", p.max_lateral_drift)
      << " m, recovered ";
    if (std::isnan(p.recovery_time)) {
      o << "never (one-cycle mean lateral velocity beyond " << fmt("%.2f", kPushSettled)
        << " m/s to the end)\n";
    } else {
      o << fmt("%.2f", p.recovery_time) << " s after its end\n";
    }
  }
  o << "tick time   ";
  if (s.tick_time.count == 0) {
    o << "none logged (no MPC_TIMING)\n";
  } else {
    o << "median " << ms(s.tick_time.median) << ", p90 " << ms(s.tick_time.p90) << ", max "
      << ms(s.tick_time.max) << " (" << s.tick_time.count << " ticks)\n";
  }
  if (s.solvers.empty()) o << "solve time  none logged (no SUBSYSTEM_SOLUTION_*)\n";
  for (const auto& solver : s.solvers) {
    o << "solve time  " << solver.subsystem << ": median " << ms(solver.solve_time.median)
      << ", p90 " << ms(solver.solve_time.p90) << ", max " << ms(solver.solve_time.max) << " ("
      << solver.solve_time.count << " solves, " << solver.unusable << " unusable)\n";
  }
  o << "ADMM        " << s.admm_status << " status; iterations per tick mean "
    << fmt("%.2f", s.admm_iterations.mean) << ", max " << fmt("%.0f", s.admm_iterations.max)
    << "; fallbacks " << s.fallbacks << ", missing answers " << s.missing_answers << "\n";
  o << "            stop:";
  for (int i = 0; i < 5; ++i) o << " " << kStopNames[i] << " " << s.stop_reasons[i];
  if (s.stop_other > 0) o << " other " << s.stop_other;
  o << "; ticks without status " << s.ticks_without_status << "\n";
  o << "dropped     " << s.dropped_messages << " messages (coordinator's count)\n";
  o << "horizon     end-of-horizon base position disagreement ";
  if (s.subsystems < 2) {
    o << (s.subsystems == 1 ? "n/a (one subsystem)\n" : "n/a (no solver answer logged)\n");
  } else if (s.horizon_disagreement.count == 0) {
    o << "none (no tick after the first with 2 usable answers)\n";
  } else {
    o << "median " << fmt("%.2f", 1e3 * s.horizon_disagreement.median) << " mm, p90 "
      << fmt("%.2f", 1e3 * s.horizon_disagreement.p90) << " mm, max "
      << fmt("%.2f", 1e3 * s.horizon_disagreement.max) << " mm (" << s.horizon_disagreement.count
      << " ticks after the first";
    if (s.horizon_ticks_incomplete > 0) {
      o << "; " << s.horizon_ticks_incomplete << " with fewer than 2 usable answers";
    }
    o << ")\n";
  }
  out << o.str();
}

void print_json(std::ostream& out, const RunSummary& s) {
  JsonObject json(out);
  json.string("log", s.path);
  json.integer("run_id", s.run_id.id);
  json.string("run_id_source", s.run_id.source);
  json.number("duration_s", s.duration);
  json.integer("events", static_cast<std::int64_t>(s.events));
  json.integer("undecodable", static_cast<std::int64_t>(s.undecodable));
  json.integer("unread_bytes", static_cast<std::int64_t>(s.unread_bytes));
  std::string channel_list;
  for (const auto& [channel, c] : s.channels) {
    channel_list += (channel_list.empty() ? "" : ",") + channel;
    json.integer("count_" + channel, static_cast<std::int64_t>(c.events));
    json.number("rate_hz_" + channel, c.rate());
    json.integer("undecodable_" + channel, static_cast<std::int64_t>(c.undecodable));
  }
  json.string("channels", channel_list);
  json.integer("robot_states", static_cast<std::int64_t>(s.robot_states));
  json.integer("invalid_robot_states", static_cast<std::int64_t>(s.invalid_robot_states));
  json.integer("joint_commands", static_cast<std::int64_t>(s.joint_commands));
  json.integer("damping_commands", static_cast<std::int64_t>(s.damping_commands));
  json.integer("ticks", static_cast<std::int64_t>(s.ticks));
  json.integer("ticks_missed", static_cast<std::int64_t>(s.ticks_missed));
  json.number("commanded_fraction", s.commanded_fraction);
  json.number("sim_time_start_s", s.sim_time_start);
  json.number("sim_time_end_s", s.sim_time_end);
  json.number("control_rate_hz", s.control_rate);
  json.number("displacement_x_m", s.displacement_x);
  json.number("displacement_y_m", s.displacement_y);
  json.number("distance_m", s.distance);
  json.number("forward_distance_m", s.forward_distance);
  json.number("mean_forward_speed_mps", s.mean_forward_speed);
  json.integer("falls", static_cast<std::int64_t>(s.falls));
  json.boolean("fell", s.falls > 0);
  json.number("first_fall_time_s", s.first_fall_time);
  json.number("min_trunk_height_m", s.min_height);
  json.number("max_abs_roll_deg", s.max_abs_roll);
  json.number("max_abs_pitch_deg", s.max_abs_pitch);
  json.number("final_joint_speed_radps", s.final_joint_speed);
  std::uint64_t lost = 0;
  for (const auto& entry : s.logger_lost) lost += entry.second;
  json.integer("logger_lost", static_cast<std::int64_t>(lost));
  std::uint64_t left_out = 0;
  std::uint64_t foreign = 0;
  for (const auto& entry : s.log_dropped) left_out += entry.second;
  for (const auto& entry : s.log_foreign) foreign += entry.second;
  json.integer("log_left_out", static_cast<std::int64_t>(left_out + foreign));
  json.integer("log_foreign", static_cast<std::int64_t>(foreign));
  json.boolean("safe_stop", s.safe_stop);
  json.number("safe_stop_time_s", s.safe_stop_time);
  json.boolean("at_rest", s.at_rest);
  json.number("final_trunk_height_m", s.final_height);
  json.number("final_roll_deg", s.final_roll);
  json.number("final_pitch_deg", s.final_pitch);
  json.string("final_floor_contacts", s.final_floor_contacts);
  static const char* const kHealthKeys[] = {"other",         "silent",    "back",
                                            "fallback",      "safe_stop", "dropped",
                                            "floor_contact", "fall",      "late"};
  for (std::size_t k = 0; k < s.health_counts.size(); ++k)
    json.integer(std::string("health_") + kHealthKeys[k],
                 static_cast<std::int64_t>(s.health_counts[k]));
  stats_json(json, "tick_time", s.tick_time, "_s");
  std::string solver_list;
  for (const auto& solver : s.solvers) {
    solver_list += (solver_list.empty() ? "" : ",") + solver.subsystem;
    stats_json(json, "solve_time_" + solver.subsystem, solver.solve_time, "_s");
    json.number("ipopt_iterations_mean_" + solver.subsystem, solver.ipopt_iterations.mean);
    json.integer("unusable_" + solver.subsystem, static_cast<std::int64_t>(solver.unusable));
  }
  json.string("solvers", solver_list);
  json.integer("admm_status", static_cast<std::int64_t>(s.admm_status));
  json.number("admm_iterations_mean", s.admm_iterations.mean);
  json.number("admm_iterations_max", s.admm_iterations.max);
  for (int i = 0; i < 5; ++i) {
    json.integer(std::string("admm_stop_") + kStopNames[i],
                 static_cast<std::int64_t>(s.stop_reasons[i]));
  }
  json.integer("admm_stop_other", static_cast<std::int64_t>(s.stop_other));
  json.integer("admm_fallbacks", static_cast<std::int64_t>(s.fallbacks));
  json.integer("admm_missing_answers", static_cast<std::int64_t>(s.missing_answers));
  json.integer("ticks_without_admm_status", static_cast<std::int64_t>(s.ticks_without_status));
  json.integer("ticks_with_several_admm_status",
               static_cast<std::int64_t>(s.ticks_with_several_status));
  json.integer("dropped_messages", s.dropped_messages);
  json.integer("subsystems", static_cast<std::int64_t>(s.subsystems));
  if (s.subsystems < 2) {
    json.string("horizon_disagreement",
                s.subsystems == 1 ? "n/a (one subsystem)" : "n/a (no solver answer logged)");
  }
  const bool none = s.subsystems < 2 || s.horizon_disagreement.count == 0;
  const double nan = std::nan("");
  json.boolean("has_command", s.has_command);
  json.number("command_time_s", s.command_time);
  json.number("command_forward_mps", s.command_forward);
  json.number("command_lateral_mps", s.command_lateral);
  json.number("command_yaw_rate_radps", s.command_yaw_rate);
  json.number("tracking_window_s", s.tracking_window);
  json.number("forward_rms_error_mps", s.forward_rms_error);
  json.number("lateral_rms_error_mps", s.lateral_rms_error);
  json.number("yaw_rate_rms_error_radps", s.yaw_rate_rms_error);
  json.number("tracking_mean_forward_mps", s.mean_forward);
  json.number("tracking_mean_lateral_mps", s.mean_lateral);
  json.number("tracking_mean_yaw_rate_radps", s.mean_yaw_rate);
  {
    double height = 0, angle = 0;
    for (const auto& h : s.holds) {
      height = std::max(height, h.max_height_error);
      angle = std::max(angle, h.max_angle_error);
    }
    json.integer("holds", static_cast<std::int64_t>(s.holds.size()));
    json.number("hold_max_height_error_m", height);
    json.number("hold_max_angle_error_deg", angle * kDeg);
  }
  {
    double drift = 0, recovery = 0;  // the worst push; recovery NaN if any never recovered
    for (const auto& p : s.pushes) {
      drift = std::max(drift, p.max_lateral_drift);
      recovery = std::isnan(p.recovery_time) ? nan : std::max(recovery, p.recovery_time);
      if (std::isnan(recovery)) break;
    }
    json.integer("pushes", static_cast<std::int64_t>(s.pushes.size()));
    json.number("push_max_lateral_drift_m", drift);
    json.number("push_recovery_time_s", recovery);
  }
  json.integer("horizon_disagreement_count",
               static_cast<std::int64_t>(s.horizon_disagreement.count));
  json.number("horizon_disagreement_median_m", none ? nan : s.horizon_disagreement.median);
  json.number("horizon_disagreement_p90_m", none ? nan : s.horizon_disagreement.p90);
  json.number("horizon_disagreement_max_m", none ? nan : s.horizon_disagreement.max);
  json.integer("horizon_disagreement_ticks_incomplete",
               static_cast<std::int64_t>(s.horizon_ticks_incomplete));
}

}  // namespace concord::analysis

// concord_log_report: the timing and tracking report of one run, read offline from its lcm-logger
// log (issue 6): report.txt, and the CSV files tools/plot_run.py draws (docs/running.md).

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "common/config/config.hpp"
#include "common/rbd/algorithms.hpp"
#include "common/rbd/model.hpp"
#include "concord/lcm/validate.hpp"
#include "tools/log_reader.hpp"
#include "tools/run_summary.hpp"

namespace {

using concord::tools::RunLog;

const char* const kUsage =
    "usage: concord_log_report LOG --out DIR [--mpc-rate HZ] [--config FILE] [--help]\n"
    "\n"
    "Reads an lcm-logger log of a concord run (e.g. runs/<run>/lcm.log) and writes into DIR (made\n"
    "if missing):\n"
    "  report.txt     tick time median/p90/p99/max (MPC_TIMING.tick_time); solve time per solver,\n"
    "                 per tick and per Ipopt call (SUBSYSTEM_SOLUTION_*.solve_time); the critical\n"
    "                 path; the coordinator's dispatch (parallel or sequential, from the logged\n"
    "                 utimes); ADMM iterations per tick; primal and dual residuals; ticks over "
    "the\n"
    "                 budget (tick_time > 1 / mpc rate); forward velocity and height tracking RMS\n"
    "                 against the stage-0 references of the ADMM iterates; the end-of-horizon\n"
    "                 base position disagreement of the subsystems (2 or more); the end-effector\n"
    "                 error to its target (with --config, for a robot with an end effector); "
    "falls\n"
    "  ticks.csv      one row per MPC_TIMING message: timings, ADMM, base position and velocity,\n"
    "                 references, horizon disagreement (m), end-effector error (m)\n"
    "  residuals.csv  one row per ADMM iteration (ADMM_STATUS): tick, iteration, primal, dual, "
    "rho\n"
    "  solves.csv     one row per solver answer (SUBSYSTEM_SOLUTION_*)\n"
    "tools/plot_run.py DIR draws the plots from the CSV files.\n"
    "\n"
    "  --out DIR      where to write (required)\n"
    "  --mpc-rate HZ  the MPC rate whose period is the tick budget (default: from the log, the\n"
    "                 median sim-time step between MPC ticks; 100 Hz if the log has under 2 "
    "ticks)\n"
    "  --config FILE  the run's robot config (e.g. config/aliengo_z1.yaml): with an end-effector\n"
    "                 frame, the distance of that frame (in the trunk frame) to its target per\n"
    "                 robot state, reported after the stand phase (from the first tick whose\n"
    "                 forward velocity reference is not zero; every state if none is)\n"
    "  --help         this text\n"
    "\n"
    "Exit status: 0 report written, 1 the log cannot be read or DIR cannot be written, 2 bad "
    "usage.\n";

const double kNan = std::nan("");

/// Order statistics with the 99th percentile (interpolated as concord::tools::percentile).
struct Dist {
  std::size_t count = 0;
  double mean = 0, median = 0, p90 = 0, p99 = 0, max = 0, min = 0;
};

Dist dist_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  Dist d;
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  d.count = v.size();
  double sum = 0;
  for (const double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  d.median = concord::tools::percentile(v, 50);
  d.p90 = concord::tools::percentile(v, 90);
  d.p99 = concord::tools::percentile(v, 99);
  d.max = v.back();
  d.min = v.front();
  return d;
}

std::string fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

std::string ms(double seconds) { return fmt("%.2f", 1e3 * seconds) + " ms"; }

std::string ms_dist(const Dist& d) {
  if (d.count == 0) return "none logged";
  return "median " + ms(d.median) + ", p90 " + ms(d.p90) + ", p99 " + ms(d.p99) + ", max " +
         ms(d.max);
}

std::string sci_dist(const Dist& d) {
  if (d.count == 0) return "none logged";
  return "median " + fmt("%.3g", d.median) + ", p90 " + fmt("%.3g", d.p90) + ", max " +
         fmt("%.3g", d.max);
}

/// A number for the CSV files: full precision, "nan" when missing.
std::string num(double x) {
  if (!std::isfinite(x)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string upper(std::string s) {
  for (char& c : s) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return s;
}

/// Forward velocity (m/s) in the heading frame: the base-frame linear velocity rotated into the
/// world by the base quaternion (w, x, y, z), projected on the heading (yaw) direction.
double forward_velocity(const double quat[4], const double v_base[3]) {
  double w = quat[0], x = quat[1], y = quat[2], z = quat[3];
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (!(n > 0)) return kNan;
  w /= n;
  x /= n;
  y /= n;
  z /= n;
  // First two rows of the rotation matrix.
  const double r00 = 1 - 2 * (y * y + z * z), r01 = 2 * (x * y - w * z), r02 = 2 * (x * z + w * y);
  const double r10 = 2 * (x * y + w * z), r11 = 1 - 2 * (x * x + z * z), r12 = 2 * (y * z - w * x);
  const double vx = r00 * v_base[0] + r01 * v_base[1] + r02 * v_base[2];
  const double vy = r10 * v_base[0] + r11 * v_base[1] + r12 * v_base[2];
  const double yaw = std::atan2(r10, r00);
  return std::cos(yaw) * vx + std::sin(yaw) * vy;
}

/// The stage-0 references of one tick (from its first ADMM iterate).
struct Reference {
  double forward_velocity = kNan;  ///< m/s, heading frame
  double height = kNan;            ///< m, base_position z
};

/// One row of ticks.csv: an MPC_TIMING message and what the other channels say of its tick.
struct TickRow {
  const concord::mpc_timing_t* timing = nullptr;
  const concord::admm_status_t* status = nullptr;
  const concord::robot_state_t* state = nullptr;
  Reference ref;
  double forward = kNan;   ///< m/s, measured, heading frame
  double horizon = kNan;   ///< m, end-of-horizon base position disagreement of the tick
  double ee_error = kNan;  ///< m, end-effector distance to its target at the tick's robot state
};

/// The end-effector task of a robot config, evaluated on logged robot states.
class EndEffector {
 public:
  /// Without a config (path empty) or an end-effector frame, enabled() is false.
  explicit EndEffector(const std::string& config_path) {
    if (config_path.empty()) {
      note_ = "n/a (no --config)";
      return;
    }
    const concord::config::Config cfg = concord::config::load(config_path);
    if (cfg.robot.end_effector_frame.empty()) {
      note_ = "n/a (" + config_path + " has no end effector)";
      return;
    }
    concord::rbd::ModelOptions options;
    options.required_frames = cfg.robot.feet;
    options.required_frames.push_back(cfg.robot.end_effector_frame);
    model_ = concord::rbd::build_model(cfg.robot.urdf, options);
    frame_ = model_.frame_id(cfg.robot.end_effector_frame);
    frame_name_ = cfg.robot.end_effector_frame;
    for (int i = 0; i < 3; ++i)
      target_[i] = cfg.robot.end_effector_target[static_cast<std::size_t>(i)];
    data_ = std::make_unique<concord::rbd::Data>(model_);
    enabled_ = true;
  }

  bool enabled() const { return enabled_; }
  const std::string& note() const { return note_; }
  const std::string& frame() const { return frame_name_; }
  const concord::rbd::Vector3& target() const { return target_; }
  std::uint64_t mismatched() const { return mismatched_; }

  /// m: |R_base^T (p_ee - p_base) - target| at the state (solver/ocp.cpp's end_effector_in_trunk);
  /// NaN (and counted) when the state's joints are not the model's.
  double error(const concord::robot_state_t& s) {
    if (s.num_joints != model_.num_joints() ||
        s.q.size() != static_cast<std::size_t>(s.num_joints)) {
      ++mismatched_;
      return kNan;
    }
    concord::rbd::VectorX q(model_.nq);
    for (int i = 0; i < 3; ++i) q[i] = s.base_position[i];
    double n = 0;
    for (int i = 0; i < 4; ++i) n += s.base_quaternion[i] * s.base_quaternion[i];
    n = std::sqrt(n);
    if (!(n > 0) || !std::isfinite(n)) return kNan;
    for (int i = 0; i < 4; ++i) q[3 + i] = s.base_quaternion[i] / n;
    for (int i = 0; i < s.num_joints; ++i) q[7 + i] = s.q[static_cast<std::size_t>(i)];
    if (!q.allFinite()) return kNan;
    concord::rbd::forward_kinematics(model_, *data_, q);
    return (concord::rbd::frame_position_in_base(model_, *data_, frame_) - target_).norm();
  }

 private:
  bool enabled_ = false;
  std::string note_;
  concord::rbd::Model model_;
  std::unique_ptr<concord::rbd::Data> data_;
  int frame_ = -1;
  std::string frame_name_;
  concord::rbd::Vector3 target_ = concord::rbd::Vector3::Zero();
  std::uint64_t mismatched_ = 0;
};

/// Everything the report prints, computed once.
class Report {
 public:
  Report(const RunLog& run, double mpc_rate_option, EndEffector& ee) : run_(run) {
    collect_subsystems();
    index_ticks(ee);
    budget_from(mpc_rate_option);
  }

  void write_text(std::ostream& out) const;
  void write_ticks_csv(std::ostream& out) const;
  void write_residuals_csv(std::ostream& out) const;
  void write_solves_csv(std::ostream& out) const;

 private:
  void collect_subsystems();
  void index_ticks(EndEffector& ee);
  void budget_from(double mpc_rate_option);
  /// Index of subsystem name (upper case) in one MPC_TIMING message, -1 if absent.
  static int find_subsystem(const concord::mpc_timing_t& m, const std::string& name);

  const RunLog& run_;
  std::vector<std::string> subsystems_;  ///< upper case, MPC_TIMING order then the channels'
  std::vector<TickRow> rows_;
  std::uint64_t status_several_ = 0;  ///< ticks with more than one ADMM_STATUS
  std::uint64_t timing_without_status_ = 0, timing_without_state_ = 0, timing_without_ref_ = 0;
  double mpc_rate_ = 100;
  std::string mpc_rate_source_;
  // End effector: per robot state (the first valid one of each tick) after the stand phase.
  std::string ee_note_;  ///< "n/a (...)" when there is nothing to report
  std::string ee_frame_;
  concord::rbd::Vector3 ee_target_ = concord::rbd::Vector3::Zero();
  std::vector<double> ee_errors_;    ///< m, the states from ee_from_ on
  std::size_t ee_states_ = 0;        ///< states evaluated (all phases)
  std::uint64_t ee_mismatched_ = 0;  ///< states whose joints are not the model's
  double ee_from_ = kNan;            ///< s, sim time where the stand phase ends; NaN: all
};

/// How the coordinator dispatched: per ADMM iteration answered by two or more solvers (from the
/// logged utimes), whether one solver's iterate was published before another's answer. None
/// overlapping: the coordinator's sequential dispatch (concord_coordinator --dispatch).
struct DispatchOverlap {
  long iterations = 0, overlapping = 0;
};
DispatchOverlap dispatch_overlap(const RunLog& run) {
  std::map<std::pair<std::int64_t, std::int32_t>,
           std::vector<std::pair<std::int64_t, std::int64_t>>>
      spans;
  for (const auto& [name, records] : run.solves) {
    std::set<std::pair<std::int64_t, std::int32_t>> seen;  // the first answer of each iteration
    for (const auto& r : records) {
      if (r.iterate_utime <= 0 || r.send_utime <= 0 || !seen.insert({r.tick, r.iteration}).second)
        continue;
      spans[{r.tick, r.iteration}].emplace_back(r.iterate_utime, r.send_utime);
    }
  }
  DispatchOverlap d;
  for (auto& [key, s] : spans) {
    if (s.size() < 2) continue;
    std::sort(s.begin(), s.end());
    ++d.iterations;
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i].first < s[i - 1].second) {
        ++d.overlapping;
        break;
      }
    }
  }
  return d;
}

void Report::collect_subsystems() {
  std::set<std::string> seen;
  for (const auto& logged : run_.mpc_timing) {
    for (const auto& s : logged.msg.subsystems) {
      if (seen.insert(upper(s)).second) subsystems_.push_back(upper(s));
    }
  }
  for (const auto& [name, records] : run_.solves) {
    if (seen.insert(name).second) subsystems_.push_back(name);
  }
}

int Report::find_subsystem(const concord::mpc_timing_t& m, const std::string& name) {
  for (std::size_t i = 0; i < m.subsystems.size(); ++i) {
    if (upper(m.subsystems[i]) == name) return static_cast<int>(i);
  }
  return -1;
}

void Report::index_ticks(EndEffector& ee) {
  // The first valid robot state of each tick (the simulator re-publishes a state it waits on).
  std::map<std::int64_t, const concord::robot_state_t*> states;
  for (const auto& logged : run_.robot_states) {
    if (concord::lcmutil::validate(logged.msg, -1)) continue;
    states.emplace(logged.msg.tick, &logged.msg);
  }
  std::map<std::int64_t, const concord::admm_status_t*> status;
  std::map<std::int64_t, int> status_count;
  for (const auto& logged : run_.admm_status) {
    status.emplace(logged.msg.tick, &logged.msg);
    ++status_count[logged.msg.tick];
  }
  for (const auto& [tick, n] : status_count) status_several_ += n > 1 ? 1 : 0;
  // The stage-0 references of each tick: the same in every subsystem's iterates; the first
  // iterate of the tick (iteration 0, or the lowest logged) that carries a stage.
  std::map<std::int64_t, std::pair<int, const concord::admm_iterate_t*>> iterates;
  for (const auto& [subsystem, list] : run_.iterates) {
    for (const auto& logged : list) {
      const auto& m = logged.msg;
      if (m.num_stages < 1 || m.base_position.empty() || m.base_linear_velocity.empty() ||
          m.base_quaternion.empty() || m.base_position[0].size() != 3 ||
          m.base_linear_velocity[0].size() != 3 || m.base_quaternion[0].size() != 4) {
        continue;
      }
      auto it = iterates.find(m.tick);
      if (it == iterates.end() || m.iteration < it->second.first) {
        iterates[m.tick] = {m.iteration, &m};
      }
    }
  }

  // The end of the stand phase: the first tick whose forward velocity reference moves.
  std::int64_t first_moving = -1;
  for (const auto& [tick, entry] : iterates) {
    const auto& m = *entry.second;
    const double v =
        forward_velocity(m.base_quaternion[0].data(), m.base_linear_velocity[0].data());
    if (std::isfinite(v) && std::abs(v) > 1e-9) {
      first_moving = tick;
      break;
    }
  }
  // End-of-horizon disagreement per tick (the same figures as the summary's).
  std::map<std::int64_t, double> horizon;
  for (const auto& d : concord::tools::horizon_disagreement(run_)) horizon[d.tick] = d.value;
  // End-effector error per robot state.
  std::map<std::int64_t, double> ee_error;
  if (ee.enabled()) {
    ee_frame_ = ee.frame();
    ee_target_ = ee.target();
    if (first_moving >= 0) {
      if (auto it = states.find(first_moving); it != states.end()) ee_from_ = it->second->sim_time;
    }
    for (const auto& [tick, state] : states) {
      const double e = ee.error(*state);
      ee_error[tick] = e;
      ++ee_states_;
      if (!(state->sim_time < ee_from_)) ee_errors_.push_back(e);  // all states if ee_from_ is NaN
    }
    ee_mismatched_ = ee.mismatched();
  } else {
    ee_note_ = ee.note();
  }

  rows_.reserve(run_.mpc_timing.size());
  for (const auto& logged : run_.mpc_timing) {
    TickRow row;
    row.timing = &logged.msg;
    const std::int64_t tick = logged.msg.tick;
    if (auto it = status.find(tick); it != status.end()) {
      row.status = it->second;
    } else {
      ++timing_without_status_;
    }
    if (auto it = states.find(tick); it != states.end()) {
      row.state = it->second;
      row.forward = forward_velocity(row.state->base_quaternion, row.state->base_linear_velocity);
    } else {
      ++timing_without_state_;
    }
    if (auto it = iterates.find(tick); it != iterates.end()) {
      const auto& m = *it->second.second;
      row.ref.height = m.base_position[0][2];
      row.ref.forward_velocity =
          forward_velocity(m.base_quaternion[0].data(), m.base_linear_velocity[0].data());
    } else {
      ++timing_without_ref_;
    }
    if (auto it = horizon.find(tick); it != horizon.end()) row.horizon = it->second;
    if (auto it = ee_error.find(tick); it != ee_error.end()) row.ee_error = it->second;
    rows_.push_back(row);
  }
}

void Report::budget_from(double mpc_rate_option) {
  if (mpc_rate_option > 0) {
    mpc_rate_ = mpc_rate_option;
    mpc_rate_source_ = "--mpc-rate";
    return;
  }
  std::vector<double> steps;
  for (std::size_t i = 1; i < rows_.size(); ++i) {
    const double dt = rows_[i].timing->sim_time - rows_[i - 1].timing->sim_time;
    if (dt > 0 && std::isfinite(dt)) steps.push_back(dt);
  }
  const Dist d = dist_of(steps);
  if (d.count == 0 || !(d.median > 0)) {
    mpc_rate_ = 100;
    mpc_rate_source_ = "default, the log has too few ticks to tell";
    return;
  }
  mpc_rate_ = std::round(10.0 / d.median) / 10.0;  // to 0.1 Hz
  mpc_rate_source_ = "the median sim-time step between MPC ticks";
}

void Report::write_text(std::ostream& out) const {
  const concord::tools::RunSummary summary = concord::tools::summarize(run_);
  std::ostringstream o;
  const std::size_t n = rows_.size();
  o << "log          " << run_.index.path << "\n";
  o << "messages     " << run_.index.events << " events, " << run_.index.undecodable
    << " undecodable";
  if (run_.index.unread_bytes > 0 && run_.index.events == 0) {
    o << "; no event in its " << run_.index.unread_bytes << " bytes: not an lcm-logger log?";
  } else if (run_.index.unread_bytes > 0) {
    o << "; the log stops " << run_.index.unread_bytes
      << " bytes before its end (logger killed mid-write, or corrupt)";
  }
  o << "\n";
  o << "ticks        " << n << " (MPC_TIMING messages)";
  if (n > 0) {
    o << "; sim time " << fmt("%.3f", rows_.front().timing->sim_time) << " .. "
      << fmt("%.3f", rows_.back().timing->sim_time) << " s";
  }
  o << "; robot states " << run_.robot_states.size() << ", ADMM_STATUS " << run_.admm_status.size()
    << "\n";
  if (timing_without_status_ + timing_without_state_ + timing_without_ref_ > 0) {
    o << "             of the ticks: " << timing_without_status_ << " without ADMM_STATUS, "
      << timing_without_state_ << " without a robot state, " << timing_without_ref_
      << " without an ADMM iterate (no reference)\n";
  }
  const double budget = 1.0 / mpc_rate_;
  o << "budget       " << ms(budget) << " per tick (1 / " << fmt("%.1f", mpc_rate_)
    << " Hz; rate from " << mpc_rate_source_ << ")\n";

  // Timing.
  std::vector<double> tick_times, critical, critical_cpu, coordinator, round_trip, path;
  std::size_t over = 0;
  double worst_over = 0;
  for (const auto& r : rows_) {
    const auto& t = *r.timing;
    tick_times.push_back(t.tick_time);
    if (t.tick_time > budget) {
      ++over;
      worst_over = std::max(worst_over, t.tick_time);
    }
    double c = 0, cc = 0, rt = 0, messaging = 0;
    for (const double x : t.critical_compute) c += x;
    for (const double x : t.critical_cpu) cc += x;
    for (const double x : t.round_trip) rt += x;
    for (std::size_t i = 0; i < t.round_trip.size() && i < t.critical_compute.size(); ++i)
      messaging += std::max(0.0, t.round_trip[i] - t.critical_compute[i]);
    critical.push_back(c);
    critical_cpu.push_back(cc);
    round_trip.push_back(rt);
    coordinator.push_back(t.reference_time + t.coordinator_time);
    path.push_back(cc + t.reference_time + t.coordinator_time + messaging);
  }
  const Dist tick = dist_of(tick_times);
  o << "tick time    ";
  if (tick.count == 0) {
    o << "none logged (no MPC_TIMING)\n";
  } else {
    o << ms_dist(tick) << ", mean " << ms(tick.mean) << " (" << tick.count << " ticks)\n";
  }
  o << "over budget  " << over << " of " << n << " ticks";
  if (n > 0) o << " (" << fmt("%.1f", 100.0 * static_cast<double>(over) / n) << " %)";
  o << " with tick_time > " << ms(budget);
  if (over > 0) o << "; worst " << ms(worst_over);
  o << "\n";
  for (const auto& name : subsystems_) {
    std::vector<double> per_tick, busy;
    for (const auto& r : rows_) {
      const int i = find_subsystem(*r.timing, name);
      if (i < 0) continue;
      if (static_cast<std::size_t>(i) < r.timing->solve_time.size()) {
        per_tick.push_back(r.timing->solve_time[i]);
      }
      if (static_cast<std::size_t>(i) < r.timing->solver_busy_time.size()) {
        busy.push_back(r.timing->solver_busy_time[i]);
      }
    }
    std::vector<double> calls;
    std::uint64_t unusable = 0;
    if (auto it = run_.solves.find(name); it != run_.solves.end()) {
      for (const auto& rec : it->second) {
        calls.push_back(rec.solve_time);
        unusable += rec.usable ? 0 : 1;
      }
    }
    const Dist tick_d = dist_of(per_tick), call_d = dist_of(calls), busy_d = dist_of(busy);
    o << "solve time   " << name
      << " per tick (MPC_TIMING, summed over the ADMM iterations): " << ms_dist(tick_d) << " ("
      << tick_d.count << " ticks)\n";
    o << "             " << name << " per Ipopt call (SUBSYSTEM_SOLUTION_" << name
      << "): " << ms_dist(call_d) << " (" << call_d.count << " calls, " << unusable
      << " unusable)\n";
    o << "             " << name
      << " busy per tick (receive to send in the solver): " << ms_dist(busy_d) << "\n";
  }
  const Dist crit = dist_of(critical), coord = dist_of(coordinator), rt = dist_of(round_trip);
  o << "critical     slowest subsystem's compute, summed over the ADMM iterations of a tick: "
    << ms_dist(crit) << "\n";
  o << "             the same in CPU time (without waiting for a core): "
    << ms_dist(dist_of(critical_cpu)) << "\n";
  o << "path         one core per subsystem: CPU critical + coordinator + messaging (round trip - "
       "wall critical), per tick: "
    << ms_dist(dist_of(path)) << "\n";
  o << "coordinator  references + ADMM updates per tick: " << ms_dist(coord) << "\n";
  o << "round trip   publish the iterates .. last answer, summed per tick: " << ms_dist(rt) << "\n";
  if (const DispatchOverlap d = dispatch_overlap(run_); d.iterations > 0) {
    if (d.overlapping == 0) {
      o << "dispatch     sequential: in none of the " << d.iterations
        << " ADMM iterations with several answers did a solver get its iterate before another had "
           "answered (concord_coordinator --dispatch sequential): the tick and solve times are "
           "those of one solver after the other, the round trip the longest single solver's\n";
    } else {
      o << "dispatch     parallel: the solvers' calls overlapped in " << d.overlapping << " of "
        << d.iterations << " ADMM iterations with several answers\n";
    }
  }

  // ADMM.
  std::vector<double> iterations, primal_last, dual_last, primal_all, dual_all;
  std::size_t several = 0;
  for (const auto& r : rows_) {
    if (!r.status) continue;
    const auto& st = *r.status;
    iterations.push_back(st.iteration);
    several += st.iteration > 1 ? 1 : 0;
    if (!st.primal_residual.empty()) primal_last.push_back(st.primal_residual.back());
    if (!st.dual_residual.empty()) dual_last.push_back(st.dual_residual.back());
  }
  for (const auto& logged : run_.admm_status) {
    for (const double x : logged.msg.primal_residual) primal_all.push_back(x);
    for (const double x : logged.msg.dual_residual) dual_all.push_back(x);
  }
  const Dist it = dist_of(iterations);
  o << "ADMM         iterations per tick: mean " << fmt("%.2f", it.mean) << ", median "
    << fmt("%.0f", it.median) << ", p90 " << fmt("%.0f", it.p90) << ", max " << fmt("%.0f", it.max)
    << " (" << it.count << " ticks with a status; " << several << " with more than one iteration; "
    << status_several_ << " with several ADMM_STATUS)\n";
  o << "             stop: converged " << summary.stop_reasons[0] << ", iteration_cap "
    << summary.stop_reasons[1] << ", time_budget " << summary.stop_reasons[2] << ", solver_timeout "
    << summary.stop_reasons[3] << ", solver_failed " << summary.stop_reasons[4] << "\n";
  const Dist pl = dist_of(primal_last), dl = dist_of(dual_last);
  const Dist pa = dist_of(primal_all), da = dist_of(dual_all);
  o << "residuals    primal, last iteration of each tick: " << sci_dist(pl) << " (" << pl.count
    << " ticks)\n";
  o << "             dual, last iteration of each tick:   " << sci_dist(dl) << " (" << dl.count
    << " ticks)\n";
  o << "             primal, every iteration: " << sci_dist(pa) << "; dual: " << sci_dist(da)
    << " (" << pa.count << " iterations)\n";
  if (pa.count > 0 && pa.max == 0 && da.max == 0) {
    o << "             (all zero: a single subsystem has nothing to agree on)\n";
  }

  // Tracking.
  double sv_all = 0, sv_move = 0, sh = 0, meas_move = 0, ref_move = 0;
  std::size_t nv_all = 0, nv_move = 0, nh = 0;
  for (const auto& r : rows_) {
    if (!r.state) continue;
    if (std::isfinite(r.forward) && std::isfinite(r.ref.forward_velocity)) {
      const double e = r.forward - r.ref.forward_velocity;
      sv_all += e * e;
      ++nv_all;
      if (std::abs(r.ref.forward_velocity) > 1e-9) {
        sv_move += e * e;
        meas_move += r.forward;
        ref_move += r.ref.forward_velocity;
        ++nv_move;
      }
    }
    if (std::isfinite(r.ref.height)) {
      const double e = r.state->base_position[2] - r.ref.height;
      sh += e * e;
      ++nh;
    }
  }
  auto rms = [](double sum, std::size_t count) {
    return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : kNan;
  };
  o << "tracking     forward velocity RMS error " << fmt("%.3f", rms(sv_all, nv_all))
    << " m/s over " << nv_all << " ticks; while the reference moves "
    << fmt("%.3f", rms(sv_move, nv_move)) << " m/s over " << nv_move << " ticks";
  if (nv_move > 0) {
    o << " (mean " << fmt("%.3f", meas_move / nv_move) << " m/s for a reference of "
      << fmt("%.3f", ref_move / nv_move) << " m/s)";
  }
  o << "\n";
  o << "             height RMS error " << fmt("%.4f", rms(sh, nh)) << " m over " << nh
    << " ticks (against the stage-0 reference)\n";
  // Consensus and end effector.
  o << "horizon      end-of-horizon base position disagreement (largest pairwise distance of the\n"
       "             subsystems' last-stage base positions, last ADMM iteration of each tick, the\n"
       "             first tick left out): ";
  if (summary.subsystems < 2) {
    o << (summary.subsystems == 1 ? "n/a (one subsystem)" : "n/a (no solver answer logged)")
      << "\n";
  } else if (summary.horizon_disagreement.count == 0) {
    o << "none (no tick after the first with 2 usable answers)\n";
  } else {
    const auto& h = summary.horizon_disagreement;
    o << "median " << fmt("%.3f", 1e3 * h.median) << " mm, p90 " << fmt("%.3f", 1e3 * h.p90)
      << " mm, max " << fmt("%.3f", 1e3 * h.max) << " mm (" << h.count << " ticks, "
      << summary.subsystems << " subsystems";
    if (summary.horizon_ticks_incomplete > 0) {
      o << "; " << summary.horizon_ticks_incomplete << " ticks with fewer than 2 usable answers";
    }
    o << ")\n";
  }
  o << "end effector ";
  if (!ee_note_.empty()) {
    o << "error to its target: " << ee_note_ << "\n";
  } else {
    const Dist e = dist_of(ee_errors_);
    o << ee_frame_ << " to its target (" << fmt("%.3f", ee_target_[0]) << ", "
      << fmt("%.3f", ee_target_[1]) << ", " << fmt("%.3f", ee_target_[2])
      << ") m in the trunk frame: ";
    if (e.count == 0) {
      o << "none (no robot state";
    } else {
      o << "median " << fmt("%.4f", e.median) << " m, p90 " << fmt("%.4f", e.p90) << " m, max "
        << fmt("%.4f", e.max) << " m (" << e.count << " robot states";
    }
    if (std::isfinite(ee_from_)) {
      o << " from sim time " << fmt("%.3f", ee_from_) << " s, after the stand phase";
    } else {
      o << ", every phase: no stand phase seen";
    }
    if (ee_mismatched_ > 0) {
      o << "; " << ee_mismatched_ << " of " << ee_states_
        << " states have another joint count than the model";
    }
    o << ")\n";
  }
  o << "walked       forward " << fmt("%.2f", summary.forward_distance) << " m, mean speed "
    << fmt("%.3f", summary.mean_forward_speed) << " m/s over sim time "
    << fmt("%.3f", summary.sim_time_start) << " .. " << fmt("%.3f", summary.sim_time_end) << " s\n";
  o << "falls        " << summary.falls;
  if (summary.falls > 0) o << " (first at t = " << fmt("%.3f", summary.first_fall_time) << " s)";
  o << "; lowest trunk " << fmt("%.3f", summary.min_height) << " m, max |roll| "
    << fmt("%.1f", summary.max_abs_roll) << " deg, max |pitch| "
    << fmt("%.1f", summary.max_abs_pitch) << " deg\n";
  out << o.str();
}

void Report::write_ticks_csv(std::ostream& out) const {
  out << "tick,sim_time,tick_time,reference_time,coordinator_time";
  for (const auto& s : subsystems_) out << ",solve_time_" << s;
  for (const auto& s : subsystems_) out << ",busy_time_" << s;
  out << ",critical_compute,critical_cpu,round_trip,admm_iterations,stop_reason,primal_last,dual_"
         "last"
         ",base_x,base_y,base_z,forward_velocity,ref_forward_velocity,ref_height"
         ",horizon_disagreement,ee_error\n";
  for (const auto& r : rows_) {
    const auto& t = *r.timing;
    out << t.tick << "," << num(t.sim_time) << "," << num(t.tick_time) << ","
        << num(t.reference_time) << "," << num(t.coordinator_time);
    for (const auto& s : subsystems_) {
      const int i = find_subsystem(t, s);
      out << ","
          << num(i >= 0 && static_cast<std::size_t>(i) < t.solve_time.size() ? t.solve_time[i]
                                                                             : kNan);
    }
    for (const auto& s : subsystems_) {
      const int i = find_subsystem(t, s);
      out << ","
          << num(i >= 0 && static_cast<std::size_t>(i) < t.solver_busy_time.size()
                     ? t.solver_busy_time[i]
                     : kNan);
    }
    double c = 0, cc = 0, rt = 0;
    for (const double x : t.critical_compute) c += x;
    for (const double x : t.critical_cpu) cc += x;
    for (const double x : t.round_trip) rt += x;
    out << "," << num(c) << "," << num(cc) << "," << num(rt);
    if (r.status) {
      const auto& st = *r.status;
      out << "," << st.iteration << "," << static_cast<int>(st.stop_reason) << ","
          << num(st.primal_residual.empty() ? kNan : st.primal_residual.back()) << ","
          << num(st.dual_residual.empty() ? kNan : st.dual_residual.back());
    } else {
      out << "," << t.iteration << ",nan,nan,nan";
    }
    if (r.state) {
      out << "," << num(r.state->base_position[0]) << "," << num(r.state->base_position[1]) << ","
          << num(r.state->base_position[2]);
    } else {
      out << ",nan,nan,nan";
    }
    out << "," << num(r.forward) << "," << num(r.ref.forward_velocity) << "," << num(r.ref.height)
        << "," << num(r.horizon) << "," << num(r.ee_error) << "\n";
  }
}

void Report::write_residuals_csv(std::ostream& out) const {
  out << "tick,iteration,primal,dual,rho\n";
  for (const auto& logged : run_.admm_status) {
    const auto& m = logged.msg;
    for (std::size_t i = 0; i < m.primal_residual.size(); ++i) {
      out << m.tick << "," << i << "," << num(m.primal_residual[i]) << ","
          << num(i < m.dual_residual.size() ? m.dual_residual[i] : kNan) << ","
          << num(i < m.rho.size() ? m.rho[i] : kNan) << "\n";
    }
  }
}

void Report::write_solves_csv(std::ostream& out) const {
  // to_solver: from the coordinator publishing the iterate to the solver receiving it (transport
  // plus any wait for the solver's process to run); to_logger: from the solver publishing the
  // answer to the logger receiving it (as the coordinator does). Wall clocks of one machine.
  out << "subsystem,tick,iteration,solve_time,eval_time,receive_to_send,ipopt_iterations,usable,"
         "to_solver,to_logger\n";
  for (const auto& [name, records] : run_.solves) {
    for (const auto& r : records) {
      const double to_solver =
          r.iterate_utime > 0 && r.send_utime > 0
              ? 1e-6 * static_cast<double>(r.send_utime - r.iterate_utime) - r.receive_to_send
              : kNan;
      const double to_logger =
          r.send_utime > 0 ? 1e-6 * static_cast<double>(r.log_utime - r.send_utime) : kNan;
      out << name << "," << r.tick << "," << r.iteration << "," << num(r.solve_time) << ","
          << num(r.eval_time) << "," << num(r.receive_to_send) << "," << r.ipopt_iterations << ","
          << (r.usable ? 1 : 0) << "," << num(to_solver) << "," << num(to_logger) << "\n";
    }
  }
}

/// mkdir -p.
void make_dirs(const std::string& dir) {
  std::string path;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = dir.find('/', pos + 1);
    path = dir.substr(0, pos);
    if (path.empty()) continue;
    if (::mkdir(path.c_str(), 0777) != 0 && errno != EEXIST) {
      throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
    }
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw std::runtime_error(dir + " is not a directory");
  }
}

template <class Write>
void write_file(const std::string& path, Write write) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  write(f);
  f.close();
  if (!f) throw std::runtime_error("error writing " + path);
}

}  // namespace

int main(int argc, char** argv) {
  std::string path, out_dir, config_path;
  double mpc_rate = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (arg == "--out" || arg == "--mpc-rate" || arg == "--config") {
      if (i + 1 >= argc) {
        std::cerr << "concord_log_report: " << arg << " needs a value\n" << kUsage;
        return 2;
      }
      const std::string value = argv[++i];
      if (arg == "--out") {
        out_dir = value;
      } else if (arg == "--config") {
        config_path = value;
      } else {
        char* end = nullptr;
        mpc_rate = std::strtod(value.c_str(), &end);
        if (end == value.c_str() || *end != '\0' || !(mpc_rate > 0) || !std::isfinite(mpc_rate)) {
          std::cerr << "concord_log_report: --mpc-rate " << value << ": must be a rate in Hz > 0\n";
          return 2;
        }
      }
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "concord_log_report: unknown option " << arg << "\n" << kUsage;
      return 2;
    } else if (path.empty()) {
      path = arg;
    } else {
      std::cerr << "concord_log_report: one log only (got " << path << " and " << arg << ")\n"
                << kUsage;
      return 2;
    }
  }
  if (path.empty() || out_dir.empty()) {
    std::cerr << "concord_log_report: " << (path.empty() ? "no log given" : "no --out DIR given")
              << "\n"
              << kUsage;
    return 2;
  }
  try {
    concord::tools::LoadOptions options;
    options.keep_iterates = true;  // the stage-0 references
    EndEffector ee(config_path);   // before the log: a bad config fails fast
    const RunLog run = concord::tools::load_run(path, options);
    const Report report(run, mpc_rate, ee);
    make_dirs(out_dir);
    write_file(out_dir + "/report.txt", [&](std::ostream& o) { report.write_text(o); });
    write_file(out_dir + "/ticks.csv", [&](std::ostream& o) { report.write_ticks_csv(o); });
    write_file(out_dir + "/residuals.csv", [&](std::ostream& o) { report.write_residuals_csv(o); });
    write_file(out_dir + "/solves.csv", [&](std::ostream& o) { report.write_solves_csv(o); });
  } catch (const std::exception& e) {
    std::cerr << "concord_log_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

#include "analysis/run_report.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include "analysis/statistics.hpp"
#include "analysis/text.hpp"
#include "common/config/config.hpp"
#include "common/control/fall.hpp"
#include "concord/lcm/validate.hpp"

namespace concord::analysis {

namespace {

using text::fmt;
using text::ms;

const double kNan = std::nan("");

std::string ms_dist(const Stats& d) {
  if (d.count == 0) return "none logged";
  return "median " + ms(d.median) + ", p90 " + ms(d.p90) + ", p99 " + ms(d.p99) + ", max " +
         ms(d.max);
}

std::string sci_dist(const Stats& d) {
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

/// The stage-0 references of each tick: the same in every subsystem's iterates; the first iterate
/// of the tick (iteration 0, or the lowest logged) that carries a stage.
std::map<std::int64_t, const concord::admm_iterate_t*> first_iterates(const RunLog& run) {
  std::map<std::int64_t, std::pair<int, const concord::admm_iterate_t*>> iterates;
  for (const auto& [subsystem, list] : run.iterates) {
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
  std::map<std::int64_t, const concord::admm_iterate_t*> first;
  for (const auto& [tick, entry] : iterates) first.emplace(tick, entry.second);
  return first;
}

/// The end of the stand phase: the first tick whose forward velocity reference moves; -1 if none.
std::int64_t first_moving_tick(const std::map<std::int64_t, const concord::admm_iterate_t*>& refs) {
  for (const auto& [tick, m] : refs) {
    const double v =
        forward_velocity(m->base_quaternion[0].data(), m->base_linear_velocity[0].data());
    if (std::isfinite(v) && std::abs(v) > 1e-9) return tick;
  }
  return -1;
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

const char* const kReportFiles =
    "Reads an lcm-logger log of a concord run (e.g. runs/<run>/lcm.log) and writes into DIR\n"
    "(made if missing):\n"
    "  report.txt     tick time median/p90/p99/max (MPC_TIMING.tick_time); solve time per\n"
    "                 solver, per tick and per Ipopt call (SUBSYSTEM_SOLUTION_*.solve_time); the\n"
    "                 critical path; the coordinator's dispatch (parallel or sequential, from\n"
    "                 the logged utimes); ADMM iterations per tick; primal and dual residuals;\n"
    "                 ticks over the budget (tick_time > 1 / mpc rate); forward velocity and\n"
    "                 height tracking RMS against the stage-0 references of the ADMM iterates;\n"
    "                 the end-of-horizon base position disagreement of the subsystems (2 or\n"
    "                 more); the end-effector error to its target (with --config, for a robot\n"
    "                 with an end effector); falls\n"
    "  ticks.csv      one row per MPC_TIMING message: timings, ADMM, base position and\n"
    "                 velocity, references, horizon disagreement (m), end-effector error (m)\n"
    "  residuals.csv  one row per ADMM iteration (ADMM_STATUS): tick, iteration, primal, dual,\n"
    "                 rho\n"
    "  solves.csv     one row per solver answer (SUBSYSTEM_SOLUTION_*)\n"
    "  end_effector_spiral.csv  with a triangular spiral (docs/motions.md) and --config:\n"
    "                 per robot state of each spiral's 12 s, its reference (recomputed from the\n"
    "                 definition, anchored at the logged trunk position at t_s) and the end\n"
    "                 effector, world frame; report.txt scores each spiral (RMS, max) and\n"
    "                 DIR/summary.json, when there, gets its end_effector_spiral* keys\n"
    "tools/plot_run.py DIR draws the plots from the CSV files.";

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

EndEffector::EndEffector(const std::string& config_path) {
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

bool EndEffector::kinematics(const concord::robot_state_t& s) {
  if (s.num_joints != model_.num_joints() || s.q.size() != static_cast<std::size_t>(s.num_joints)) {
    ++mismatched_;
    return false;
  }
  concord::rbd::VectorX q;
  if (!state_configuration(s, model_.num_joints(), q)) return false;
  concord::rbd::forward_kinematics(model_, *data_, q);
  return true;
}

double EndEffector::error(const concord::robot_state_t& s, const concord::rbd::Vector3* target,
                          bool world) {
  if (world) {
    concord::rbd::Vector3 p;
    return target && world_position(s, p) ? (p - *target).norm() : kNan;
  }
  if (!kinematics(s)) return kNan;
  return (concord::rbd::frame_position_in_base(model_, *data_, frame_) -
          (target ? *target : target_))
      .norm();
}

bool EndEffector::world_position(const concord::robot_state_t& s, concord::rbd::Vector3& p_ee) {
  if (!kinematics(s)) return false;
  concord::rbd::Matrix3 R;
  concord::rbd::frame_placement(model_, *data_, frame_, R, p_ee);
  return true;
}

RunReport::RunReport(const RunLog& run, double mpc_rate, EndEffector& ee, FeetKinematics& feet,
                     const control::FallRule& fall)
    : run_(run), fall_(fall) {
  collect_subsystems();
  index_ticks(ee);
  budget_from(mpc_rate);
  spirals_ = score_spirals(run, ee, &spiral_samples_);
  two_foot_ = score_two_foot_walk(run, feet);
}

void RunReport::collect_subsystems() {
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

int RunReport::find_subsystem(const concord::mpc_timing_t& m, const std::string& name) {
  for (std::size_t i = 0; i < m.subsystems.size(); ++i) {
    if (upper(m.subsystems[i]) == name) return static_cast<int>(i);
  }
  return -1;
}

void RunReport::index_ticks(EndEffector& ee) {
  // The first valid robot state of each tick (the simulator re-publishes a state it waits on).
  StateIndex states;
  for (const auto& logged : run_.robot_states) {
    if (concord::lcmutil::find_error(logged.msg, -1)) continue;
    states.emplace(logged.msg.tick, &logged.msg);
  }
  std::map<std::int64_t, const concord::admm_status_t*> status;
  std::map<std::int64_t, int> status_count;
  for (const auto& logged : run_.admm_status) {
    status.emplace(logged.msg.tick, &logged.msg);
    ++status_count[logged.msg.tick];
  }
  for (const auto& [tick, n] : status_count) status_several_ += n > 1 ? 1 : 0;
  const auto iterates = first_iterates(run_);
  // End-of-horizon disagreement per tick (the same figures as the summary's).
  std::map<std::int64_t, double> horizon;
  for (const auto& d : horizon_disagreement(run_)) horizon[d.tick] = d.value;
  const std::map<std::int64_t, double> ee_error =
      evaluate_end_effector(ee, states, iterates, first_moving_tick(iterates));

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
      const auto& m = *it->second;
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

std::map<std::int64_t, double> RunReport::evaluate_end_effector(EndEffector& ee,
                                                                const StateIndex& states,
                                                                const IterateIndex& iterates,
                                                                std::int64_t first_moving) {
  std::map<std::int64_t, double> ee_error;
  if (!ee.enabled()) {
    ee_note_ = ee.note();
    return ee_error;
  }
  ee_frame_ = ee.frame();
  ee_target_ = ee.target();
  if (first_moving >= 0) {
    if (auto it = states.find(first_moving); it != states.end()) ee_from_ = it->second->sim_time;
  }
  if (!run_.active_commands.empty()) {  // a timeline: scored from 2 s after its last command
    const double from = run_.active_commands.back().msg.sim_time + kTrackingDelay;
    ee_from_ = std::isnan(ee_from_) ? from : std::max(ee_from_, from);
  }
  for (const auto& [tick, state] : states) {
    // Against the tick's own reference (stage 0 of its iterate) when the iterate carries one.
    concord::rbd::Vector3 target;
    const concord::rbd::Vector3* ref = nullptr;
    bool world = false;  // a world-frame target (the triangular spiral's)
    if (auto it = iterates.find(tick); it != iterates.end()) {
      const auto& p = it->second->end_effector_position;
      if (!p.empty() && (p[0][0] != 0 || p[0][1] != 0 || p[0][2] != 0)) {
        target = concord::rbd::Vector3(p[0][0], p[0][1], p[0][2]);
        ref = &target;
        const auto& frame = it->second->end_effector_frame;
        world = !frame.empty() && frame[0] == concord::admm_iterate_t::EE_FRAME_WORLD;
      }
    }
    const double e = ee.error(*state, ref, world);
    ee_error[tick] = e;
    ++ee_states_;
    if (!(state->sim_time < ee_from_)) ee_errors_.push_back(e);  // all states if ee_from_ is NaN
  }
  ee_mismatched_ = ee.mismatched();
  return ee_error;
}

void RunReport::budget_from(double mpc_rate_option) {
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
  const Stats d = stats_of(steps);
  if (d.count == 0 || !(d.median > 0)) {
    mpc_rate_ = 100;
    mpc_rate_source_ = "default, the log has too few ticks to tell";
    return;
  }
  mpc_rate_ = std::round(10.0 / d.median) / 10.0;  // to 0.1 Hz
  mpc_rate_source_ = "the median sim-time step between MPC ticks";
}

void RunReport::write_text(std::ostream& out) const {
  const RunSummary summary = summarize(run_, fall_);
  const TickTimes times = tick_times();
  std::ostringstream o;
  write_header(o);
  write_tick_time(o, times);
  write_solve_times(o);
  write_critical_path(o, times);
  write_dispatch(o);
  write_admm(o, summary);
  write_residuals(o);
  write_tracking(o);
  write_horizon(o, summary);
  write_end_effector(o);
  write_spiral_text(o, spirals_, summary.falls);
  write_two_foot_text(o, two_foot_);
  write_walked_and_falls(o, summary);
  out << o.str();
}

// ---- report.txt, section by section -------------------------------------------------------------

void RunReport::write_header(std::ostream& o) const {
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
  o << "budget       " << ms(budget()) << " per tick (1 / " << fmt("%.1f", mpc_rate_)
    << " Hz; rate from " << mpc_rate_source_ << ")\n";
}

// Timing.

RunReport::TickTimes RunReport::tick_times() const {
  TickTimes times;
  for (const auto& r : rows_) {
    const auto& t = *r.timing;
    times.tick.push_back(t.tick_time);
    if (t.tick_time > budget()) {
      ++times.over;
      times.worst_over = std::max(times.worst_over, t.tick_time);
    }
    double c = 0, cc = 0, rt = 0, messaging = 0;
    for (const double x : t.critical_compute) c += x;
    for (const double x : t.critical_cpu) cc += x;
    for (const double x : t.round_trip) rt += x;
    for (std::size_t i = 0; i < t.round_trip.size() && i < t.critical_compute.size(); ++i)
      messaging += std::max(0.0, t.round_trip[i] - t.critical_compute[i]);
    times.critical.push_back(c);
    times.critical_cpu.push_back(cc);
    times.round_trip.push_back(rt);
    times.coordinator.push_back(t.reference_time + t.coordinator_time);
    times.path.push_back(cc + t.reference_time + t.coordinator_time + messaging);
  }
  return times;
}

void RunReport::write_tick_time(std::ostream& o, const TickTimes& times) const {
  const std::size_t n = rows_.size();
  const Stats tick = stats_of(times.tick);
  o << "tick time    ";
  if (tick.count == 0) {
    o << "none logged (no MPC_TIMING)\n";
  } else {
    o << ms_dist(tick) << ", mean " << ms(tick.mean) << " (" << tick.count << " ticks)\n";
  }
  o << "over budget  " << times.over << " of " << n << " ticks";
  if (n > 0) o << " (" << fmt("%.1f", 100.0 * static_cast<double>(times.over) / n) << " %)";
  o << " with tick_time > " << ms(budget());
  if (times.over > 0) o << "; worst " << ms(times.worst_over);
  o << "\n";
}

void RunReport::write_solve_times(std::ostream& o) const {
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
    const Stats tick_d = stats_of(per_tick), call_d = stats_of(calls), busy_d = stats_of(busy);
    o << "solve time   " << name
      << " per tick (MPC_TIMING, summed over the ADMM iterations): " << ms_dist(tick_d) << " ("
      << tick_d.count << " ticks)\n";
    o << "             " << name << " per Ipopt call (SUBSYSTEM_SOLUTION_" << name
      << "): " << ms_dist(call_d) << " (" << call_d.count << " calls, " << unusable
      << " unusable)\n";
    o << "             " << name
      << " busy per tick (receive to send in the solver): " << ms_dist(busy_d) << "\n";
  }
}

void RunReport::write_critical_path(std::ostream& o, const TickTimes& times) const {
  o << "critical     slowest subsystem's compute, summed over the ADMM iterations of a tick: "
    << ms_dist(stats_of(times.critical)) << "\n";
  o << "             the same in CPU time (without waiting for a core): "
    << ms_dist(stats_of(times.critical_cpu)) << "\n";
  o << "path         one core per subsystem: CPU critical + coordinator + messaging (round trip - "
       "wall critical), per tick: "
    << ms_dist(stats_of(times.path)) << "\n";
  o << "coordinator  references + ADMM updates per tick: " << ms_dist(stats_of(times.coordinator))
    << "\n";
  o << "round trip   publish the iterates .. last answer, summed per tick: "
    << ms_dist(stats_of(times.round_trip)) << "\n";
}

void RunReport::write_dispatch(std::ostream& o) const {
  const DispatchOverlap d = dispatch_overlap(run_);
  if (d.iterations == 0) return;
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

void RunReport::write_admm(std::ostream& o, const RunSummary& summary) const {
  std::vector<double> iterations;
  std::size_t several = 0;
  for (const auto& r : rows_) {
    if (!r.status) continue;
    iterations.push_back(r.status->iteration);
    several += r.status->iteration > 1 ? 1 : 0;
  }
  const Stats it = stats_of(iterations);
  o << "ADMM         iterations per tick: mean " << fmt("%.2f", it.mean) << ", median "
    << fmt("%.0f", it.median) << ", p90 " << fmt("%.0f", it.p90) << ", max " << fmt("%.0f", it.max)
    << " (" << it.count << " ticks with a status; " << several << " with more than one iteration; "
    << status_several_ << " with several ADMM_STATUS)\n";
  o << "             stop: converged " << summary.stop_reasons[0] << ", iteration_cap "
    << summary.stop_reasons[1] << ", time_budget " << summary.stop_reasons[2] << ", solver_timeout "
    << summary.stop_reasons[3] << ", solver_failed " << summary.stop_reasons[4] << "\n";
}

void RunReport::write_residuals(std::ostream& o) const {
  std::vector<double> primal_last, dual_last, primal_all, dual_all;
  for (const auto& r : rows_) {
    if (!r.status) continue;
    if (!r.status->primal_residual.empty()) primal_last.push_back(r.status->primal_residual.back());
    if (!r.status->dual_residual.empty()) dual_last.push_back(r.status->dual_residual.back());
  }
  for (const auto& logged : run_.admm_status) {
    for (const double x : logged.msg.primal_residual) primal_all.push_back(x);
    for (const double x : logged.msg.dual_residual) dual_all.push_back(x);
  }
  const Stats pl = stats_of(primal_last), dl = stats_of(dual_last);
  const Stats pa = stats_of(primal_all), da = stats_of(dual_all);
  o << "residuals    primal, last iteration of each tick: " << sci_dist(pl) << " (" << pl.count
    << " ticks)\n";
  o << "             dual, last iteration of each tick:   " << sci_dist(dl) << " (" << dl.count
    << " ticks)\n";
  o << "             primal, every iteration: " << sci_dist(pa) << "; dual: " << sci_dist(da)
    << " (" << pa.count << " iterations)\n";
  if (pa.count > 0 && pa.max == 0 && da.max == 0) {
    o << "             (all zero: a single subsystem has nothing to agree on)\n";
  }
}

// Tracking.

void RunReport::write_tracking(std::ostream& o) const {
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
}

// Consensus and end effector.

void RunReport::write_horizon(std::ostream& o, const RunSummary& summary) const {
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
}

void RunReport::write_end_effector(std::ostream& o) const {
  o << "end effector ";
  if (!ee_note_.empty()) {
    o << "error to its target: " << ee_note_ << "\n";
    return;
  }
  const Stats e = stats_of(ee_errors_);
  o << ee_frame_
    << " to its reference (each tick's, in the trunk frame or, for a world-frame "
       "target, the world; the config's ("
    << fmt("%.3f", ee_target_[0]) << ", " << fmt("%.3f", ee_target_[1]) << ", "
    << fmt("%.3f", ee_target_[2]) << ") m): ";
  if (e.count == 0) {
    o << "none (no robot state";
  } else {
    double sum = 0;
    std::size_t n = 0;
    for (double x : ee_errors_) {
      if (std::isfinite(x)) sum += x * x, ++n;
    }
    o << "median " << fmt("%.4f", e.median) << " m, RMS " << fmt("%.4f", std::sqrt(sum / n))
      << " m, p90 " << fmt("%.4f", e.p90) << " m, max " << fmt("%.4f", e.max) << " m (" << e.count
      << " robot states";
  }
  if (std::isfinite(ee_from_)) {
    o << " from sim time " << fmt("%.3f", ee_from_) << " s, after the stand phase"
      << (run_.active_commands.empty() ? "" : " and 2 s after the last command");
  } else {
    o << ", every phase: no stand phase seen";
  }
  if (ee_mismatched_ > 0) {
    o << "; " << ee_mismatched_ << " of " << ee_states_
      << " states have another joint count than the model";
  }
  o << ")\n";
}

void RunReport::write_walked_and_falls(std::ostream& o, const RunSummary& summary) const {
  o << "walked       forward " << fmt("%.2f", summary.forward_distance) << " m, mean speed "
    << fmt("%.3f", summary.mean_forward_speed) << " m/s over sim time "
    << fmt("%.3f", summary.sim_time_start) << " .. " << fmt("%.3f", summary.sim_time_end) << " s\n";
  o << "falls        " << summary.falls;
  if (summary.falls > 0) o << " (first at t = " << fmt("%.3f", summary.first_fall_time) << " s)";
  o << "; lowest trunk " << fmt("%.3f", summary.min_height) << " m, max |roll| "
    << fmt("%.1f", summary.max_abs_roll) << " deg, max |pitch| "
    << fmt("%.1f", summary.max_abs_pitch) << " deg\n";
}

// ---- the CSV files -----------------------------------------------------------------------------

void RunReport::write_ticks_csv(std::ostream& out) const {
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

void RunReport::write_residuals_csv(std::ostream& out) const {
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

void RunReport::write_solves_csv(std::ostream& out) const {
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

void RunReport::write_files(const std::string& dir) const {
  make_dirs(dir);
  write_file(dir + "/report.txt", [&](std::ostream& o) { write_text(o); });
  write_file(dir + "/ticks.csv", [&](std::ostream& o) { write_ticks_csv(o); });
  write_file(dir + "/residuals.csv", [&](std::ostream& o) { write_residuals_csv(o); });
  write_file(dir + "/solves.csv", [&](std::ostream& o) { write_solves_csv(o); });
  const std::string summary_json = dir + "/summary.json";
  struct stat st {};
  const bool json = ::stat(summary_json.c_str(), &st) == 0;
  if (json && two_foot_.commanded)
    add_to_json_file(summary_json, two_foot_json_lines(two_foot_), "two_foot_");
  if (spirals_.empty()) return;
  write_file(dir + "/end_effector_spiral.csv",
             [&](std::ostream& o) { write_spiral_csv(o, spiral_samples_); });
  if (json) {
    add_to_json_file(summary_json, spiral_json_lines(spirals_, summarize(run_, fall_).falls),
                     "end_effector_spiral");
  }
}

int run_report(const ReportCommand& c, std::ostream& err) {
  control::FallRule fall;
  try {
    fall = control::parse_fall_rule(c.fall_rule);
  } catch (const std::invalid_argument& e) {
    err << "concord_log_report: --fall-rule: " << e.what() << "\n";
    return 2;
  }
  if (c.mpc_rate_given && !(c.mpc_rate > 0)) {
    err << "concord_log_report: --mpc-rate " << c.mpc_rate << ": must be a rate in Hz > 0\n";
    return 2;
  }
  try {
    LoadOptions options;
    options.keep_iterates = true;  // the stage-0 references
    options.run_id = c.run_id;
    EndEffector ee(c.config_path);  // before the log: a bad config fails fast
    FeetKinematics feet(c.config_path);
    const RunLog run = load_run(c.log_path, options);
    RunReport(run, c.mpc_rate, ee, feet, fall).write_files(c.out_dir);
  } catch (const std::exception& e) {
    err << "concord_log_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace concord::analysis

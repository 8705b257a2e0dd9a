#include "simulator/simulator_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "common/control/smoothstep.hpp"

namespace concord::simulator {

namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof(buffer), fmt, args);
  va_end(args);
  return buffer;
}

void check_option(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

SafeStopOptions safe_stop_options(const config::SafeStopConfig& config,
                                  const std::vector<std::string>& joints,
                                  const Eigen::VectorXd& stand) {
  SafeStopOptions o;
  o.stand = stand;
  o.rest = stand;
  for (std::size_t j = 0; j < joints.size() && j < static_cast<std::size_t>(stand.size()); ++j) {
    const auto it = config.rest_joints.find(joints[j]);
    if (it != config.rest_joints.end()) o.rest[static_cast<Eigen::Index>(j)] = it->second;
  }
  o.stand_time = config.stand_time;
  o.lower_time = config.lower_time;
  o.kp = config.kp;
  o.kd = config.kd;
  return o;
}

const char* to_string(Clock clock) { return clock == Clock::kLockstep ? "lockstep" : "realtime"; }

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::kHold:
      return "hold";
    case Mode::kCommand:
      return "command";
    case Mode::kDamping:
      return "damping";
    case Mode::kSafeStop:
      return "safe stop";
  }
  return "?";
}

SimulatorCore::SimulatorCore(MujocoPlant& plant, const SimulatorOptions& options, Output output)
    : plant_(plant), options_(options), output_(std::move(output)) {
  check_option(std::isfinite(options_.rate) && options_.rate > 0,
               format("--rate %g: must be a positive number of Hz", options_.rate));
  check_option(std::isfinite(options_.duration) && options_.duration >= 0,
               format("--duration %g: must be >= 0 s (0: until stopped)", options_.duration));
  check_option(std::isfinite(options_.real_time_factor) && options_.real_time_factor > 0,
               format("--real-time-factor %g: must be > 0", options_.real_time_factor));
  check_option(std::isfinite(options_.deadline) && options_.deadline > 0,
               format("--deadline %g: must be > 0 s", options_.deadline));
  const SafeStopOptions& ss = options_.safe_stop;
  check_option(std::isfinite(ss.stand_time) && ss.stand_time >= 0 && std::isfinite(ss.lower_time) &&
                   ss.lower_time >= 0 && std::isfinite(ss.kp) && ss.kp >= 0 &&
                   std::isfinite(ss.kd) && ss.kd >= 0,
               "safe stop: times and gains must be finite and >= 0");
  check_option(std::isfinite(options_.hold_kp) && options_.hold_kp >= 0,
               format("--hold-kp %g: must be >= 0 N m/rad", options_.hold_kp));
  check_option(std::isfinite(options_.hold_kd) && options_.hold_kd >= 0,
               format("--hold-kd %g: must be >= 0 N m s/rad", options_.hold_kd));
  check_option(std::isfinite(options_.republish_period) && options_.republish_period > 0,
               format("republish period %g: must be > 0 s", options_.republish_period));
  check_option(std::isfinite(options_.command_timeout) && options_.command_timeout > 0,
               format("--command-timeout %g: must be > 0 s", options_.command_timeout));
  check_option(std::isfinite(options_.progress_period) && options_.progress_period > 0,
               format("progress period %g: must be > 0 s", options_.progress_period));
  const double dt = plant_.timestep();
  const double ratio = 1.0 / (options_.rate * dt);
  substeps_ = static_cast<int>(std::lround(ratio));
  check_option(substeps_ >= 1 && std::abs(ratio - substeps_) < 1e-6 * ratio,
               format("--rate %g: the control period must be a whole number of the scene's "
                      "timesteps (%g s)",
                      options_.rate, dt));
  check_option(options_.latency_ticks >= 0,
               format("--latency-ticks %d: must be >= 0", options_.latency_ticks));
  try {
    plant_.apply_mismatch(options_.mismatch);
  } catch (const std::invalid_argument& e) {
    check_option(false, e.what());
  }
  plant_.set_hold_gains(options_.hold_kp, options_.hold_kd);
  plant_.reset("stand");
  if (options_.perturbation_seed != 0)
    plant_.perturb(options_.perturbation_seed, 0.03, 0.005, 1.0 * M_PI / 180);
  const PlantMismatch& x = options_.mismatch;
  if (x.any() || options_.latency_ticks > 0 || options_.perturbation_seed != 0) {
    event(format(
        "the plant differs from the controller's model: trunk mass x %g, payload %g kg "
        "at (%g, %g, %g) m, friction %s, commands %d tick(s) late, perturbation seed %u; "
        "robot mass %.3f kg",
        x.trunk_mass_scale, x.payload_mass, x.payload_position[0], x.payload_position[1],
        x.payload_position[2], x.friction > 0 ? format("%g", x.friction).c_str() : "the scene's",
        options_.latency_ticks, options_.perturbation_seed, plant_.total_mass()));
  }
  const int nj = plant_.num_joints();
  safe_stand_ = ss.stand.size() ? ss.stand : Eigen::VectorXd(plant_.state().q.tail(nj));
  safe_rest_ = ss.rest.size() ? ss.rest : safe_stand_;
  check_option(safe_stand_.size() == nj && safe_rest_.size() == nj && safe_stand_.allFinite() &&
                   safe_rest_.allFinite(),
               format("safe stop: the stand and rest postures must have %d finite entries", nj));
  safe_command_.tau_ff.setZero(nj);
  safe_command_.v_des.setZero(nj);
  safe_command_.kp.setConstant(nj, ss.kp);
  safe_command_.kd.setConstant(nj, ss.kd);
  safe_command_.q_des = safe_stand_;
  next_progress_step_ = std::max<std::int64_t>(1, std::llround(options_.progress_period / dt));
  is_fallen_ = fallen(state(), options_.fall);
}

bool SimulatorCore::finished() const {
  return options_.duration > 0 && sim_time() >= options_.duration - 0.5 * plant_.timestep();
}

PlantState SimulatorCore::state() const {
  PlantState s = plant_.state();
  s.time = sim_time();
  s.mode = mode_;
  s.command_age = command_tick_ >= 0 ? static_cast<int>(tick() - command_tick_) : -1;
  return s;
}

bool SimulatorCore::at_rest() const {
  const SafeStopOptions& ss = options_.safe_stop;
  return in_safe_stop() && sim_time() - safe_start_ >= ss.stand_time + ss.lower_time;
}

void SimulatorCore::health(control::HealthKind kind, const std::string& subject,
                           const std::string& detail) const {
  if (output_.health) output_.health({kind, subject, detail});
}

void SimulatorCore::info(const std::string& line) const {
  if (output_.info) output_.info(line);
}

void SimulatorCore::event(const std::string& line) const {
  if (output_.event) output_.event("concord_simulator: " + line);
}

void SimulatorCore::apply(const JointCommand& command, double wall_time, std::int64_t tick) {
  if (in_safe_stop()) {
    drop(Drop::kIgnored, "the safe stop is on; only a reset ends it");
    return;
  }
  have_command_ = true;
  last_command_wall_ = wall_time;
  if (command.safe_stop) {
    safe_stop("commanded by the controller");
    return;
  }
  ++stats_.applied;
  if (options_.latency_ticks > 0) {  // the command of latency_ticks ticks ago, if there was one
    delayed_.push_back(command);
    if (static_cast<int>(delayed_.size()) <= options_.latency_ticks) return;
    plant_.set_command(delayed_.front());
    mode_ = delayed_.front().damping ? Mode::kDamping : Mode::kCommand;
    delayed_.pop_front();
    command_tick_ = tick >= 0 ? tick - options_.latency_ticks : -1;
    return;
  }
  plant_.set_command(command);
  mode_ = command.damping ? Mode::kDamping : Mode::kCommand;
  command_tick_ = tick;
}

void SimulatorCore::safe_stop(const std::string& why) {
  if (in_safe_stop()) return;
  mode_ = Mode::kSafeStop;
  safe_start_ = sim_time();
  safe_from_ = plant_.state().q.tail(plant_.num_joints());
  set_safe_stop_command(0);
  ++stats_.safe_stops;
  stats_.safe_stop_time = safe_start_;
  event(format("safe stop at t = %.3f s (%s): lowering the robot onto its belly", sim_time(),
               why.c_str()));
  health(control::HealthKind::kSafeStop, "simulator", why);
}

void SimulatorCore::set_safe_stop_command(double elapsed) {
  // Two smooth (C1) blends: from the posture at the start to the standing one, then to the rest.
  const SafeStopOptions& ss = options_.safe_stop;
  if (elapsed < ss.stand_time) {
    const double a = control::smoothstep(elapsed / ss.stand_time);
    safe_command_.q_des = safe_from_ + a * (safe_stand_ - safe_from_);
  } else {
    const double a =
        ss.lower_time > 0 ? control::smoothstep((elapsed - ss.stand_time) / ss.lower_time) : 1.0;
    safe_command_.q_des = safe_stand_ + a * (safe_rest_ - safe_stand_);
  }
  plant_.set_command(safe_command_);
}

void SimulatorCore::drop(Drop reason, const std::string& why) {
  bool* told = nullptr;
  const char* kind = "";
  switch (reason) {
    case Drop::kInvalid:
      ++stats_.invalid;
      told = &told_invalid_;
      kind = "invalid";
      break;
    case Drop::kStale:
      ++stats_.stale;
      told = &told_stale_;
      kind = "stale";
      break;
    case Drop::kMismatched:
      ++stats_.mismatched;
      told = &told_mismatched_;
      kind = "mismatched";
      break;
    case Drop::kIgnored:
      ++stats_.ignored;
      told = &told_ignored_;
      kind = "ignored";
      break;
    case Drop::kForeign:
      ++stats_.foreign;
      told = &told_foreign_;
      kind = "foreign";
      break;
  }
  if (!*told) {
    *told = true;
    event(
        format("dropped %s %s joint command at t = %.3f s (%s); further ones are counted in "
               "the summary",
               reason == Drop::kInvalid || reason == Drop::kIgnored ? "an" : "a", kind, sim_time(),
               why.c_str()));
  }
}

void SimulatorCore::drop_control(const std::string& why) {
  ++stats_.controls_dropped;
  if (!told_control_) {
    told_control_ = true;
    event(
        format("dropped a sim_control_t at t = %.3f s (%s); further ones are counted in the "
               "summary",
               sim_time(), why.c_str()));
  }
}

void SimulatorCore::check_deadline(double wall_time) {
  if (!have_command_ || in_safe_stop()) return;
  const double age = wall_time - last_command_wall_;
  if (age <= options_.deadline) return;
  ++stats_.watchdog_trips;
  const std::string why = format("no joint command for %.0f ms", 1e3 * age);
  health(control::HealthKind::kPeerSilent, "coordinator", why);
  safe_stop(why);
}

void SimulatorCore::reset(const std::string& keyframe) {
  const std::string key = keyframe.empty() ? "stand" : keyframe;
  plant_.reset(key);  // throws on an unknown keyframe, before changing anything
  mode_ = Mode::kHold;
  have_command_ = false;
  delayed_.clear();
  command_tick_ = -1;
  is_fallen_ = fallen(state(), options_.fall);
  ++stats_.resets;
  ++stats_.controls;
  event(format("reset to keyframe '%s' at t = %.3f s (tick %lld)", key.c_str(), sim_time(),
               static_cast<long long>(tick())));
}

void SimulatorCore::push(const Eigen::Vector3d& force, double duration) {
  plant_.push(force, duration);
  ++stats_.pushes;
  ++stats_.controls;
  event(format("push (%.1f, %.1f, %.1f) N for %.3f s at t = %.3f s", force[0], force[1], force[2],
               duration, sim_time()));
}

bool SimulatorCore::step() {
  if (mode_ == Mode::kSafeStop) set_safe_stop_command(sim_time() - safe_start_);
  plant_.step(1);
  ++steps_;
  if (mode_ == Mode::kDamping) stats_.damping_time += plant_.timestep();
  if (steps_ % substeps_ != 0) return false;
  end_of_tick();
  return true;
}

void SimulatorCore::advance_tick() {
  for (int i = 0; i < substeps_; ++i) step();
}

void SimulatorCore::end_of_tick() {
  ++stats_.ticks;
  const PlantState s = state();
  if (s.floor_contacts != floor_contacts_) {
    floor_contacts_ = s.floor_contacts;
    std::string geoms;
    for (const std::string& g : floor_contacts_) geoms += (geoms.empty() ? "" : " ") + g;
    health(control::HealthKind::kFloorContact, geoms,
           geoms.empty() ? "only the feet touch the floor" : "on the floor: " + geoms);
  }
  const bool now_fallen = fallen(s, options_.fall);
  if (now_fallen && !is_fallen_) {
    ++stats_.falls;
    double roll = 0, pitch = 0;
    control::roll_pitch(s.q[3], s.q[4], s.q[5], s.q[6], roll, pitch);
    roll = control::sideways_tilt(s.q[3], s.q[4], s.q[5], s.q[6]);  // the rule's roll
    const std::string what = format("trunk z %.3f m, roll %.0f deg, pitch %.0f deg", s.q[2],
                                    roll * 180.0 / M_PI, pitch * 180.0 / M_PI);
    event(format("the robot fell at t = %.3f s (%s)", sim_time(), what.c_str()));
    health(control::HealthKind::kFall, "robot", what);
  }
  is_fallen_ = now_fallen;
  if (steps_ >= next_progress_step_) {
    next_progress_step_ +=
        std::max<std::int64_t>(1, std::llround(options_.progress_period / plant_.timestep()));
    if (!options_.quiet) info(progress_line());
  }
}

std::string SimulatorCore::progress_line() const {
  const PlantState s = plant_.state();
  return format("t %.3f s  base %.3f %.3f %.3f  tick %lld  mode %s", sim_time(), s.q[0], s.q[1],
                s.q[2], static_cast<long long>(tick()), to_string(mode_));
}

std::string SimulatorCore::summary_line() const {
  const Statistics& st = stats_;
  return format(
      "summary: ticks %lld, simulated %.3f s, commands applied %llu, dropped %llu (invalid %llu, "
      "stale %llu, mismatched %llu, ignored %llu, foreign %llu), damping %.3f s, safe stops %d, "
      "falls %d, resets %llu, pushes %llu, sim_control dropped %llu",
      static_cast<long long>(st.ticks), sim_time(), static_cast<unsigned long long>(st.applied),
      static_cast<unsigned long long>(st.dropped()), static_cast<unsigned long long>(st.invalid),
      static_cast<unsigned long long>(st.stale), static_cast<unsigned long long>(st.mismatched),
      static_cast<unsigned long long>(st.ignored), static_cast<unsigned long long>(st.foreign),
      st.damping_time, st.safe_stops, st.falls, static_cast<unsigned long long>(st.resets),
      static_cast<unsigned long long>(st.pushes),
      static_cast<unsigned long long>(st.controls_dropped));
}

}  // namespace concord::simulator

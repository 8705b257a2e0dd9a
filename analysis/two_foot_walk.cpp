#include "analysis/two_foot_walk.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

#include "analysis/text.hpp"
#include "common/config/config.hpp"
#include "common/control/fall.hpp"
#include "common/rbd/algorithms.hpp"
#include "common/rbd/model.hpp"
#include "concord/lcm/validate.hpp"

namespace concord::analysis {

namespace {

using text::fmt;

bool two_foot_gait(const std::string& gait) {
  const auto g = control::kGaitNames.parse(gait);
  return g && control::on_two_feet(*g);
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

}  // namespace

struct FeetKinematics::Impl {
  concord::rbd::Model model;
  std::unique_ptr<concord::rbd::Data> data;
  std::vector<std::string> names;
  std::vector<int> frames;
  double radius = 0;
};

FeetKinematics::FeetKinematics(const std::string& config_path) {
  if (config_path.empty()) return;
  const concord::config::Config cfg = concord::config::load(config_path);
  impl_ = std::make_unique<Impl>();
  concord::rbd::ModelOptions options;
  options.required_frames = cfg.robot.feet;
  impl_->model = concord::rbd::build_model(cfg.robot.urdf, options);
  impl_->data = std::make_unique<concord::rbd::Data>(impl_->model);
  impl_->names = cfg.robot.feet;
  for (const auto& f : cfg.robot.feet) impl_->frames.push_back(impl_->model.frame_id(f));
  impl_->radius = cfg.robot.foot_radius;
}

FeetKinematics::~FeetKinematics() = default;

bool FeetKinematics::enabled() const { return impl_ != nullptr; }

const std::vector<std::string>& FeetKinematics::names() const {
  static const std::vector<std::string> none;
  return impl_ ? impl_->names : none;
}

bool state_configuration(const concord::robot_state_t& s, int num_joints,
                         concord::rbd::VectorX& q) {
  if (s.num_joints != num_joints || s.q.size() != static_cast<std::size_t>(num_joints))
    return false;
  q.resize(7 + num_joints);
  for (int i = 0; i < 3; ++i) q[i] = s.base_position[i];
  double n = 0;
  for (int i = 0; i < 4; ++i) n += s.base_quaternion[i] * s.base_quaternion[i];
  n = std::sqrt(n);
  if (!(n > 0) || !std::isfinite(n)) return false;
  for (int i = 0; i < 4; ++i) q[3 + i] = s.base_quaternion[i] / n;
  for (int i = 0; i < num_joints; ++i) q[7 + i] = s.q[static_cast<std::size_t>(i)];
  return q.allFinite();
}

bool FeetKinematics::heights(const concord::robot_state_t& s, std::vector<double>& z,
                             std::vector<double>& x) {
  concord::rbd::VectorX q;
  if (!impl_ || !state_configuration(s, impl_->model.num_joints(), q)) return false;
  concord::rbd::forward_kinematics(impl_->model, *impl_->data, q);
  z.clear();
  x.clear();
  for (int f : impl_->frames) {
    concord::rbd::Matrix3 R;
    concord::rbd::Vector3 p;
    concord::rbd::frame_placement(impl_->model, *impl_->data, f, R, p);
    z.push_back(p.z() - impl_->radius);
    x.push_back(p.x());
  }
  return true;
}

TwoFootScore score_two_foot_walk(const RunLog& run, FeetKinematics& feet) {
  TwoFootScore s;
  for (const auto& logged : run.active_commands) s.commanded |= two_foot_gait(logged.msg.gait);
  if (!s.commanded || !feet.enabled()) return s;
  const std::vector<std::string>& names = feet.names();
  std::vector<int> front, hind;
  for (std::size_t i = 0; i < names.size(); ++i)
    (names[i].front() == 'F' ? front : hind).push_back(static_cast<int>(i));
  for (int i : hind) s.hind_feet.push_back(names[static_cast<std::size_t>(i)]);

  // The valid robot states in time order, each with its feet (the first of each sim time).
  struct Sample {
    const concord::robot_state_t* state;
    std::vector<double> z, x;
  };
  std::vector<Sample> samples;
  for (const auto& logged : run.robot_states) {
    const auto& st = logged.msg;
    if (concord::lcmutil::find_error(st, -1)) continue;
    if (!samples.empty() && !(st.sim_time > samples.back().state->sim_time)) continue;
    if (st.num_feet != static_cast<int>(names.size())) continue;
    Sample x{&st, {}, {}};
    if (!feet.heights(st, x.z, x.x)) continue;
    samples.push_back(std::move(x));
  }
  s.states = samples.size();
  if (samples.empty()) return s;

  // The longest run of states with both front feet out of contact and above 0.10 m.
  auto up = [&](const Sample& x) {
    return std::all_of(front.begin(), front.end(), [&](int f) {
      return !x.state->contact[static_cast<std::size_t>(f)] &&
             x.z[static_cast<std::size_t>(f)] > kTwoFootFrontHeight;
    });
  };
  std::size_t best_first = 0, best_last = 0;
  bool found = false;
  for (std::size_t i = 0; i < samples.size();) {
    if (!up(samples[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < samples.size() && up(samples[j + 1])) ++j;
    const double length = samples[j].state->sim_time - samples[i].state->sim_time;
    if (!found || length > s.window) {
      found = true;
      s.window = length;
      best_first = i;
      best_last = j;
    }
    i = j + 1;
  }
  for (const Sample& x : samples) {
    const auto* st = x.state;
    s.feet_only = s.feet_only && st->floor_contact == concord::robot_state_t::FLOOR_FEET_ONLY;
    const double* q = st->base_quaternion;
    const double roll = control::sideways_tilt(q[0], q[1], q[2], q[3]);  // the fall rule's roll
    s.max_roll_deg = std::max(s.max_roll_deg, std::abs(roll) * 180.0 / M_PI);
  }
  if (found) {
    const Sample& a = samples[best_first];
    const Sample& b = samples[best_last];
    s.window_start = a.state->sim_time;
    s.window_end = b.state->sim_time;
    s.forward = b.state->base_position[0] - a.state->base_position[0];
    s.only_hind_feet = true;
    for (std::size_t i = best_first; i <= best_last; ++i) {
      s.only_hind_feet = s.only_hind_feet &&
                         samples[i].state->floor_contact == concord::robot_state_t::FLOOR_FEET_ONLY;
    }
    // Steps: each flight of a hind foot that starts and ends inside the window.
    for (int f : hind) {
      const auto k = static_cast<std::size_t>(f);
      int steps = 0;
      double advance_sum = 0;
      for (std::size_t i = best_first + 1; i <= best_last; ++i) {
        if (samples[i].state->contact[k] || !samples[i - 1].state->contact[k]) continue;
        const double takeoff_x = samples[i - 1].x[k], takeoff_time = samples[i - 1].state->sim_time;
        double lift = 0;
        std::size_t j = i;
        for (; j <= best_last && !samples[j].state->contact[k]; ++j)
          lift = std::max(lift, samples[j].z[k]);
        if (j > best_last) break;  // still in the air when the window ends
        const double flight = samples[j].state->sim_time - takeoff_time;
        const double advance = samples[j].x[k] - takeoff_x;
        if (flight >= kStepMinFlight && lift >= kStepMinLift && advance >= kStepMinAdvance) {
          ++steps;
          advance_sum += advance;
        }
        i = j;
      }
      s.steps.push_back(steps);
      s.step_advance.push_back(steps > 0 ? advance_sum / steps : std::nan(""));
    }
  }
  // The last 0.5 s: all four feet down, the trunk at its standing height.
  const double end = samples.back().state->sim_time;
  s.four_feet_at_end = true;
  s.final_height_error = 0;
  for (auto it = samples.rbegin(); it != samples.rend(); ++it) {
    if (it->state->sim_time < end - kTwoFootFinalWindow) break;
    for (std::int8_t c : it->state->contact) s.four_feet_at_end = s.four_feet_at_end && c != 0;
    s.final_height_error =
        std::max(s.final_height_error, std::abs(it->state->base_position[2] - kTwoFootFinalHeight));
  }
  const bool steps_ok = !s.steps.empty() && std::all_of(s.steps.begin(), s.steps.end(), [](int n) {
    return n >= kTwoFootMinSteps;
  });
  s.pass = found && s.window >= kTwoFootMinWindow && s.only_hind_feet &&
           s.forward >= kTwoFootMinForward && steps_ok && s.feet_only &&
           s.max_roll_deg <= kTwoFootMaxRoll && s.four_feet_at_end &&
           s.final_height_error <= kTwoFootFinalTolerance;
  return s;
}

void write_two_foot_text(std::ostream& o, const TwoFootScore& s) {
  if (!s.commanded) return;
  o << "two feet     two-foot walk (docs/motions.md): ";
  if (std::isnan(s.window_start)) {
    o << "the front feet were never both up (out of contact, above "
      << fmt("%.2f", kTwoFootFrontHeight) << " m) in " << s.states << " robot states\n";
  } else {
    o << "window " << fmt("%.2f", s.window) << " s (" << fmt("%.2f", s.window_start) << " to "
      << fmt("%.2f", s.window_end) << " s; at least " << fmt("%.0f", kTwoFootMinWindow) << "), "
      << (s.only_hind_feet ? "only the hind feet down" : "something else touched")
      << ", trunk forward " << fmt("%.3f", s.forward) << " m (at least "
      << fmt("%.1f", kTwoFootMinForward) << ")\n";
    o << "             steps in it (at least " << kTwoFootMinSteps << " each):";
    for (std::size_t i = 0; i < s.steps.size(); ++i) {
      o << " " << s.hind_feet[i] << " " << s.steps[i];
      if (s.steps[i] > 0) o << " (mean advance " << fmt("%.3f", s.step_advance[i]) << " m)";
    }
    o << "\n";
  }
  o << "             "
    << (s.feet_only ? "nothing but the feet touched the floor"
                    : "a link or the trunk touched the floor")
    << ", max |roll| " << fmt("%.1f", s.max_roll_deg) << " deg; last "
    << fmt("%.1f", kTwoFootFinalWindow)
    << " s: " << (s.four_feet_at_end ? "four feet down" : "not all four feet down")
    << ", trunk within " << fmt("%.3f", s.final_height_error) << " m of "
    << fmt("%.4f", kTwoFootFinalHeight) << "; " << (s.pass ? "pass" : "miss") << "\n";
}

std::vector<std::string> two_foot_json_lines(const TwoFootScore& s) {
  std::vector<std::string> lines;
  auto add = [&](const std::string& key, const std::string& value) {
    lines.push_back("  \"two_foot_" + key + "\": " + value);
  };
  add("window_s", json_number(s.window));
  add("window_start_s", json_number(s.window_start));
  add("only_hind_feet", s.only_hind_feet ? "true" : "false");
  add("forward_m", json_number(s.forward));
  for (std::size_t i = 0; i < s.steps.size(); ++i)
    add("steps_" + s.hind_feet[i], std::to_string(s.steps[i]));
  add("feet_only", s.feet_only ? "true" : "false");
  add("max_roll_deg", json_number(s.max_roll_deg));
  add("four_feet_at_end", s.four_feet_at_end ? "true" : "false");
  add("final_height_error_m", json_number(s.final_height_error));
  add("pass", s.pass ? "true" : "false");
  return lines;
}

}  // namespace concord::analysis

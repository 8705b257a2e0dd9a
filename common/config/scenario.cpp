#include "common/config/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "common/config/yaml_include.hpp"

namespace concord::config {
namespace {

double number(const YAML::Node& n, const std::string& file, const std::string& key,
              double fallback) {
  if (!n[key]) return fallback;
  try {
    return n[key].as<double>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(file + ": " + key + ": expected a number, got '" + n[key].Scalar() +
                             "'");
  }
}

/// The `commands` timeline (see Scenario::commands), or the stand-then-trot default.
std::vector<control::TimedCommand> command_timeline(const YAML::Node& root, const std::string& path,
                                                    double stand, double speed) {
  std::vector<control::TimedCommand> out;
  const YAML::Node list = root["commands"];
  if (!list) {
    out.push_back({0.0, {}});
    out.back().command.source = "scenario";
    out.push_back(out.back());
    out.back().t = stand;
    out.back().command.forward = speed;
    return out;
  }
  if (!list.IsSequence() || list.size() == 0)
    throw std::runtime_error(path + ": commands: expected a non-empty list of {t: s, ...}");
  control::MotionCommand c;
  c.source = "scenario";
  double last_t = -1;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string f = path + ": commands[" + std::to_string(i) + "]";
    if (!e.IsMap() || !e["t"]) throw std::runtime_error(f + ": expected a map with t");
    for (const auto& kv : e) {
      static const char* const known[] = {"t",    "forward", "lateral", "yaw_rate", "trunk_height",
                                          "roll", "pitch",   "stop",    "gait",     "end_effector"};
      const std::string key = kv.first.as<std::string>();
      if (std::find(std::begin(known), std::end(known), key) == std::end(known))
        throw std::runtime_error(f + ": unknown key '" + key + "'");
    }
    const double t = number(e, f, "t", 0);
    if (!(t > last_t)) throw std::runtime_error(f + ".t: times must increase from 0");
    last_t = t;
    c.forward = number(e, f, "forward", c.forward);
    c.lateral = number(e, f, "lateral", c.lateral);
    c.yaw_rate = number(e, f, "yaw_rate", c.yaw_rate);
    c.trunk_height = number(e, f, "trunk_height", c.trunk_height);
    c.roll = number(e, f, "roll", c.roll);
    c.pitch = number(e, f, "pitch", c.pitch);
    if (e["stop"]) c.stop = e["stop"].as<bool>();
    if (e["gait"]) {
      c.gait = e["gait"].as<std::string>();
      if (!control::is_gait(c.gait))
        throw std::runtime_error(f + ".gait: unknown gait '" + c.gait + "'");
    }
    if (const YAML::Node ee = e["end_effector"]) {  // {target: [x, y, z], trajectory, radius, ..}
      const std::string g = f + ".end_effector";
      if (!ee.IsMap()) throw std::runtime_error(g + ": expected {target, trajectory, ...}");
      if (const YAML::Node t3 = ee["target"]) {
        if (!t3.IsSequence() || t3.size() != 3)
          throw std::runtime_error(g + ".target: expected [x, y, z] in m (trunk frame)");
        for (int d = 0; d < 3; ++d) c.end_effector[d] = t3[d].as<double>();
      }
      c.end_effector_trajectory =
          ee["trajectory"] ? ee["trajectory"].as<std::string>() : std::string();
      if (!control::is_end_effector_trajectory(c.end_effector_trajectory))
        throw std::runtime_error(g + ".trajectory: unknown trajectory '" +
                                 c.end_effector_trajectory + "' (circle, triangular_spiral)");
      if (c.end_effector_trajectory == "triangular_spiral" && (ee["radius"] || ee["frequency"]))
        throw std::runtime_error(g +
                                 ": triangular_spiral has its own radius and timing "
                                 "(docs/motions.md); radius and frequency are the circle's");
      c.end_effector_radius = number(ee, g, "radius", 0);
      c.end_effector_frequency = number(ee, g, "frequency", 0);
      if (c.end_effector_radius < 0 || c.end_effector_frequency < 0)
        throw std::runtime_error(g + ": radius and frequency must be >= 0");
    }
    out.push_back({t, c});
  }
  return out;
}

}  // namespace

double AdmmConfig::wrench_weight_of(const std::string& subsystem) const {
  const auto it = subsystem_wrench_weight.find(subsystem);
  return it == subsystem_wrench_weight.end() ? wrench_weight : it->second;
}

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = load_with_includes(path, "scenario file", {"config"});
  Scenario s;
  s.source = path;
  s.name = std::filesystem::path(path).stem().string();
  if (!root["config"]) throw std::runtime_error(path + ": config: missing (the robot config file)");
  s.config_path = root["config"].as<std::string>();
  s.config = load(s.config_path);
  if (const YAML::Node g = root["gait"]) {  // a motion's own gait over the robot config's
    const std::string f = path + ": gait";
    GaitConfig& gait = s.config.gait;
    if (g["type"]) gait.type = g["type"].as<std::string>();
    if (!known_gait(gait.type))
      throw std::runtime_error(f + ".type: unknown gait '" + gait.type + "'");
    gait.frequency = number(g, f, "frequency", gait.frequency);
    gait.duty = number(g, f, "duty", gait.duty);
    gait.step_height = number(g, f, "step_height", gait.step_height);
    if (!(gait.frequency > 0) || !(gait.duty > 0 && gait.duty <= 1) || gait.step_height < 0)
      throw std::runtime_error(f + ": frequency > 0, duty in (0, 1], step_height >= 0");
  }
  if (!root["solvers"] || !root["solvers"].IsSequence() || root["solvers"].size() == 0) {
    throw std::runtime_error(path + ": solvers: expected a non-empty list of subsystem names");
  }
  for (const auto& n : root["solvers"]) {
    s.solvers.push_back(n.as<std::string>());
    s.config.subsystem(s.solvers.back());  // throws naming the known subsystems
  }
  s.stand = number(root, path, "stand", s.stand);
  s.duration = number(root, path, "duration", s.duration);
  if (!(s.duration > 0)) throw std::runtime_error(path + ": duration must be > 0 s");
  s.speed = number(root, path, "speed", s.speed);
  s.commands = command_timeline(root, path, s.stand, s.speed);
  if (const YAML::Node list = root["pushes"]) {
    if (!list.IsSequence()) throw std::runtime_error(path + ": pushes: expected a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string f = path + ": pushes[" + std::to_string(i) + "]";
      Push p;
      p.t = number(list[i], f, "t", -1);
      p.duration = number(list[i], f, "duration", 0);
      const YAML::Node force = list[i]["force"];
      if (!force || !force.IsSequence() || force.size() != 3)
        throw std::runtime_error(f + ".force: expected [x, y, z] in N (world frame)");
      for (int d = 0; d < 3; ++d) p.force[d] = force[d].as<double>();
      if (!(p.t >= 0) || !(p.duration > 0) || (!s.pushes.empty() && p.t <= s.pushes.back().t))
        throw std::runtime_error(f + ": t >= 0 (increasing) and duration > 0 expected");
      s.pushes.push_back(p);
    }
  }
  if (const YAML::Node l = root["command_limits"]) {
    const std::string f = path + ": command_limits";
    CommandLimits& c = s.command_limits;
    c.linear_acceleration = number(l, f, "linear_acceleration", 0);
    c.yaw_acceleration = number(l, f, "yaw_acceleration", 0);
    c.height_rate = number(l, f, "height_rate", 0);
    c.angle_rate = number(l, f, "angle_rate", 0);
    if (c.linear_acceleration < 0 || c.yaw_acceleration < 0 || c.height_rate < 0 ||
        c.angle_rate < 0)
      throw std::runtime_error(f + ": limits must be >= 0 (0: a step)");
  }
  if (const YAML::Node l = root["fall"]) {
    const std::string f = path + ": fall";
    control::FallRule& r = s.fall;
    r.min_height = number(l, f, "min_height", r.min_height);
    r.max_roll = number(l, f, "max_roll", r.max_roll);
    r.max_pitch = number(l, f, "max_pitch", r.max_pitch);
    try {
      control::check_fall_rule(r);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(f + ": " + e.what());
    }
  }
  s.mpc_rate = number(root, path, "mpc_rate", s.mpc_rate);
  s.solver_timeout = number(root, path, "solver_timeout", s.solver_timeout);
  s.startup_timeout = number(root, path, "startup_timeout", s.startup_timeout);
  if (!(s.mpc_rate > 0)) throw std::runtime_error(path + ": mpc_rate must be > 0");
  if (!(s.solver_timeout > 0)) throw std::runtime_error(path + ": solver_timeout must be > 0");
  s.resend_period = number(root, path, "resend_period", s.resend_period);
  s.plan_hold = number(root, path, "plan_hold", s.plan_hold);
  if (!(s.resend_period > 0)) throw std::runtime_error(path + ": resend_period must be > 0");
  if (!(s.plan_hold >= 0)) throw std::runtime_error(path + ": plan_hold must be >= 0");
  if (const YAML::Node a = root["admm"]) {
    AdmmConfig& c = s.admm;
    const std::string f = path + ": admm";
    c.max_iterations = static_cast<int>(number(a, f, "max_iterations", c.max_iterations));
    c.first_tick_iterations =
        static_cast<int>(number(a, f, "first_tick_iterations", c.first_tick_iterations));
    c.first_tick_ipopt_iterations = static_cast<int>(
        number(a, f, "first_tick_ipopt_iterations", c.first_tick_ipopt_iterations));
    c.ipopt_iterations = static_cast<int>(number(a, f, "ipopt_iterations", c.ipopt_iterations));
    c.rho = number(a, f, "rho", c.rho);
    c.sigma = number(a, f, "sigma", c.sigma);
    c.eps_abs = number(a, f, "eps_abs", c.eps_abs);
    c.eps_rel = number(a, f, "eps_rel", c.eps_rel);
    c.time_budget = number(a, f, "time_budget", c.time_budget);
    c.over_relaxation = number(a, f, "over_relaxation", c.over_relaxation);
    if (!(c.over_relaxation > 0 && c.over_relaxation < 2))
      throw std::runtime_error(f + ".over_relaxation must lie in (0, 2)");
    c.wrench_relaxation = number(a, f, "wrench_relaxation", c.wrench_relaxation);
    if (!(c.wrench_relaxation > 0 && c.wrench_relaxation <= 1))
      throw std::runtime_error(f + ".wrench_relaxation must lie in (0, 1]");
    c.wrench_weight = number(a, f, "wrench_weight", c.wrench_weight);
    if (!(c.wrench_weight > 0)) throw std::runtime_error(f + ".wrench_weight must be > 0");
    if (const YAML::Node m = a["subsystem_wrench_weight"]) {
      if (!m.IsMap()) {
        throw std::runtime_error(f + ".subsystem_wrench_weight: expected a map subsystem: weight");
      }
      for (const auto& kv : m) {
        const std::string name = kv.first.as<std::string>();
        const std::string key = f + ".subsystem_wrench_weight." + name;
        const double w = number(m, f + ".subsystem_wrench_weight", name, 0.0);
        if (!(w > 0)) throw std::runtime_error(key + " must be > 0");
        c.subsystem_wrench_weight[name] = w;
      }
    }
    if (const YAML::Node m = a["coupling"]) {
      const std::string v = m.as<std::string>();
      if (v == "formula") {
        c.coupling = AdmmConfig::Coupling::kFormula;
      } else if (v == "sharing") {
        c.coupling = AdmmConfig::Coupling::kSharing;
      } else {
        throw std::runtime_error(f + ".coupling is '" + v + "', expected formula or sharing");
      }
    }
    if (a["adaptive_rho"]) c.adaptive_rho = a["adaptive_rho"].as<bool>();
    if (a["shift_consensus_with_reference"]) {
      c.shift_consensus_with_reference = a["shift_consensus_with_reference"].as<bool>();
    }
    if (a["twist_weight"]) {
      if (!a["twist_weight"].IsSequence() || a["twist_weight"].size() != 6) {
        throw std::runtime_error(f + ".twist_weight: expected 6 numbers");
      }
      for (int i = 0; i < 6; ++i) c.twist_weight[i] = a["twist_weight"][i].as<double>();
    }
    if (c.max_iterations < 1 || c.first_tick_iterations < 1 || c.first_tick_ipopt_iterations < 1 ||
        c.ipopt_iterations < 1) {
      throw std::runtime_error(f + ": iteration counts must be >= 1");
    }
    if (c.rho < 0 || c.sigma < 0) throw std::runtime_error(f + ": rho and sigma must be >= 0");
  }
  for (const auto& kv : s.admm.subsystem_wrench_weight) {
    if (std::find(s.solvers.begin(), s.solvers.end(), kv.first) == s.solvers.end()) {
      throw std::runtime_error(path + ": admm.subsystem_wrench_weight." + kv.first +
                               ": not one of the scenario's solvers");
    }
  }
  if (s.solvers.size() > 1 && !(s.admm.rho > 0)) {
    throw std::runtime_error(path + ": admm.rho must be > 0 with more than one solver");
  }
  return s;
}

std::string scenario_file(const std::string& name_or_file, const std::string& scenario_dir) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(name_or_file)) return name_or_file;
  if (name_or_file.find('/') != std::string::npos || fs::path(name_or_file).extension() == ".yaml")
    throw std::invalid_argument("--scenario " + name_or_file + ": no such file");
  const std::string path = scenario_dir + "/" + name_or_file + ".yaml";
  if (!fs::is_regular_file(path))
    throw std::invalid_argument("--scenario " + name_or_file + ": no " + path);
  return path;
}

}  // namespace concord::config

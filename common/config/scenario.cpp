#include "common/config/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "common/config/reader.hpp"

namespace concord::config {
namespace {

/// The `commands` timeline (see Scenario::commands), or the stand-then-trot default.
std::vector<control::TimedCommand> command_timeline(const Reader& r, double stand, double speed) {
  std::vector<control::TimedCommand> out;
  const YAML::Node list = r.root()["commands"];
  if (!list) {
    out.push_back({0.0, {}});
    out.back().command.source = "scenario";
    out.push_back(out.back());
    out.back().t = stand;
    out.back().command.forward = speed;
    return out;
  }
  if (!list.IsSequence() || list.size() == 0)
    r.fail("commands", "expected a non-empty list of {t: s, ...}");
  control::MotionCommand c;
  c.source = "scenario";
  double last_t = -1;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string f = "commands[" + std::to_string(i) + "]";
    if (!e.IsMap() || !e["t"]) r.fail(f, "expected a map with t");
    r.keys(e, f,
           {"t", "forward", "lateral", "yaw_rate", "trunk_height", "roll", "pitch", "stop", "gait",
            "end_effector"});
    const double t = r.number(e, f, "t");
    if (!(t > last_t)) r.fail(f + ".t", "times must increase from 0");
    last_t = t;
    c.forward = r.number_or(e, f, "forward", c.forward);
    c.lateral = r.number_or(e, f, "lateral", c.lateral);
    c.yaw_rate = r.number_or(e, f, "yaw_rate", c.yaw_rate);
    c.trunk_height = r.number_or(e, f, "trunk_height", c.trunk_height);
    c.roll = r.number_or(e, f, "roll", c.roll);
    c.pitch = r.number_or(e, f, "pitch", c.pitch);
    c.stop = r.boolean_or(e, f, "stop", c.stop);
    if (e["gait"]) c.gait = r.named(e, f, "gait", control::kGaitNames);
    if (const YAML::Node ee = e["end_effector"]) {  // {target: [x, y, z], trajectory, radius, ..}
      const std::string g = f + ".end_effector";
      if (!ee.IsMap()) r.fail(g, "expected {target, trajectory, ...}");
      r.keys(ee, g, {"target", "trajectory", "radius", "frequency"});
      if (ee["target"]) {
        const auto t3 = r.numbers(ee, g, "target", 3, "[x, y, z] in m (trunk frame)");
        for (int d = 0; d < 3; ++d) c.end_effector[d] = t3[d];
      }
      c.end_effector_trajectory.reset();  // without the key: hold the target
      if (ee["trajectory"])
        c.end_effector_trajectory =
            r.named(ee, g, "trajectory", control::kEndEffectorTrajectoryNames);
      if (c.end_effector_trajectory == control::EndEffectorTrajectory::kTriangularSpiral &&
          (ee["radius"] || ee["frequency"]))
        r.fail(g,
               "triangular_spiral has its own radius and timing "
               "(docs/motions.md); radius and frequency are the circle's");
      c.end_effector_radius = r.number_or(ee, g, "radius", 0);
      c.end_effector_frequency = r.number_or(ee, g, "frequency", 0);
      if (c.end_effector_radius < 0 || c.end_effector_frequency < 0)
        r.fail(g, "radius and frequency must be >= 0");
    }
    out.push_back({t, c});
  }
  return out;
}

AdmmConfig read_admm(const Reader& r, const YAML::Node& a) {
  AdmmConfig c;
  const std::string f = "admm";
  r.keys(a, f,
         {"max_iterations", "first_tick_iterations", "first_tick_ipopt_iterations",
          "ipopt_iterations", "rho", "sigma", "eps_abs", "eps_rel", "time_budget", "adaptive_rho",
          "over_relaxation", "shift_consensus_with_reference", "wrench_relaxation", "coupling",
          "sharing_dual", "wrench_weight", "subsystem_wrench_weight", "twist_weight"});
  c.max_iterations = r.integer_or(a, f, "max_iterations", c.max_iterations);
  c.first_tick_iterations = r.integer_or(a, f, "first_tick_iterations", c.first_tick_iterations);
  c.first_tick_ipopt_iterations =
      r.integer_or(a, f, "first_tick_ipopt_iterations", c.first_tick_ipopt_iterations);
  c.ipopt_iterations = r.integer_or(a, f, "ipopt_iterations", c.ipopt_iterations);
  c.rho = r.number_or(a, f, "rho", c.rho);
  c.sigma = r.number_or(a, f, "sigma", c.sigma);
  c.eps_abs = r.number_or(a, f, "eps_abs", c.eps_abs);
  c.eps_rel = r.number_or(a, f, "eps_rel", c.eps_rel);
  c.time_budget = r.number_or(a, f, "time_budget", c.time_budget);
  c.over_relaxation = r.number_or(a, f, "over_relaxation", c.over_relaxation);
  if (!(c.over_relaxation > 0 && c.over_relaxation < 2))
    r.fail(f + ".over_relaxation", "must lie in (0, 2)");
  c.wrench_relaxation = r.number_or(a, f, "wrench_relaxation", c.wrench_relaxation);
  if (!(c.wrench_relaxation > 0 && c.wrench_relaxation <= 1))
    r.fail(f + ".wrench_relaxation", "must lie in (0, 1]");
  c.wrench_weight = r.number_or(a, f, "wrench_weight", c.wrench_weight);
  if (!(c.wrench_weight > 0)) r.fail(f + ".wrench_weight", "must be > 0");
  if (const YAML::Node m = a["subsystem_wrench_weight"]) {
    const std::string g = f + ".subsystem_wrench_weight";
    if (!m.IsMap()) r.fail(g, "expected a map subsystem: weight");
    for (const auto& kv : m) {
      const std::string name = kv.first.as<std::string>();
      const double w = r.number(m, g, name);
      if (!(w > 0)) r.fail(join(g, name), "must be > 0");
      c.subsystem_wrench_weight[name] = w;
    }
  }
  if (a["coupling"]) c.coupling = r.named(a, f, "coupling", kCouplingNames);
  if (a["sharing_dual"]) c.sharing_dual = r.named(a, f, "sharing_dual", kSharingDualNames);
  c.adaptive_rho = r.boolean_or(a, f, "adaptive_rho", c.adaptive_rho);
  c.shift_consensus_with_reference =
      r.boolean_or(a, f, "shift_consensus_with_reference", c.shift_consensus_with_reference);
  if (a["twist_weight"]) {
    const auto w = r.numbers(a, f, "twist_weight", 6, "6 numbers");
    for (int i = 0; i < 6; ++i) c.twist_weight[i] = w[i];
  }
  if (c.max_iterations < 1 || c.first_tick_iterations < 1 || c.first_tick_ipopt_iterations < 1 ||
      c.ipopt_iterations < 1) {
    r.fail(f, "iteration counts must be >= 1");
  }
  if (c.rho < 0 || c.sigma < 0) r.fail(f, "rho and sigma must be >= 0");
  return c;
}

}  // namespace

double AdmmConfig::wrench_weight_of(const std::string& subsystem) const {
  const auto it = subsystem_wrench_weight.find(subsystem);
  return it == subsystem_wrench_weight.end() ? wrench_weight : it->second;
}

Scenario load_scenario(const std::string& path) {
  const Reader r(load_with_includes(path, "scenario file", {"config"}));
  const YAML::Node& root = r.root();
  Scenario s;
  s.source = path;
  s.name = std::filesystem::path(path).stem().string();
  r.keys(root, "",
         {"config", "gait", "solvers", "stand", "duration", "speed", "commands", "pushes",
          "command_limits", "fall", "mpc_rate", "solver_timeout", "startup_timeout",
          "resend_period", "plan_hold", "admm"});
  if (!root["config"]) r.fail("config", "missing (the robot config file)");
  s.config_path = r.text(root, "", "config");
  s.config = load(s.config_path);
  if (const YAML::Node g = root["gait"]) {  // a motion's own gait over the robot config's
    GaitConfig& gait = s.config.gait;
    r.keys(g, "gait", {"type", "frequency", "duty", "step_height"});
    if (g["type"]) gait.type = r.named(g, "gait", "type", control::kGaitNames);
    gait.frequency = r.number_or(g, "gait", "frequency", gait.frequency);
    gait.duty = r.number_or(g, "gait", "duty", gait.duty);
    gait.step_height = r.number_or(g, "gait", "step_height", gait.step_height);
    if (!(gait.frequency > 0) || !(gait.duty > 0 && gait.duty <= 1) || gait.step_height < 0)
      r.fail("gait", "frequency > 0, duty in (0, 1], step_height >= 0");
  }
  if (!root["solvers"] || !root["solvers"].IsSequence() || root["solvers"].size() == 0)
    r.fail("solvers", "expected a non-empty list of subsystem names");
  s.solvers = r.strings(root, "", "solvers");
  for (const auto& name : s.solvers) s.config.subsystem(name);  // throws naming the known ones
  s.stand = r.number_or(root, "", "stand", s.stand);
  s.duration = r.number_or(root, "", "duration", s.duration);
  if (!(s.duration > 0)) r.fail("duration", "must be > 0 s");
  s.speed = r.number_or(root, "", "speed", s.speed);
  s.commands = command_timeline(r, s.stand, s.speed);
  if (const YAML::Node list = root["pushes"]) {
    if (!list.IsSequence()) r.fail("pushes", "expected a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string f = "pushes[" + std::to_string(i) + "]";
      r.keys(list[i], f, {"t", "force", "duration"});
      Push p;
      p.t = r.number_or(list[i], f, "t", -1);
      p.duration = r.number_or(list[i], f, "duration", 0);
      const auto force = r.numbers(list[i], f, "force", 3, "[x, y, z] in N (world frame)");
      for (int d = 0; d < 3; ++d) p.force[d] = force[d];
      if (!(p.t >= 0) || !(p.duration > 0) || (!s.pushes.empty() && p.t <= s.pushes.back().t))
        r.fail(f, "t >= 0 (increasing) and duration > 0 expected");
      s.pushes.push_back(p);
    }
  }
  if (const YAML::Node l = root["command_limits"]) {
    const std::string f = "command_limits";
    r.keys(l, f, {"linear_acceleration", "yaw_acceleration", "height_rate", "angle_rate"});
    CommandLimits& c = s.command_limits;
    c.linear_acceleration = r.number_or(l, f, "linear_acceleration", 0);
    c.yaw_acceleration = r.number_or(l, f, "yaw_acceleration", 0);
    c.height_rate = r.number_or(l, f, "height_rate", 0);
    c.angle_rate = r.number_or(l, f, "angle_rate", 0);
    if (c.linear_acceleration < 0 || c.yaw_acceleration < 0 || c.height_rate < 0 ||
        c.angle_rate < 0)
      r.fail(f, "limits must be >= 0 (0: a step)");
  }
  if (const YAML::Node l = root["fall"]) {
    const std::string f = "fall";
    r.keys(l, f, {"min_height", "max_roll", "max_pitch"});
    control::FallRule& rule = s.fall;
    rule.min_height = r.number_or(l, f, "min_height", rule.min_height);
    rule.max_roll = r.number_or(l, f, "max_roll", rule.max_roll);
    rule.max_pitch = r.number_or(l, f, "max_pitch", rule.max_pitch);
    try {
      control::check_fall_rule(rule);
    } catch (const std::invalid_argument& e) {
      r.fail(f, e.what());
    }
  }
  s.mpc_rate = r.number_or(root, "", "mpc_rate", s.mpc_rate);
  s.solver_timeout = r.number_or(root, "", "solver_timeout", s.solver_timeout);
  s.startup_timeout = r.number_or(root, "", "startup_timeout", s.startup_timeout);
  if (!(s.mpc_rate > 0)) r.fail("mpc_rate", "must be > 0");
  if (!(s.solver_timeout > 0)) r.fail("solver_timeout", "must be > 0");
  s.resend_period = r.number_or(root, "", "resend_period", s.resend_period);
  s.plan_hold = r.number_or(root, "", "plan_hold", s.plan_hold);
  if (!(s.resend_period > 0)) r.fail("resend_period", "must be > 0");
  if (!(s.plan_hold >= 0)) r.fail("plan_hold", "must be >= 0");
  if (const YAML::Node a = root["admm"]) s.admm = read_admm(r, a);
  for (const auto& kv : s.admm.subsystem_wrench_weight) {
    if (std::find(s.solvers.begin(), s.solvers.end(), kv.first) == s.solvers.end()) {
      r.fail("admm.subsystem_wrench_weight." + kv.first, "not one of the scenario's solvers");
    }
  }
  if (s.solvers.size() > 1 && !(s.admm.rho > 0))
    r.fail("admm.rho", "must be > 0 with more than one solver");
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

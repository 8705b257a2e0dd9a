#include "common/config/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/config/reader.hpp"

namespace concord::config {
namespace {

std::vector<CostTermConfig> read_costs(const Reader& r, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) {
    r.fail("ocp.costs", "expected a list of {term, weight, stages}");
  }
  std::vector<CostTermConfig> costs;
  for (std::size_t i = 0; i < node.size(); ++i) {
    CostTermConfig c;
    c.where = "ocp.costs[" + std::to_string(i) + "]";
    r.keys(node[i], c.where, {"term", "weight", "stages"});
    c.term = r.text(node[i], c.where, "term");
    const YAML::Node w = r.child(node[i], c.where, "weight");
    if (w.IsSequence()) {
      for (std::size_t j = 0; j < w.size(); ++j) {
        const std::string at = c.where + ".weight[" + std::to_string(j) + "]";
        c.weight.push_back(r.number(w[j], at));
        if (c.weight.back() < 0) r.fail(at, "must be >= 0");
      }
      if (c.weight.empty()) r.fail(c.where + ".weight", "expected a number or a list of numbers");
    } else {
      c.weight.push_back(r.non_negative(node[i], c.where, "weight"));
    }
    if (node[i]["stages"]) c.stages = r.named(node[i], c.where, "stages", kCostStagesNames);
    costs.push_back(c);
  }
  return costs;
}

}  // namespace

const SubsystemConfig& Config::subsystem(const std::string& name) const {
  for (const auto& s : subsystems) {
    if (s.name == name) return s;
  }
  std::string known;
  for (const auto& s : subsystems) known += (known.empty() ? "" : ", ") + s.name;
  throw std::runtime_error(source + ": no subsystem '" + name + "' (known: " + known + ")");
}

Config load(const std::string& path) {
  // An included config's model paths are its own (yaml_include.hpp).
  const Reader r(load_with_includes(path, "configuration file", {"robot.urdf", "robot.mjcf"}));
  const YAML::Node& root = r.root();
  Config c;
  c.source = path;
  r.keys(root, "", {"robot", "subsystems", "ocp", "gait", "control", "safe_stop"});

  const YAML::Node robot = r.child(root, "", "robot");
  r.keys(robot, "robot", {"urdf", "mjcf", "feet", "foot_radius", "nominal_joints", "end_effector"});
  c.robot.urdf = r.path_relative_to_file(r.text(robot, "robot", "urdf"), "robot.urdf");
  if (robot["mjcf"])
    c.robot.mjcf = r.path_relative_to_file(r.text(robot, "robot", "mjcf"), "robot.mjcf");
  c.robot.feet = r.list(robot, "robot", "feet");
  c.robot.foot_radius = r.non_negative(robot, "robot", "foot_radius");
  if (const YAML::Node ee = robot["end_effector"]) {
    r.keys(ee, "robot.end_effector", {"frame", "target"});
    c.robot.end_effector_frame = r.text(ee, "robot.end_effector", "frame");
    const auto t = r.numbers(ee, "robot.end_effector", "target", 3, "[x, y, z] in m");
    for (int i = 0; i < 3; ++i) c.robot.end_effector_target[i] = t[i];
  }
  const YAML::Node nominal = r.child(robot, "robot", "nominal_joints");
  if (!nominal.IsMap()) r.fail("robot.nominal_joints", "expected a map joint: angle");
  for (const auto& kv : nominal) {
    const std::string name = kv.first.as<std::string>();
    c.robot.nominal_joints[name] = r.number(nominal, "robot.nominal_joints", name);
  }

  const YAML::Node subs = r.child(root, "", "subsystems");
  if (!subs.IsMap() || subs.size() == 0) r.fail("subsystems", "expected a non-empty map");
  for (const auto& kv : subs) {
    SubsystemConfig s;
    s.name = kv.first.as<std::string>();
    const std::string p = "subsystems." + s.name;
    r.keys(kv.second, p, {"joints", "feet", "base_share"});
    s.joints = r.list(kv.second, p, "joints");
    s.feet = r.list(kv.second, p, "feet");
    if (s.feet.size() == 1 && s.feet[0] == "all") s.feet = c.robot.feet;
    s.base_share = r.non_negative(kv.second, p, "base_share");
    if (s.base_share > 1.0) r.fail(p + ".base_share", "must lie in [0, 1]");
    for (const auto& f : s.feet) {
      if (std::find(c.robot.feet.begin(), c.robot.feet.end(), f) == c.robot.feet.end()) {
        r.fail(p + ".feet", "unknown foot '" + f + "' (not in robot.feet)");
      }
    }
    c.subsystems.push_back(s);
  }

  const YAML::Node ocp = r.child(root, "", "ocp");
  r.keys(ocp, "ocp",
         {"horizon", "friction_mu", "max_normal_force", "costs", "constraints", "terminal_factor",
          "posture_follows_stance", "swing_clearance", "touchdown_height"});
  const YAML::Node horizon = r.child(ocp, "ocp", "horizon");
  if (!horizon.IsSequence() || horizon.size() == 0)
    r.fail("ocp.horizon", "expected a list of {count, dt}");
  for (std::size_t i = 0; i < horizon.size(); ++i) {
    const std::string p = "ocp.horizon[" + std::to_string(i) + "]";
    r.keys(horizon[i], p, {"count", "dt"});
    const double count = r.number(horizon[i], p, "count");
    if (!(count >= 1) || count != std::floor(count)) {
      r.fail(p + ".count", "must be a positive integer, got " + std::to_string(count));
    }
    const double dt = r.positive(horizon[i], p, "dt");
    for (int k = 0; k < static_cast<int>(count); ++k) c.ocp.stage_dt.push_back(dt);
  }
  c.ocp.friction_mu = r.positive(ocp, "ocp", "friction_mu");
  c.ocp.max_normal_force = r.positive(ocp, "ocp", "max_normal_force");
  c.ocp.costs = read_costs(r, r.child(ocp, "ocp", "costs"));
  if (ocp["constraints"]) c.ocp.constraints = r.strings(ocp, "ocp", "constraints");
  c.ocp.terminal_factor = r.non_negative(ocp, "ocp", "terminal_factor");
  c.ocp.posture_follows_stance =
      r.boolean_or(ocp, "ocp", "posture_follows_stance", c.ocp.posture_follows_stance);
  if (ocp["swing_clearance"]) {
    c.ocp.swing_clearance = r.non_negative(ocp, "ocp", "swing_clearance");
    if (c.ocp.swing_clearance >= 1) r.fail("ocp.swing_clearance", "must lie in [0, 1)");
  }
  if (ocp["touchdown_height"]) {
    c.ocp.touchdown_height = r.non_negative(ocp, "ocp", "touchdown_height");
  }

  const YAML::Node gait = r.child(root, "", "gait");
  r.keys(gait, "gait", {"type", "frequency", "duty", "step_height", "base_height", "raibert_gain"});
  c.gait.type = r.named(gait, "gait", "type", control::kGaitNames);
  c.gait.frequency = r.positive(gait, "gait", "frequency");
  c.gait.duty = r.positive(gait, "gait", "duty");
  if (c.gait.duty > 1.0) r.fail("gait.duty", "must lie in (0, 1]");
  c.gait.step_height = r.non_negative(gait, "gait", "step_height");
  c.gait.base_height = r.positive(gait, "gait", "base_height");
  c.gait.raibert_gain = r.non_negative(gait, "gait", "raibert_gain");
  if (const YAML::Node control = root["control"]) {
    r.keys(control, "control", {"kp", "kd"});
    c.control.kp = r.non_negative(control, "control", "kp");
    c.control.kd = r.non_negative(control, "control", "kd");
  }
  if (const YAML::Node ss = root["safe_stop"]) {
    r.keys(ss, "safe_stop", {"rest_joints", "stand_time", "lower_time", "kp", "kd"});
    const YAML::Node rest = r.child(ss, "safe_stop", "rest_joints");
    if (!rest.IsMap()) r.fail("safe_stop.rest_joints", "expected a map joint: angle");
    for (const auto& kv : rest) {
      const std::string name = kv.first.as<std::string>();
      if (!c.robot.nominal_joints.count(name))
        r.fail("safe_stop.rest_joints." + name, "unknown joint (not in robot.nominal_joints)");
      c.safe_stop.rest_joints[name] = r.number(rest, "safe_stop.rest_joints", name);
    }
    c.safe_stop.stand_time = r.non_negative(ss, "safe_stop", "stand_time");
    c.safe_stop.lower_time = r.non_negative(ss, "safe_stop", "lower_time");
    c.safe_stop.kp = r.non_negative(ss, "safe_stop", "kp");
    c.safe_stop.kd = r.non_negative(ss, "safe_stop", "kd");
  }
  return c;
}

void check_subsystem(const Config& config, const SubsystemConfig& sub,
                     const std::vector<std::string>& robot_joints) {
  for (const auto& j : sub.joints) {
    if (j == "all") continue;
    if (std::find(robot_joints.begin(), robot_joints.end(), j) == robot_joints.end()) {
      throw std::runtime_error(config.source + ": subsystems." + sub.name +
                               ".joints: unknown joint '" + j + "' (not in " + config.robot.urdf +
                               ")");
    }
  }
  for (const auto& j : robot_joints) {
    if (!config.robot.nominal_joints.count(j)) {
      throw std::runtime_error(config.source + ": robot.nominal_joints: missing joint '" + j + "'");
    }
  }
}

}  // namespace concord::config

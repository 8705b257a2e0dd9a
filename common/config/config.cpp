#include "common/config/config.hpp"

#include "common/control/motion_command.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "common/config/yaml_include.hpp"

namespace concord::config {
namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + field + ": " + what);
  }

  YAML::Node child(const YAML::Node& node, const std::string& path, const std::string& key) const {
    if (!node.IsMap()) fail(path, "expected a map");
    const YAML::Node c = node[key];
    if (!c) fail(path.empty() ? key : path + "." + key, "missing");
    return c;
  }

  double number(const YAML::Node& node, const std::string& path, const std::string& key) const {
    return number(child(node, path, key), path + "." + key);
  }

  /// The number held by c (named `full` in errors).
  double number(const YAML::Node& c, const std::string& full) const {
    double value = 0;
    try {
      value = c.as<double>();
    } catch (const YAML::Exception&) {
      fail(full, "expected a number, got '" +
                     (c.IsScalar() ? c.Scalar() : std::string("non-scalar")) + "'");
    }
    if (!std::isfinite(value)) fail(full, "must be finite");
    return value;
  }

  double non_negative(const YAML::Node& node, const std::string& path,
                      const std::string& key) const {
    const double v = number(node, path, key);
    if (v < 0) fail(path + "." + key, "must be >= 0, got " + std::to_string(v));
    return v;
  }

  double positive(const YAML::Node& node, const std::string& path, const std::string& key) const {
    const double v = number(node, path, key);
    if (!(v > 0)) fail(path + "." + key, "must be > 0, got " + std::to_string(v));
    return v;
  }

  std::string text(const YAML::Node& node, const std::string& path, const std::string& key) const {
    const YAML::Node c = child(node, path, key);
    if (!c.IsScalar()) fail(path + "." + key, "expected a string");
    return c.Scalar();
  }

  std::vector<std::string> list(const YAML::Node& node, const std::string& path,
                                const std::string& key) const {
    const YAML::Node c = child(node, path, key);
    std::vector<std::string> out;
    if (c.IsScalar() && c.Scalar() == "all") return {"all"};
    if (!c.IsSequence()) fail(path + "." + key, "expected a list or 'all'");
    for (const auto& e : c) out.push_back(e.as<std::string>());
    return out;
  }

  std::string path_relative_to_file(const std::string& p) const {
    const std::filesystem::path fp(p);
    if (fp.is_absolute()) return p;
    return (std::filesystem::path(file_).parent_path() / fp).lexically_normal().string();
  }

 private:
  std::string file_;
};

std::vector<CostTermConfig> read_costs(const Reader& r, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) {
    r.fail("ocp.costs", "expected a list of {term, weight, stages}");
  }
  std::vector<CostTermConfig> costs;
  for (std::size_t i = 0; i < node.size(); ++i) {
    CostTermConfig c;
    c.where = "ocp.costs[" + std::to_string(i) + "]";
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
    if (node[i]["stages"]) {
      c.stages = r.text(node[i], c.where, "stages");
      if (c.stages != "all" && c.stages != "running" && c.stages != "terminal") {
        r.fail(c.where + ".stages", "expected all, running or terminal, got '" + c.stages + "'");
      }
    }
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
  const YAML::Node root =
      load_with_includes(path, "configuration file", {"robot.urdf", "robot.mjcf"});
  const Reader r(path);
  Config c;
  c.source = path;

  const YAML::Node robot = r.child(root, "", "robot");
  c.robot.urdf = r.path_relative_to_file(r.text(robot, "robot", "urdf"));
  if (robot["mjcf"]) c.robot.mjcf = r.path_relative_to_file(r.text(robot, "robot", "mjcf"));
  c.robot.feet = r.list(robot, "robot", "feet");
  c.robot.foot_radius = r.non_negative(robot, "robot", "foot_radius");
  if (const YAML::Node ee = robot["end_effector"]) {
    c.robot.end_effector_frame = r.text(ee, "robot.end_effector", "frame");
    const YAML::Node t = r.child(ee, "robot.end_effector", "target");
    if (!t.IsSequence() || t.size() != 3)
      r.fail("robot.end_effector.target", "expected [x, y, z] in m");
    for (int i = 0; i < 3; ++i) c.robot.end_effector_target[i] = t[i].as<double>();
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
  const YAML::Node horizon = r.child(ocp, "ocp", "horizon");
  if (!horizon.IsSequence() || horizon.size() == 0)
    r.fail("ocp.horizon", "expected a list of {count, dt}");
  for (std::size_t i = 0; i < horizon.size(); ++i) {
    const std::string p = "ocp.horizon[" + std::to_string(i) + "]";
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
  c.ocp.terminal_factor = r.non_negative(ocp, "ocp", "terminal_factor");
  if (ocp["constraints"]) {
    if (!ocp["constraints"].IsSequence()) r.fail("ocp.constraints", "expected a list of names");
    c.ocp.constraints.clear();
    for (const auto& e : ocp["constraints"]) {
      if (!e.IsScalar()) r.fail("ocp.constraints", "expected a list of names");
      c.ocp.constraints.push_back(e.Scalar());
    }
  }
  if (ocp["posture_follows_stance"]) {
    c.ocp.posture_follows_stance = ocp["posture_follows_stance"].as<bool>();
  }
  if (ocp["swing_clearance"]) {
    c.ocp.swing_clearance = r.non_negative(ocp, "ocp", "swing_clearance");
    if (c.ocp.swing_clearance >= 1) r.fail("ocp.swing_clearance", "must lie in [0, 1)");
  }
  if (ocp["touchdown_height"]) {
    c.ocp.touchdown_height = r.non_negative(ocp, "ocp", "touchdown_height");
  }

  const YAML::Node gait = r.child(root, "", "gait");
  c.gait.type = r.text(gait, "gait", "type");
  if (!known_gait(c.gait.type)) {
    r.fail("gait.type", "unknown gait '" + c.gait.type +
                            "' (stand, trot, pace, crawl, bound, two_foot_stand, two_foot_walk)");
  }
  c.gait.frequency = r.positive(gait, "gait", "frequency");
  c.gait.duty = r.positive(gait, "gait", "duty");
  if (c.gait.duty > 1.0) r.fail("gait.duty", "must lie in (0, 1]");
  c.gait.step_height = r.non_negative(gait, "gait", "step_height");
  c.gait.base_height = r.positive(gait, "gait", "base_height");
  c.gait.raibert_gain = r.non_negative(gait, "gait", "raibert_gain");
  if (const YAML::Node control = root["control"]) {
    c.control.kp = r.non_negative(control, "control", "kp");
    c.control.kd = r.non_negative(control, "control", "kd");
  }
  if (const YAML::Node ss = root["safe_stop"]) {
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

bool known_gait(const std::string& type) { return control::is_gait(type); }

}  // namespace concord::config

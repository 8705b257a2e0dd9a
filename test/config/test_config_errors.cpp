// Bad configuration gets a clear error naming the file, field and value, before any solve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/config/config.hpp"
#include "common/config/scenario.hpp"
#include "solver/ocp.hpp"

namespace concord {
namespace {

std::string original() {
  std::ifstream in(std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes a variant of config/aliengo.yaml into the test's temporary folder (model paths made
/// absolute, so the source tree is never written).
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = std::regex_replace(original(), std::regex("\\.\\./models/"),
                                        std::string(CONCORD_MODELS_DIR) + "/");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the test's pattern '" << from << "' is not in the config";
  text.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "concord_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

void expect_error(const std::function<void()>& f, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    for (const auto& n : needles)
      EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}

TEST(ConfigErrors, NegativeHorizon) {
  const auto p = variant("negative_horizon", "{count: 12, dt: 0.03}", "{count: -12, dt: 0.03}");
  expect_error([&] { config::load(p); }, {p, "ocp.horizon[1].count", "-12"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, NegativeStageDuration) {
  const auto p = variant("negative_dt", "{count: 3, dt: 0.01}", "{count: 3, dt: -0.01}");
  expect_error([&] { config::load(p); }, {p, "ocp.horizon[0].dt"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, MissingWeight) {
  const auto p = variant("missing_weight", "    joint_velocity: 0.05\n", "");
  expect_error([&] { config::load(p); }, {p, "ocp.weights.joint_velocity", "missing"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, NonNumericWeight) {
  const auto p = variant("bad_weight", "base_height: 500", "base_height: lots");
  expect_error([&] { config::load(p); }, {p, "ocp.weights.base_height", "lots"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, UnknownJointInSubsystem) {
  const auto p =
      variant("unknown_joint", "[FL_hip_joint, FL_thigh_joint, FL_calf_joint, FR_hip_joint",
              "[FL_hip_joint, FL_thigh_joint, FL_knee_joint, FR_hip_joint");
  const config::Config c = config::load(p);
  expect_error([&] { solver::OcpProblem(c, "front"); },
               {p, "subsystems.front.joints", "FL_knee_joint"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, UnknownSubsystemAndFoot) {
  const config::Config c = config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml");
  expect_error([&] { solver::OcpProblem(c, "middle"); }, {"middle", "whole, front, hind"});
  const auto p =
      variant("unknown_foot", "feet: [FL_foot, FR_foot]\n", "feet: [FL_foot, FX_foot]\n");
  expect_error([&] { config::load(p); }, {p, "subsystems.front.feet", "FX_foot"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, UnknownGaitAndMalformedFile) {
  const auto p = variant("unknown_gait", "type: trot", "type: gallop");
  expect_error([&] { config::load(p); }, {p, "gait.type", "gallop"});
  std::filesystem::remove(p);
  const auto q = variant("malformed", "robot:\n", "robot: [\n");
  expect_error([&] { config::load(q); }, {q, "malformed YAML"});
  std::filesystem::remove(q);
  expect_error([&] { config::load("/nonexistent/concord.yaml"); },
               {"/nonexistent/concord.yaml", "not found"});
}

/// A scenario that is config/scenarios/quadruped_trot_distributed.yaml with its admm block's
/// `key: ...` line replaced by `line`, its robot config path made absolute.
std::string scenario_variant(const std::string& name, const std::string& key,
                             const std::string& line) {
  std::ifstream in(std::string(CONCORD_CONFIG_DIR) + "/scenarios/quadruped_trot_distributed.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text =
      std::regex_replace(s.str(), std::regex("config: \\.\\./aliengo.yaml"),
                         "config: " + std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml");
  text = std::regex_replace(text, std::regex("\n  " + key + ":[^\n]*"), "\n  " + line);
  const std::string path = ::testing::TempDir() + "concord_scenario_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(ScenarioErrors, UnknownCouplingAndBadWrenchWeight) {
  const auto good = scenario_variant("good", "coupling", "coupling: sharing");
  EXPECT_EQ(config::load_scenario(good).admm.coupling, config::AdmmConfig::Coupling::kSharing);
  const auto p = scenario_variant("coupling", "coupling", "coupling: magic");
  expect_error([&] { config::load_scenario(p); }, {p, "admm.coupling", "magic", "sharing"});
  const auto w = scenario_variant("weight", "wrench_weight", "wrench_weight: -1");
  expect_error([&] { config::load_scenario(w); }, {w, "admm.wrench_weight"});
  const auto u = scenario_variant("unknown", "wrench_weight",
                                  "wrench_weight: 1.0e-3\n  subsystem_wrench_weight: {tail: 1.0}");
  expect_error([&] { config::load_scenario(u); }, {u, "subsystem_wrench_weight.tail", "solvers"});
  for (const auto& f : {good, p, w, u}) std::filesystem::remove(f);
}

TEST(ScenarioErrors, OverRelaxationOutOfRangeAndTheConsensusShiftSwitch) {
  const auto bad =
      scenario_variant("relax", "coupling", "coupling: sharing\n  over_relaxation: 2.5");
  expect_error([&] { config::load_scenario(bad); }, {bad, "admm.over_relaxation", "(0, 2)"});
  const auto off = scenario_variant("shift", "coupling",
                                    "coupling: sharing\n  shift_consensus_with_reference: false");
  EXPECT_FALSE(config::load_scenario(off).admm.shift_consensus_with_reference);
  const auto good = scenario_variant("good2", "coupling", "coupling: sharing");
  EXPECT_TRUE(config::load_scenario(good).admm.shift_consensus_with_reference);  // the default
  EXPECT_EQ(config::load_scenario(good).admm.over_relaxation, 1.0);
  for (const auto& f : {bad, off, good}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace concord

// A key the readers do not know is refused, naming the file that writes it, the key's path and the
// known keys (a typo never runs the default silently); every shipped file loads; both readers take
// numbers the same way; each enumeration's one table of names round-trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

#include "common/config/config.hpp"
#include "common/config/scenario.hpp"

namespace concord {
namespace {

const std::string kConfigDir = CONCORD_CONFIG_DIR;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes text to dir/name (folders made), returns the path.
std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// config/aliengo.yaml with `from` replaced by `to`, its model paths made absolute, in dir.
std::string config_variant(const std::string& dir, const std::string& name, const std::string& from,
                           const std::string& to) {
  std::string text = std::regex_replace(read(kConfigDir + "/aliengo.yaml"),
                                        std::regex("\\.\\./models/"), CONCORD_MODELS_DIR "/");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the test's pattern '" << from << "' is not in the config";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return write_file(dir, name, text);
}

/// The message of the std::runtime_error f throws (a failure when it throws none).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

void expect_all(const std::string& message, const std::vector<std::string>& needles) {
  for (const auto& n : needles) EXPECT_NE(message.find(n), std::string::npos) << message;
}

class UnknownKeys : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove_all(dir_); }
  const std::string dir_ = ::testing::TempDir() + "concord_unknown_keys";
};

TEST_F(UnknownKeys, AtTheTopLevelOfARobotConfig) {
  const auto p = config_variant(dir_, "top.yaml", "control:", "gaits: {type: trot}\ncontrol:");
  expect_all(error_of([&] { config::load(p); }),
             {p + ": gaits: unknown key", "at the top level", "robot, subsystems, ocp, gait"});
}

TEST_F(UnknownKeys, NestedInARobotConfig) {
  const auto p = config_variant(dir_, "nested.yaml", "  raibert_gain: 0.03",
                                "  raibert_gain: 0.03\n  frequncy: 2.0");
  expect_all(error_of([&] { config::load(p); }),
             {p, "gait.frequncy: unknown key", "in gait", "frequency", "raibert_gain"});
  // In a list entry: a cost term's `stage` for `stages`.
  const auto q = config_variant(dir_, "cost.yaml", "{term: torque, weight: 1.0e-3, stages:",
                                "{term: torque, weight: 1.0e-3, stage:");
  expect_all(error_of([&] { config::load(q); }),
             {q, "ocp.costs[7].stage: unknown key", "term, weight, stages"});
  // Inside a subsystem (its name is free; its keys are not).
  const auto s = config_variant(dir_, "sub.yaml", "    base_share: 0.5\n  hind:",
                                "    base_share: 0.5\n    share: 0.5\n  hind:");
  expect_all(error_of([&] { config::load(s); }),
             {s, "subsystems.front.share: unknown key", "joints, feet, base_share"});
}

/// A scenario: the shipped quadruped trot (its includes) with `extra` appended.
std::string scenario_with(const std::string& dir, const std::string& name,
                          const std::string& extra) {
  return write_file(
      dir, name, "include: " + kConfigDir + "/scenarios/quadruped_trot_distributed.yaml\n" + extra);
}

TEST_F(UnknownKeys, InAScenario) {
  // The issue's example: admm.rhoo passed --check and ran the default rho.
  const auto p = scenario_with(dir_, "rhoo.yaml", "admm: {rhoo: 1}\n");
  expect_all(error_of([&] { config::load_scenario(p); }),
             {p + ": admm.rhoo: unknown key", "known in admm", "rho, sigma"});
  const auto top = scenario_with(dir_, "top.yaml", "sped: 0.5\n");
  expect_all(error_of([&] { config::load_scenario(top); }),
             {top + ": sped: unknown key", "speed", "admm"});
  const auto ee = scenario_with(
      dir_, "ee.yaml", "commands:\n  - {t: 0, end_effector: {trajectory: circle, radios: 0.1}}\n");
  expect_all(error_of([&] { config::load_scenario(ee); }),
             {ee, "commands[0].end_effector.radios: unknown key", "radius, frequency"});
  const auto push =
      scenario_with(dir_, "push.yaml", "pushes:\n  - {t: 1, force: [0, 10, 0], duraton: 0.1}\n");
  expect_all(error_of([&] { config::load_scenario(push); }),
             {push, "pushes[0].duraton: unknown key", "t, force, duration"});
  const auto gait = scenario_with(dir_, "gait.yaml", "gait: {type: trot, base_height: 0.3}\n");
  expect_all(error_of([&] { config::load_scenario(gait); }),
             {gait, "gait.base_height: unknown key", "type, frequency, duty, step_height"});
}

TEST_F(UnknownKeys, InAnIncludedFileNamesThatFile) {
  // A controller with the typo, included by a scenario: the controller is named, not the scenario.
  const auto controller =
      write_file(dir_ + "/controllers", "typo.yaml",
                 "include: " + kConfigDir + "/controllers/quadruped_distributed.yaml\n" +
                     "admm:\n  rhoo: 3\n");
  const auto scenario = write_file(
      dir_ + "/scenarios", "s.yaml",
      "include: [" + kConfigDir + "/motions/quadruped_trot.yaml, ../controllers/typo.yaml]\n");
  const std::string m = error_of([&] { config::load_scenario(scenario); });
  expect_all(m, {"admm.rhoo: unknown key", "rho"});
  EXPECT_EQ(m.rfind(std::filesystem::path(controller).lexically_normal().string(), 0), 0u) << m;
  // A robot config included by another: its own key, in its own file.
  const auto inner =
      write_file(dir_, "inner.yaml",
                 "include: " + kConfigDir + "/aliengo.yaml\nocp:\n  swing_clearence: 0.5\n");
  const auto outer = write_file(dir_, "outer.yaml", "include: inner.yaml\ngait: {duty: 0.7}\n");
  const std::string n = error_of([&] { config::load(outer); });
  expect_all(n, {"ocp.swing_clearence: unknown key", "swing_clearance"});
  EXPECT_EQ(n.rfind(inner, 0), 0u) << n;
  // The key of the file read wins over the included one's, and is the one named.
  const auto over =
      write_file(dir_, "over.yaml", "include: inner.yaml\nocp: {swing_clearence: 1}\n");
  EXPECT_EQ(error_of([&] { config::load(over); }).rfind(over, 0), 0u);
}

// Every robot config in config/ and every scenario in config/scenarios/ loads (config/motions and
// config/controllers are halves of scenarios, read through them).
TEST(ShippedFiles, EveryConfigAndScenarioLoads) {
  int configs = 0, scenarios = 0;
  for (const auto& e : std::filesystem::directory_iterator(kConfigDir)) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(config::load(e.path().string())) << e.path();
    ++configs;
  }
  for (const auto& e : std::filesystem::directory_iterator(kConfigDir + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(config::load_scenario(e.path().string())) << e.path();
    ++scenarios;
  }
  EXPECT_GE(configs, 5);
  EXPECT_GE(scenarios, 30);
}

// One number reader for both files: non-finite numbers and fractional counts are refused alike.
TEST_F(UnknownKeys, BothReadersTakeNumbersAlike) {
  const auto config_nan = config_variant(dir_, "nan.yaml", "friction_mu: 0.5", "friction_mu: .nan");
  expect_all(error_of([&] { config::load(config_nan); }), {"ocp.friction_mu", "must be finite"});
  const auto scenario_inf = scenario_with(dir_, "inf.yaml", "admm: {rho: .inf}\n");
  expect_all(error_of([&] { config::load_scenario(scenario_inf); }),
             {scenario_inf, "admm.rho", "must be finite"});
  const auto nan_command =
      scenario_with(dir_, "nan_cmd.yaml", "commands:\n  - {t: 0, forward: .nan}\n");
  expect_all(error_of([&] { config::load_scenario(nan_command); }),
             {"commands[0].forward", "must be finite"});
  const auto half = scenario_with(dir_, "half.yaml", "admm: {max_iterations: 1.5}\n");
  expect_all(error_of([&] { config::load_scenario(half); }),
             {"admm.max_iterations", "whole number", "1.5"});
  const auto word = scenario_with(dir_, "word.yaml", "admm: {adaptive_rho: maybe}\n");
  expect_all(error_of([&] { config::load_scenario(word); }),
             {"admm.adaptive_rho", "true or false", "maybe"});
}

TEST(OcpConstraints, TheDefaultAndTheList) {
  const config::Config c = config::load(kConfigDir + "/aliengo.yaml");
  EXPECT_EQ(c.ocp.constraints, (std::vector<std::string>{"friction_cone", "no_slip"}));
  const std::string dir = ::testing::TempDir() + "concord_constraints";
  const auto p = config_variant(dir, "c.yaml", "  terminal_factor: 5",
                                "  terminal_factor: 5\n  constraints: [friction_cone]");
  EXPECT_EQ(config::load(p).ocp.constraints, std::vector<std::string>{"friction_cone"});
  std::filesystem::remove_all(dir);
}

/// Every entry of a table: its name parses back to it, names and values are each used once, and
/// the values 0 .. N-1 (the enumeration's) all have a name.
template <typename E, std::size_t N>
void expect_round_trip(const control::NameTable<E, N>& table) {
  std::set<std::string> names;
  std::set<int> values;
  for (const auto& e : table.entries) {
    EXPECT_EQ(table.parse(e.name), e.value) << e.name;
    EXPECT_STREQ(table.name(e.value), e.name);
    names.insert(e.name);
    values.insert(static_cast<int>(e.value));
  }
  EXPECT_EQ(names.size(), N) << table.list();
  EXPECT_EQ(values.size(), N) << table.list();
  for (int v = 0; v < static_cast<int>(N); ++v)
    EXPECT_STRNE(table.name(static_cast<E>(v)), "?") << table.what << " " << v;
  EXPECT_FALSE(table.parse("")) << table.what;
  EXPECT_FALSE(table.parse("no_such_name")) << table.what;
  const std::string unknown = table.unknown("no_such_name");
  for (const auto& n : names) EXPECT_NE(unknown.find(n), std::string::npos) << unknown;
}

TEST(NameTables, EveryEnumerationRoundTrips) {
  expect_round_trip(control::kGaitNames);
  expect_round_trip(control::kEndEffectorTrajectoryNames);
  expect_round_trip(config::kCostStagesNames);
  expect_round_trip(config::kCouplingNames);
  expect_round_trip(config::kSharingDualNames);
  // The list is the one the programs and the docs give (the two-foot gaits included).
  EXPECT_EQ(control::kGaitNames.list(),
            "stand, trot, pace, crawl, bound, two_foot_stand, two_foot_walk");
  EXPECT_EQ(control::kEndEffectorTrajectoryNames.list(), "circle, triangular_spiral");
  EXPECT_EQ(config::kCostStagesNames.list(), "all, running, terminal");
  EXPECT_EQ(control::kGaitNames.names().size(), 7u);
  EXPECT_STREQ(control::to_string(control::Gait::kTwoFootWalk), "two_foot_walk");
  EXPECT_TRUE(control::on_two_feet(control::Gait::kTwoFootStand));
  EXPECT_FALSE(control::on_two_feet(control::Gait::kBound));
  // docs/config.md gives the same lists.
  const std::string docs = read(kConfigDir + "/../docs/config.md");
  for (const std::string& list :
       {control::kGaitNames.list(), control::kEndEffectorTrajectoryNames.list(),
        config::kCostStagesNames.list(), config::kCouplingNames.list(),
        config::kSharingDualNames.list()})
    EXPECT_NE(docs.find("| " + list + " |"), std::string::npos) << list;
  // A config's and a scenario's unknown names list the table.
  const std::string dir = ::testing::TempDir() + "concord_names";
  const auto p = config_variant(dir, "g.yaml", "type: trot", "type: gallop");
  expect_all(error_of([&] { config::load(p); }),
             {p, "gait.type", "unknown gait 'gallop'", control::kGaitNames.list()});
  const auto s = config_variant(dir, "s.yaml", "stages: running}   #", "stages: runing}   #");
  expect_all(error_of([&] { config::load(s); }),
             {"ocp.costs[7].stages", "'runing'", "all, running, terminal"});
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace concord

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

TEST(ConfigErrors, SwingClearanceOutOfRange) {
  const auto p =
      variant("clearance", "terminal_factor: 5", "terminal_factor: 5\n  swing_clearance: 1.5");
  expect_error([&] { config::load(p); }, {p, "ocp.swing_clearance", "[0, 1)"});
  std::filesystem::remove(p);
  EXPECT_EQ(config::load(CONCORD_CONFIG_DIR "/aliengo.yaml").ocp.swing_clearance, 0.0);
  EXPECT_EQ(config::load(CONCORD_CONFIG_DIR "/aliengo_two_foot_walk.yaml").ocp.swing_clearance,
            0.5);
}

TEST(ConfigErrors, NegativeTouchdownHeight) {
  const auto p =
      variant("touchdown", "terminal_factor: 5", "terminal_factor: 5\n  touchdown_height: -0.01");
  expect_error([&] { config::load(p); }, {p, "ocp.touchdown_height", "-0.01"});
  std::filesystem::remove(p);
  EXPECT_EQ(config::load(CONCORD_CONFIG_DIR "/aliengo.yaml").ocp.touchdown_height, 0.0);
  EXPECT_EQ(config::load(CONCORD_CONFIG_DIR "/aliengo_two_foot.yaml").ocp.touchdown_height, 0.01);
}

TEST(ConfigErrors, NegativeStageDuration) {
  const auto p = variant("negative_dt", "{count: 3, dt: 0.01}", "{count: 3, dt: -0.01}");
  expect_error([&] { config::load(p); }, {p, "ocp.horizon[0].dt"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, MissingWeight) {
  const auto p =
      variant("missing_weight", "{term: joint_velocity, weight: 0.05}", "{term: joint_velocity}");
  expect_error([&] { config::load(p); }, {p, "ocp.costs[5].weight", "missing"});
  std::filesystem::remove(p);
}

TEST(ConfigErrors, NonNumericWeight) {
  const auto p = variant("bad_weight", "weight: [50, 50, 500]", "weight: [50, 50, lots]");
  expect_error([&] { config::load(p); }, {p, "ocp.costs[0].weight[2]", "lots"});
  std::filesystem::remove(p);
}

// A term the solver does not have, or a weight list of the wrong length: the problem says which
// entry, and lists the terms it knows.
TEST(ConfigErrors, UnknownCostTermAndWrongWeightLength) {
  const auto unknown = variant("unknown_term", "{term: torque,", "{term: torques,");
  const config::Config c = config::load(unknown);
  expect_error([&] { solver::OcpProblem(c, "whole"); },
               {unknown, "ocp.costs[7].term", "torques", "swing_foot"});
  std::filesystem::remove(unknown);
  const auto length = variant("weight_length", "weight: [0, 0, 2000]", "weight: [0, 2000]");
  const config::Config d = config::load(length);
  expect_error([&] { solver::OcpProblem(d, "whole"); },
               {length, "ocp.costs[6].weight", "one weight or 3, got 2"});
  std::filesystem::remove(length);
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

/// A scenario that is the quadruped on config/controllers/quadruped_distributed.yaml with its admm
/// block's `key: ...` line replaced by `line`.
std::string scenario_variant(const std::string& name, const std::string& key,
                             const std::string& line) {
  std::ifstream in(std::string(CONCORD_CONFIG_DIR) + "/controllers/quadruped_distributed.yaml");
  std::stringstream s;
  s << "config: " << CONCORD_CONFIG_DIR << "/aliengo.yaml\n" << in.rdbuf();
  const std::string text =
      std::regex_replace(s.str(), std::regex("\n  " + key + ":[^\n]*"), "\n  " + line);
  const std::string path = ::testing::TempDir() + "concord_scenario_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

/// Writes text to a file in a temporary folder of the tests (dir/name), returns its path.
std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ScenarioIncludes, AMotionUnderEitherControllerAndOverrides) {
  // The shipped pairs: the same motion, the controller's solvers and first-tick settings.
  const std::string dir = std::string(CONCORD_CONFIG_DIR) + "/scenarios/";
  const auto central = config::load_scenario(dir + "quadruped_trot_centralized.yaml");
  const auto distributed = config::load_scenario(dir + "quadruped_trot_distributed.yaml");
  EXPECT_EQ(central.config_path, distributed.config_path);
  EXPECT_EQ(central.stand, distributed.stand);
  EXPECT_EQ(central.speed, distributed.speed);
  EXPECT_EQ(central.solvers, std::vector<std::string>{"whole"});
  EXPECT_EQ(distributed.solvers, (std::vector<std::string>{"front", "hind"}));
  EXPECT_EQ(distributed.admm.rho, 10);
  EXPECT_EQ(central.name, "quadruped_trot_centralized");
  // A key of the including file wins, nested maps merge key by key, and `config` is relative to
  // the file that writes it.
  const std::string tmp = ::testing::TempDir() + "concord_includes";
  write_file(tmp + "/motions", "walk.yaml",
             "config: " + std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml\nspeed: 0.2\n");
  const auto p = write_file(tmp + "/scenarios", "walk_fast.yaml",
                            "include: [../motions/walk.yaml, " + std::string(CONCORD_CONFIG_DIR) +
                                "/controllers/quadruped_distributed.yaml]\nspeed: 0.5\n"
                                "admm:\n  rho: 3\n");
  const auto s = config::load_scenario(p);
  EXPECT_EQ(s.speed, 0.5);
  EXPECT_EQ(s.admm.rho, 3);
  EXPECT_EQ(s.admm.first_tick_iterations, 20);  // the rest of the controller's admm block
  EXPECT_EQ(s.solvers, (std::vector<std::string>{"front", "hind"}));
  EXPECT_EQ(s.name, "walk_fast");
  write_file(tmp + "/motions", "walk_relative.yaml", "config: ../../x.yaml\n");
  const auto r = write_file(tmp + "/scenarios", "rel.yaml",
                            "include: ../motions/walk_relative.yaml\nsolvers: [whole]\n");
  expect_error([&] { config::load_scenario(r); },
               {std::filesystem::path(tmp).parent_path().string() + "/x.yaml"});
  std::filesystem::remove_all(tmp);
}

TEST(ScenarioCommands, TimelineDefaultsErrorsAndCarriedFields) {
  const std::string dir = std::string(CONCORD_CONFIG_DIR) + "/scenarios/";
  // Without `commands`: stand, then forward at `speed` from `stand` on.
  const auto trot = config::load_scenario(dir + "quadruped_trot_distributed.yaml");
  ASSERT_EQ(trot.commands.size(), 2u);
  EXPECT_EQ(trot.commands[1].t, trot.stand);
  EXPECT_EQ(trot.commands[1].command.forward, trot.speed);
  const auto turn = config::load_scenario(dir + "quadruped_turn_in_place_distributed.yaml");
  ASSERT_EQ(turn.commands.size(), 2u);
  EXPECT_EQ(turn.commands[1].command.yaw_rate, 0.5);
  EXPECT_EQ(turn.command_limits.yaw_acceleration, 1.0);
  const std::string tmp = ::testing::TempDir() + "concord_commands";
  const std::string head =
      "config: " + std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml\nsolvers: [whole]\ncommands:\n";
  // Each entry starts from the one before.
  const auto carried = write_file(tmp, "carried.yaml",
                                  head + "  - {t: 0, forward: 0.2}\n  - {t: 1, lateral: 0.1}\n");
  const auto c = config::load_scenario(carried).commands;
  EXPECT_EQ(c[1].command.forward, 0.2);
  EXPECT_EQ(c[1].command.lateral, 0.1);
  const auto unknown = write_file(tmp, "unknown.yaml", head + "  - {t: 0, fast: 1}\n");
  expect_error([&] { config::load_scenario(unknown); }, {unknown, "commands[0]", "fast"});
  const auto order = write_file(tmp, "order.yaml", head + "  - {t: 1}\n  - {t: 1}\n");
  expect_error([&] { config::load_scenario(order); }, {order, "commands[1].t", "increase"});
  const auto limit =
      write_file(tmp, "limit.yaml", head + "  - {t: 0}\ncommand_limits: {height_rate: -1}\n");
  // A gait switch in the timeline.
  const auto sw = config::load_scenario(dir + "quadruped_gait_switch_distributed.yaml");
  ASSERT_EQ(sw.commands.size(), 4u);
  EXPECT_EQ(sw.commands[2].command.gait, control::Gait::kCrawl);
  EXPECT_EQ(sw.commands[2].command.forward, 0.3);  // carried over
  EXPECT_EQ(sw.commands[3].command.gait, control::Gait::kTrot);
  const auto hop = write_file(tmp, "hop.yaml", head + "  - {t: 0, gait: hop}\n");
  expect_error([&] { config::load_scenario(hop); }, {hop, "commands[0].gait", "hop"});
  // A motion's own gait over the robot config's.
  const auto bound = config::load_scenario(dir + "quadruped_bound_distributed.yaml");
  EXPECT_EQ(bound.config.gait.type, control::Gait::kBound);
  EXPECT_EQ(bound.config.gait.frequency, trot.config.gait.frequency);  // the rest: the config's
  const auto gallop = write_file(tmp, "gallop.yaml", head + "  - {t: 0}\ngait: {type: gallop}\n");
  expect_error([&] { config::load_scenario(gallop); }, {gallop, "gait.type", "gallop"});
  expect_error([&] { config::load_scenario(limit); }, {limit, "command_limits"});
  std::filesystem::remove_all(tmp);
}

TEST(ScenarioCommands, TheTriangularSpiral) {
  constexpr auto kSpiral = control::EndEffectorTrajectory::kTriangularSpiral;
  const std::string dir = std::string(CONCORD_CONFIG_DIR) + "/scenarios/";
  for (const char* name :
       {"arm_triangular_spiral_centralized.yaml", "arm_triangular_spiral_distributed.yaml"}) {
    const auto sc = config::load_scenario(dir + name);
    ASSERT_EQ(sc.commands.size(), 5u) << name;
    EXPECT_EQ(sc.config.gait.type, control::Gait::kStand);
    EXPECT_EQ(sc.commands[1].command.end_effector_trajectory, kSpiral);
    EXPECT_EQ(sc.commands[2].command.gait, control::Gait::kTrot);
    EXPECT_EQ(sc.commands[2].command.forward, 0.0);                      // in place
    EXPECT_EQ(sc.commands[2].command.end_effector_trajectory, kSpiral);  // carried
    EXPECT_FALSE(sc.commands[3].command.end_effector_trajectory);        // hold
    EXPECT_EQ(sc.commands[4].command.end_effector_trajectory, kSpiral);
    EXPECT_EQ(sc.commands[4].command.gait, control::Gait::kTrot);
  }
  const std::string tmp = ::testing::TempDir() + "concord_spiral";
  const std::string head = "config: " + std::string(CONCORD_CONFIG_DIR) +
                           "/aliengo_z1.yaml\nsolvers: [whole]\ncommands:\n";
  const auto radius =
      write_file(tmp, "radius.yaml",
                 head + "  - {t: 0, end_effector: {trajectory: triangular_spiral, radius: 0.1}}\n");
  expect_error([&] { config::load_scenario(radius); },
               {radius, "commands[0].end_effector", "triangular_spiral", "radius"});
  const auto square = write_file(tmp, "square.yaml",
                                 head + "  - {t: 0, end_effector: {trajectory: square_spiral}}\n");
  expect_error(
      [&] { config::load_scenario(square); },
      {square, "commands[0].end_effector.trajectory", "square_spiral", "triangular_spiral"});
  std::filesystem::remove_all(tmp);
}

TEST(ScenarioIncludes, MissingAndCyclicIncludesAreNamed) {
  const std::string tmp = ::testing::TempDir() + "concord_includes_bad";
  const auto missing = write_file(tmp, "missing.yaml", "include: nowhere.yaml\n");
  expect_error([&] { config::load_scenario(missing); }, {missing, "include", "nowhere.yaml"});
  const auto a = write_file(tmp, "a.yaml", "include: b.yaml\n");
  write_file(tmp, "b.yaml", "include: a.yaml\n");
  expect_error([&] { config::load_scenario(a); }, {"includes itself"});
  const auto bad = write_file(tmp, "bad.yaml", "include: {x: 1}\n");
  expect_error([&] { config::load_scenario(bad); }, {bad, "include", "list of files"});
  std::filesystem::remove_all(tmp);
}

// A robot config may include another and override its keys; the included file's model paths stay
// its own (config/aliengo_two_foot.yaml: aliengo.yaml with a longer horizon).
TEST(ConfigIncludes, TheTwoFootConfigIsTheQuadrupedWithALongerHorizon) {
  const config::Config base = config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml");
  const config::Config two =
      config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo_two_foot.yaml");
  EXPECT_EQ(two.robot.urdf, base.robot.urdf);
  EXPECT_EQ(two.robot.mjcf, base.robot.mjcf);
  EXPECT_EQ(two.robot.feet, base.robot.feet);
  EXPECT_EQ(two.ocp.stage_dt.size(), 41u);
  EXPECT_EQ(base.ocp.stage_dt.size(), 15u);
  EXPECT_EQ(two.ocp.friction_mu, base.ocp.friction_mu);  // kept from the included file
  EXPECT_EQ(two.gait.frequency, base.gait.frequency);
  const std::string tmp = ::testing::TempDir() + "concord_config_includes";
  std::filesystem::create_directories(tmp + "/sub");
  const std::string inc = tmp + "/sub/over.yaml";
  std::ofstream(inc) << "include: " << CONCORD_CONFIG_DIR << "/aliengo.yaml\n"
                     << "gait: {frequency: 2.0}\n";
  const config::Config over = config::load(inc);
  EXPECT_EQ(over.robot.urdf, base.robot.urdf);  // resolved beside aliengo.yaml, not sub/
  EXPECT_EQ(over.gait.frequency, 2.0);
  EXPECT_EQ(over.gait.duty, base.gait.duty);
  const std::string loop = tmp + "/loop.yaml";
  std::ofstream(loop) << "include: loop.yaml\n";
  expect_error([&] { config::load(loop); }, {loop, "includes itself"});
  std::filesystem::remove_all(tmp);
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
  const auto d = scenario_variant("dual", "coupling", "coupling: sharing\n  sharing_dual: mean");
  expect_error([&] { config::load_scenario(d); }, {d, "admm.sharing_dual", "mean", "common"});
  const auto scaled =
      scenario_variant("scaled", "coupling", "coupling: sharing\n  sharing_dual: scaled");
  EXPECT_EQ(config::load_scenario(scaled).admm.sharing_dual,
            config::AdmmConfig::SharingDual::kScaled);
  EXPECT_EQ(config::load_scenario(good).admm.sharing_dual,
            config::AdmmConfig::SharingDual::kCommon);  // the default
  for (const auto& f : {good, p, w, u, d, scaled}) std::filesystem::remove(f);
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

TEST(ScenarioErrors, IpoptIterationsPerAdmmIteration) {
  const auto good = scenario_variant("good3", "coupling", "coupling: sharing");
  EXPECT_EQ(config::load_scenario(good).admm.ipopt_iterations, 1);  // the real-time iteration
  const auto three =
      scenario_variant("ipopt3", "coupling", "coupling: sharing\n  ipopt_iterations: 3");
  EXPECT_EQ(config::load_scenario(three).admm.ipopt_iterations, 3);
  const auto zero =
      scenario_variant("ipopt0", "coupling", "coupling: sharing\n  ipopt_iterations: 0");
  expect_error([&] { config::load_scenario(zero); }, {zero, "admm", "iteration counts", ">= 1"});
  for (const auto& f : {good, three, zero}) std::filesystem::remove(f);
}

TEST(ScenarioIncludes, ARelativePathReachesTheIncludedConfigsFiles) {
  // A scenario named by a path relative to the working folder, whose robot config includes
  // another (aliengo_two_foot.yaml includes aliengo.yaml): the URDF is the included file's.
  const std::string absolute =
      std::string(CONCORD_CONFIG_DIR) + "/scenarios/quadruped_two_foot_walk_distributed.yaml";
  const std::string relative =
      std::filesystem::relative(absolute, std::filesystem::current_path()).string();
  ASSERT_FALSE(std::filesystem::path(relative).is_absolute());
  const config::Scenario s = config::load_scenario(relative);
  EXPECT_TRUE(std::filesystem::exists(s.config.robot.urdf)) << s.config.robot.urdf;
  EXPECT_EQ(std::filesystem::canonical(s.config.robot.urdf),
            std::filesystem::canonical(std::string(CONCORD_MODELS_DIR) + "/aliengo.urdf"));
}

TEST(ScenarioFallRule, TheKeyItsDefaultAndItsErrors) {
  // Without the key, docs/conventions.md's rule; the two-foot motions fall by roll alone.
  const auto plain = scenario_variant("fall_default", "coupling", "coupling: sharing");
  const control::FallRule d = config::load_scenario(plain).fall;
  EXPECT_EQ(control::to_string(d), "0.2,45,45");
  const std::string two_foot =
      std::string(CONCORD_CONFIG_DIR) + "/scenarios/quadruped_two_foot_walk_distributed.yaml";
  const control::FallRule r = config::load_scenario(two_foot).fall;
  EXPECT_EQ(r.max_roll, 45);
  EXPECT_EQ(r.max_pitch, 90);  // never: asin's range
  EXPECT_EQ(r.min_height, 0);
  const auto bad = scenario_variant("fall_bad", "coupling", "coupling: sharing");
  std::ofstream(bad, std::ios::app) << "fall: {max_roll: 0, max_pitch: 90}\n";
  expect_error([&] { config::load_scenario(bad); }, {bad, "fall", "(0, 90]"});
  // The programs' form of it (--fall-rule), and what it refuses.
  EXPECT_EQ(control::to_string(control::parse_fall_rule("0,45,90")), "0,45,90");
  for (const char* text : {"0.2,45", "0.2,45,45,1", "a,b,c", "0.2;45;45", "0.2,45,120", ""}) {
    EXPECT_THROW(control::parse_fall_rule(text), std::invalid_argument) << text;
  }
  for (const auto& f : {plain, bad}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace concord

// The coordinator process without its main: what it tells the launcher about a scenario
// (--print-scenario, one line per fact) and its exit codes for a listing, a check and a bad
// scenario. No LCM is opened.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/control/fall.hpp"
#include "coordinator/coordinator_process.hpp"

namespace concord {
namespace {

const std::string kScenarios = std::string(CONCORD_CONFIG_DIR) + "/scenarios/";

TEST(CoordinatorProcess, TheScenariosFactsOneLineEach) {
  const config::Scenario s = config::load_scenario(kScenarios + "quadruped_trot_distributed.yaml");
  const std::string facts = coordinator::scenario_facts(s);
  const std::string config = std::filesystem::absolute(s.config_path).lexically_normal().string();
  EXPECT_EQ(facts, "solvers front hind\nconfig " + config + "\nduration 10\nrate 100\nfall_rule " +
                       control::to_string(s.fall) + "\n");
  EXPECT_TRUE(std::filesystem::path(config).is_absolute());
}

TEST(CoordinatorProcess, ACentralizedScenarioHasOneSolverAndTheArmItsOwnConfig) {
  const config::Scenario s = config::load_scenario(kScenarios + "arm_trot_centralized.yaml");
  const std::string facts = coordinator::scenario_facts(s);
  EXPECT_EQ(facts.rfind("solvers ", 0), 0u);
  EXPECT_EQ(facts.find("solvers " + s.solvers[0] + "\n"), 0u) << facts;
  EXPECT_EQ(s.solvers.size(), 1u);
  EXPECT_NE(facts.find("aliengo_z1.yaml\n"), std::string::npos) << facts;
}

TEST(CoordinatorProcess, ExitCodesOfTheQueryTheCheckAndABadScenario) {
  coordinator::ProcessOptions o;
  o.scenario_path = kScenarios + "quadruped_trot_distributed.yaml";
  o.print_scenario = true;
  testing::internal::CaptureStdout();
  EXPECT_EQ(coordinator::run_coordinator(o, nullptr), 0);
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(printed.rfind("solvers front hind\n", 0), 0u) << printed;
  o.print_scenario = false;
  o.check = true;
  EXPECT_EQ(coordinator::run_coordinator(o, nullptr), 0);
  const std::string bad = testing::TempDir() + "/bad_scenario.yaml";
  std::ofstream(bad) << "include: [no_such_file.yaml]\n";
  o.scenario_path = bad;
  testing::internal::CaptureStderr();
  EXPECT_EQ(coordinator::run_coordinator(o, nullptr), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("concord_coordinator: "),
            std::string::npos);
}

}  // namespace
}  // namespace concord

// Where a program finds concord's data (common/paths/data_dir.hpp): CONCORD_DATA_DIR first, a
// folder without config/ refused by name, config/ and models/ with links resolved, a scenario file
// used as it is without any lookup, a scenario name found under config/scenarios. (The lookup
// relative to the executable, installed and in the build tree, is test_install_consumer's and
// every build-tree run of concord_closed_loop and concord_resolve.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/paths/data_dir.hpp"

namespace concord::paths {
namespace {

namespace fs = std::filesystem;

/// Sets CONCORD_DATA_DIR for one test and restores the environment after it.
class DataDir : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* old = std::getenv("CONCORD_DATA_DIR")) saved_ = old;
    had_ = std::getenv("CONCORD_DATA_DIR") != nullptr;
  }
  void TearDown() override {
    if (had_) {
      setenv("CONCORD_DATA_DIR", saved_.c_str(), 1);
    } else {
      unsetenv("CONCORD_DATA_DIR");
    }
  }
  static void set(const std::string& dir) { setenv("CONCORD_DATA_DIR", dir.c_str(), 1); }
  /// The source tree's data: the folder above config/.
  static std::string source_data() { return fs::path(CONCORD_CONFIG_DIR).parent_path().string(); }

 private:
  std::string saved_;
  bool had_ = false;
};

TEST_F(DataDir, TheEnvironmentVariableNamesIt) {
  set(source_data());
  EXPECT_EQ(data_dir(), source_data());
  EXPECT_EQ(config_dir(), fs::canonical(CONCORD_CONFIG_DIR).string());
  EXPECT_EQ(models_dir(), fs::canonical(CONCORD_MODELS_DIR).string());
}

TEST_F(DataDir, AFolderWithoutConfigIsRefusedByName) {
  const std::string nowhere = (fs::temp_directory_path() / "concord_no_data_dir_here").string();
  set(nowhere);
  try {
    data_dir();
    FAIL() << "no error for CONCORD_DATA_DIR=" << nowhere;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("CONCORD_DATA_DIR=" + nowhere + ": no config/"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(config_dir(), std::runtime_error);
}

TEST_F(DataDir, AScenarioFileIsUsedAsItIsWithoutALookup) {
  set((fs::temp_directory_path() / "concord_no_data_dir_here").string());  // would throw
  const std::string file =
      std::string(CONCORD_CONFIG_DIR) + "/scenarios/quadruped_trot_centralized.yaml";
  EXPECT_EQ(scenario_file(file), file);
}

TEST_F(DataDir, AScenarioNameIsFoundUnderConfigScenarios) {
  set(source_data());
  EXPECT_EQ(
      scenario_file("quadruped_trot_distributed"),
      fs::canonical(CONCORD_CONFIG_DIR).string() + "/scenarios/quadruped_trot_distributed.yaml");
  EXPECT_THROW(scenario_file("no_such_scenario"), std::invalid_argument);
}

}  // namespace
}  // namespace concord::paths

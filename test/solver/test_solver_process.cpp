// The solver process without its main: its exit codes for a check, a bad thread count and an
// unknown subsystem (no LCM is opened).
#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "solver/solver_process.hpp"

namespace concord {
namespace {

TEST(SolverProcess, ExitCodesOfTheCheckAndOfBadOptions) {
  const std::atomic<bool> stop{true};
  solver::ProcessOptions o;
  o.config_path = std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml";
  o.subsystem = "front";
  o.check = true;
  EXPECT_EQ(solver::run_solver(o, stop), 0);
  testing::internal::CaptureStderr();
  o.threads = 0;
  EXPECT_EQ(solver::run_solver(o, stop), 2);
  o.threads = 1;
  o.subsystem = "tail";
  EXPECT_EQ(solver::run_solver(o, stop), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("--threads 0: must be at least 1"), std::string::npos) << err;
  EXPECT_NE(err.find("tail"), std::string::npos) << err;
}

}  // namespace
}  // namespace concord

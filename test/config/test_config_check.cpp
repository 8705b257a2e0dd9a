// `concord_coordinator --check` on a scenario with an unknown key exits 2 naming it (the real
// program, as a user runs it before a launch); on the shipped scenario it exits 0.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

struct Outcome {
  int status = -1;
  std::string stderr_text;
};

Outcome check(const std::string& scenario) {
  const std::string err = ::testing::TempDir() + "concord_check_stderr.txt";
  const std::string command = std::string(CONCORD_COORDINATOR) + " --check --quiet --scenario '" +
                              scenario + "' >/dev/null 2>'" + err + "'";
  const int raw = std::system(command.c_str());
  Outcome o;
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  o.stderr_text = s.str();
  std::filesystem::remove(err);
  return o;
}

TEST(CoordinatorCheck, AnUnknownKeyExits2NamingItAndAGoodScenarioExits0) {
  const std::string shipped =
      std::string(CONCORD_CONFIG_DIR) + "/scenarios/quadruped_trot_distributed.yaml";
  const Outcome good = check(shipped);
  EXPECT_EQ(good.status, 0) << good.stderr_text;
  const std::string typo = ::testing::TempDir() + "concord_check_rhoo.yaml";
  std::ofstream(typo) << "include: " << shipped << "\nadmm: {rhoo: 1}\n";
  const Outcome bad = check(typo);
  EXPECT_EQ(bad.status, 2);
  for (const char* needle : {"admm.rhoo", "unknown key", "rho, sigma"})
    EXPECT_NE(bad.stderr_text.find(needle), std::string::npos) << bad.stderr_text;
  EXPECT_NE(bad.stderr_text.find(typo), std::string::npos) << bad.stderr_text;
  std::filesystem::remove(typo);
}

}  // namespace

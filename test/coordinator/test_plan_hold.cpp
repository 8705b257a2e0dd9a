// The plan-fallback rule: the last usable plan commands a missing solver's joints for plan_hold,
// named once per simulated second with the count; without a plan, or beyond it, it commands
// nothing (the coordinator's safe stop).
#include <gtest/gtest.h>

#include "coordinator/fault_rules/plan_hold.hpp"

namespace concord {
namespace {

using coordinator::PlanHold;

// 10 stages of 0.01 s; joints 1 and 3 of 4; q_plan[k] = k.
struct Fixture {
  std::vector<double> dt = std::vector<double>(10, 0.01);
  control::SubsystemSolution plan;
  control::JointCommand command;
  std::vector<control::HealthEvent> health;
  Fixture() {
    plan.joint_index = {1, 3};
    for (int k = 0; k <= 10; ++k) {
      plan.q_plan.push_back(Eigen::VectorXd::Constant(2, k));
      plan.v_plan.push_back(Eigen::VectorXd::Constant(2, 0.0));
      if (k < 10) plan.tau_plan.push_back(Eigen::VectorXd::Constant(2, 100.0 * k));
    }
    command.tau_ff = command.q_des = command.v_des = Eigen::VectorXd::Constant(4, -1);
  }
};

TEST(PlanHold, WithoutAPlanItCommandsNothing) {
  Fixture f;
  PlanHold rule("hind", f.dt, 0.05);
  EXPECT_EQ(rule.plan_time(), -1);
  EXPECT_FALSE(rule.command(0.0, "no answer", f.command, f.health));
  EXPECT_EQ(f.command.q_des[1], -1);
  EXPECT_TRUE(f.health.empty());
  EXPECT_EQ(rule.ran_out(),
            "hind has not answered usably since the start: it has no plan (plan_hold 0.05 s)");
}

TEST(PlanHold, CommandsFromTheLastPlanForPlanHoldThenRunsOut) {
  Fixture f;
  PlanHold rule("hind", f.dt, 0.05);
  rule.keep(f.plan, 1.00);
  EXPECT_EQ(rule.plan_time(), 1.00);
  // Two ticks on: the plan's stage 3 (its own command is stage 1).
  ASSERT_TRUE(rule.command(1.02, "no answer", f.command, f.health));
  // Stage times come from sums of dt (1.02 - 1.00 is not 0.02 exactly): equal to rounding, which
  // differs between builds (the sanitizer build's -O1 gave 5 ulps).
  EXPECT_NEAR(f.command.q_des[1], 3.0, 1e-9);
  EXPECT_NEAR(f.command.tau_ff[3], 200.0, 1e-9);
  EXPECT_EQ(f.command.q_des[0], -1);
  ASSERT_EQ(f.health.size(), 1u);
  EXPECT_EQ(f.health[0].kind, control::HealthKind::kFallback);
  EXPECT_EQ(f.health[0].detail,
            "no answer: its joints from its plan of t = 1.000 s (1 tick(s) from its plans since "
            "the last such line)");
  // Within the second: commanded, not named again.
  ASSERT_TRUE(rule.command(1.03, "an unusable answer", f.command, f.health));
  EXPECT_EQ(f.health.size(), 1u);
  // 0.05 s of hold: at 1.05 its command (one stage ahead, 0.06 s into the plan) lies beyond it.
  EXPECT_FALSE(rule.command(1.05, "no answer", f.command, f.health));
  EXPECT_EQ(rule.ran_out(),
            "hind has not answered usably since t = 1.000 s: its plan ran out (plan_hold 0.05 s)");
}

TEST(PlanHold, OneLinePerSecondWithTheCount) {
  Fixture f;
  f.dt = std::vector<double>(10, 1.0);  // a long horizon for this test's plan
  PlanHold long_rule("front", f.dt, 10.0);
  long_rule.keep(f.plan, 0.0);
  for (int n = 0; n < 30; ++n)
    ASSERT_TRUE(long_rule.command(0.1 * n, "no answer", f.command, f.health));
  // Lines at t = 0 (1 tick), 1.0 (10 ticks: 0.1 .. 1.0) and 2.0 (10 ticks).
  ASSERT_EQ(f.health.size(), 3u);
  EXPECT_NE(f.health[0].detail.find("(1 tick(s)"), std::string::npos);
  EXPECT_NE(f.health[1].detail.find("(10 tick(s)"), std::string::npos);
  EXPECT_NE(f.health[2].detail.find("(10 tick(s)"), std::string::npos);
}

TEST(PlanHold, AResetForgetsThePlan) {
  Fixture f;
  PlanHold rule("hind", f.dt, 0.05);
  rule.keep(f.plan, 1.0);
  rule.reset();
  EXPECT_EQ(rule.plan_time(), -1);
  EXPECT_FALSE(rule.command(1.0, "no answer", f.command, f.health));
}

}  // namespace
}  // namespace concord

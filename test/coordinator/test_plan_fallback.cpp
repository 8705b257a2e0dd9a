// The command from a subsystem's last plan while its answer is missing: which stage, the
// interpolation, the bound, and the joints it writes.

#include <gtest/gtest.h>

#include "coordinator/plan_fallback.hpp"

namespace concord {
namespace {

// Stages 0.01, 0.01, 0.01, 0.03, 0.03 s (t = 0, .01, .02, .03, .06, .09); joints 1 and 3 of 4;
// q_plan[k] = k, v_plan[k] = 10 k, tau_plan[k] = 100 k for both joints.
struct Fixture {
  std::vector<double> dt{0.01, 0.01, 0.01, 0.03, 0.03};
  control::SubsystemSolution plan;
  control::JointCommand command;
  Fixture() {
    plan.joint_index = {1, 3};
    for (int k = 0; k <= 5; ++k) {
      plan.q_plan.push_back(Eigen::VectorXd::Constant(2, k));
      plan.v_plan.push_back(Eigen::VectorXd::Constant(2, 10.0 * k));
      if (k < 5) plan.tau_plan.push_back(Eigen::VectorXd::Constant(2, 100.0 * k));
    }
    command.tau_ff = command.q_des = command.v_des = Eigen::VectorXd::Constant(4, -1);
    command.kp = command.kd = Eigen::VectorXd::Zero(4);
  }
};

TEST(PlanFallback, AtAgeZeroItIsTheAnswersOwnCommand) {
  Fixture f;
  ASSERT_TRUE(coordinator::command_from_plan(f.plan, f.dt, 0.0, 1.0, f.command));
  EXPECT_DOUBLE_EQ(f.command.q_des[1], 1.0);  // stage 1, as q_next
  EXPECT_DOUBLE_EQ(f.command.v_des[3], 10.0);
  EXPECT_DOUBLE_EQ(f.command.tau_ff[1], 0.0);  // interval 0, as tau
  EXPECT_EQ(f.command.q_des[0], -1);           // not its joint: untouched
  EXPECT_EQ(f.command.q_des[2], -1);
}

TEST(PlanFallback, ReadsThePlanAtTheTickAndInterpolates) {
  Fixture f;
  // Age 0.035 s: q at 0.045 s, half-way through the 0.03 s stage from 0.03 s: 3.5.
  ASSERT_TRUE(coordinator::command_from_plan(f.plan, f.dt, 0.035, 1.0, f.command));
  EXPECT_NEAR(f.command.q_des[1], 3.5, 1e-12);
  EXPECT_NEAR(f.command.v_des[1], 35.0, 1e-9);
  EXPECT_DOUBLE_EQ(f.command.tau_ff[3], 300.0);  // the torque of interval 3 (from 0.03 s)
}

TEST(PlanFallback, NothingBeyondTheHoldOrTheHorizon) {
  Fixture f;
  const control::JointCommand before = f.command;
  EXPECT_FALSE(coordinator::command_from_plan(f.plan, f.dt, 0.05, 0.055, f.command));
  EXPECT_TRUE(coordinator::command_from_plan(f.plan, f.dt, 0.04, 0.055, f.command));
  f.command = before;
  EXPECT_FALSE(coordinator::command_from_plan(f.plan, f.dt, 0.09, 1.0, f.command));  // horizon
  EXPECT_FALSE(coordinator::command_from_plan(f.plan, f.dt, -0.01, 1.0, f.command));
  control::SubsystemSolution empty;
  EXPECT_FALSE(coordinator::command_from_plan(empty, f.dt, 0.0, 1.0, f.command));
  EXPECT_EQ(f.command.q_des, before.q_des);
}

}  // namespace
}  // namespace concord

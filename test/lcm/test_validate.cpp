// validate(): every kind of fault is caught, with a message naming the field.

#include <limits>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "concord/lcm/validate.hpp"
#include "message_samples.hpp"

namespace concord::test {
namespace {

using lcmutil::validate;

constexpr int kJoints = 12;
constexpr int kFeet = 4;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Expects an error that contains every one of the given pieces.
void expect_error(const std::optional<std::string>& error,
                  std::initializer_list<const char*> parts) {
  ASSERT_TRUE(error.has_value()) << "no error reported";
  for (const char* part : parts) {
    EXPECT_NE(error->find(part), std::string::npos) << "'" << part << "' not in: " << *error;
  }
}

class ValidateRobotState : public ::testing::Test {
 protected:
  std::mt19937_64 rng_{7};
  concord::robot_state_t msg_ = random_robot_state(rng_, kJoints, kFeet);
};

TEST_F(ValidateRobotState, AcceptsAValidMessage) {
  EXPECT_EQ(validate(msg_, kJoints), std::nullopt);
  EXPECT_EQ(validate(msg_, kJoints, kFeet), std::nullopt);
  EXPECT_EQ(validate(msg_, -1), std::nullopt);
}

TEST_F(ValidateRobotState, WrongJointCount) {
  expect_error(validate(msg_, kJoints + 1), {"robot_state_t.num_joints", "12", "expected 13"});
}

TEST_F(ValidateRobotState, NegativeCount) {
  msg_.num_feet = -2;
  msg_.contact.clear();
  expect_error(validate(msg_, kJoints), {"robot_state_t.num_feet", "-2"});
}

TEST_F(ValidateRobotState, WrongFootCount) {
  expect_error(validate(msg_, kJoints, 2), {"robot_state_t.num_feet", "expected 2"});
}

TEST_F(ValidateRobotState, ArraySizeDiffersFromCount) {
  msg_.v.pop_back();
  expect_error(validate(msg_, kJoints), {"robot_state_t.v", "11 entries", "num_joints is 12"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.contact.push_back(1);
  expect_error(validate(msg_, kJoints), {"robot_state_t.contact", "5 entries", "num_feet is 4"});
}

TEST_F(ValidateRobotState, NanAndInf) {
  msg_.q[3] = kNan;
  expect_error(validate(msg_, kJoints), {"robot_state_t.q[3]", "nan"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.tau[11] = -kInf;
  expect_error(validate(msg_, kJoints), {"robot_state_t.tau[11]", "inf"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.base_angular_velocity[2] = kInf;
  expect_error(validate(msg_, kJoints), {"robot_state_t.base_angular_velocity[2]", "inf"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.sim_time = kNan;
  expect_error(validate(msg_, kJoints), {"robot_state_t.sim_time"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.base_quaternion[0] = kNan;
  expect_error(validate(msg_, kJoints), {"robot_state_t.base_quaternion[0]", "nan"});
}

TEST_F(ValidateRobotState, NonUnitQuaternion) {
  const double w = msg_.base_quaternion[0];
  const double x = msg_.base_quaternion[1];
  const double y = msg_.base_quaternion[2];
  const double z = msg_.base_quaternion[3];
  auto scale = [&](double s) {
    msg_.base_quaternion[0] = s * w;
    msg_.base_quaternion[1] = s * x;
    msg_.base_quaternion[2] = s * y;
    msg_.base_quaternion[3] = s * z;
  };
  scale(1.0 + 0.5e-6);
  EXPECT_EQ(validate(msg_, kJoints), std::nullopt);
  scale(1.0 - 0.5e-6);
  EXPECT_EQ(validate(msg_, kJoints), std::nullopt);
  scale(1.0 + 2e-6);
  expect_error(validate(msg_, kJoints), {"robot_state_t.base_quaternion", "norm"});
  scale(0.0);
  expect_error(validate(msg_, kJoints), {"robot_state_t.base_quaternion", "norm 0"});
}

TEST_F(ValidateRobotState, ContactFlagNotBoolean) {
  msg_.contact[1] = 2;
  expect_error(validate(msg_, kJoints), {"robot_state_t.contact[1]", "2"});
}

class ValidateJointCommand : public ::testing::Test {
 protected:
  std::mt19937_64 rng_{8};
  concord::joint_command_t msg_ = random_joint_command(rng_, kJoints);
};

TEST_F(ValidateJointCommand, AcceptsAValidMessage) {
  EXPECT_EQ(validate(msg_, kJoints), std::nullopt);
  msg_.mode = concord::joint_command_t::MODE_DAMPING;
  EXPECT_EQ(validate(msg_, kJoints), std::nullopt);
}

TEST_F(ValidateJointCommand, WrongJointCount) {
  expect_error(validate(msg_, 6), {"joint_command_t.num_joints", "12", "expected 6"});
}

TEST_F(ValidateJointCommand, ArraySizeDiffersFromCount) {
  msg_.kd.resize(3);
  expect_error(validate(msg_, kJoints), {"joint_command_t.kd", "3 entries", "num_joints is 12"});
  msg_ = random_joint_command(rng_, kJoints);
  msg_.tau_ff.clear();
  expect_error(validate(msg_, kJoints), {"joint_command_t.tau_ff", "0 entries"});
}

TEST_F(ValidateJointCommand, NanAndInf) {
  msg_.q_des[5] = kNan;
  expect_error(validate(msg_, kJoints), {"joint_command_t.q_des[5]", "nan"});
  msg_ = random_joint_command(rng_, kJoints);
  msg_.tau_ff[0] = kInf;
  expect_error(validate(msg_, kJoints), {"joint_command_t.tau_ff[0]", "inf"});
  msg_ = random_joint_command(rng_, kJoints);
  msg_.kp[7] = kNan;
  expect_error(validate(msg_, kJoints), {"joint_command_t.kp[7]", "nan"});
}

TEST_F(ValidateJointCommand, NegativeGain) {
  msg_.kd[2] = -0.5;
  expect_error(validate(msg_, kJoints), {"joint_command_t.kd[2]", "-0.5", "negative"});
}

TEST_F(ValidateJointCommand, UnknownMode) {
  msg_.mode = 7;
  expect_error(validate(msg_, kJoints), {"joint_command_t.mode", "7"});
}

}  // namespace
}  // namespace concord::test

// find_error(): every kind of fault is caught, with a message naming the field.

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "concord/lcm/decode.hpp"
#include "concord/lcm/validate.hpp"
#include "message_samples.hpp"

// find_error() runs on every message: it must allocate nothing when it accepts one. The program's
// operator new (common/lcm/src/decode_guard.cpp) counts allocations.
namespace {
long allocations() { return static_cast<long>(concord::lcmutil::allocation_count()); }
}  // namespace

namespace concord::test {
namespace {

using lcmutil::find_error;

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
  EXPECT_EQ(find_error(msg_, kJoints), std::nullopt);
  EXPECT_EQ(find_error(msg_, kJoints, kFeet), std::nullopt);
  EXPECT_EQ(find_error(msg_, -1), std::nullopt);
}

TEST_F(ValidateRobotState, WrongJointCount) {
  expect_error(find_error(msg_, kJoints + 1), {"robot_state_t.num_joints", "12", "expected 13"});
}

TEST_F(ValidateRobotState, NegativeCount) {
  msg_.num_feet = -2;
  msg_.contact.clear();
  expect_error(find_error(msg_, kJoints), {"robot_state_t.num_feet", "-2"});
}

TEST_F(ValidateRobotState, WrongFootCount) {
  expect_error(find_error(msg_, kJoints, 2), {"robot_state_t.num_feet", "expected 2"});
}

TEST_F(ValidateRobotState, ArraySizeDiffersFromCount) {
  msg_.v.pop_back();
  expect_error(find_error(msg_, kJoints), {"robot_state_t.v", "11 entries", "num_joints is 12"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.contact.push_back(1);
  expect_error(find_error(msg_, kJoints), {"robot_state_t.contact", "5 entries", "num_feet is 4"});
}

TEST_F(ValidateRobotState, NanAndInf) {
  msg_.q[3] = kNan;
  expect_error(find_error(msg_, kJoints), {"robot_state_t.q[3]", "nan"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.tau[11] = -kInf;
  expect_error(find_error(msg_, kJoints), {"robot_state_t.tau[11]", "inf"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.base_angular_velocity[2] = kInf;
  expect_error(find_error(msg_, kJoints), {"robot_state_t.base_angular_velocity[2]", "inf"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.sim_time = kNan;
  expect_error(find_error(msg_, kJoints), {"robot_state_t.sim_time"});
  msg_ = random_robot_state(rng_, kJoints, kFeet);
  msg_.base_quaternion[0] = kNan;
  expect_error(find_error(msg_, kJoints), {"robot_state_t.base_quaternion[0]", "nan"});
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
  EXPECT_EQ(find_error(msg_, kJoints), std::nullopt);
  scale(1.0 - 0.5e-6);
  EXPECT_EQ(find_error(msg_, kJoints), std::nullopt);
  scale(1.0 + 2e-6);
  expect_error(find_error(msg_, kJoints), {"robot_state_t.base_quaternion", "norm"});
  scale(0.0);
  expect_error(find_error(msg_, kJoints), {"robot_state_t.base_quaternion", "norm 0"});
}

TEST_F(ValidateRobotState, ContactFlagNotBoolean) {
  msg_.contact[1] = 2;
  expect_error(find_error(msg_, kJoints), {"robot_state_t.contact[1]", "2"});
}

class ValidateJointCommand : public ::testing::Test {
 protected:
  std::mt19937_64 rng_{8};
  concord::joint_command_t msg_ = random_joint_command(rng_, kJoints);
};

TEST_F(ValidateJointCommand, AcceptsAValidMessage) {
  EXPECT_EQ(find_error(msg_, kJoints), std::nullopt);
  msg_.mode = concord::joint_command_t::MODE_DAMPING;
  EXPECT_EQ(find_error(msg_, kJoints), std::nullopt);
}

TEST_F(ValidateJointCommand, WrongJointCount) {
  expect_error(find_error(msg_, 6), {"joint_command_t.num_joints", "12", "expected 6"});
}

TEST_F(ValidateJointCommand, ArraySizeDiffersFromCount) {
  msg_.kd.resize(3);
  expect_error(find_error(msg_, kJoints), {"joint_command_t.kd", "3 entries", "num_joints is 12"});
  msg_ = random_joint_command(rng_, kJoints);
  msg_.tau_ff.clear();
  expect_error(find_error(msg_, kJoints), {"joint_command_t.tau_ff", "0 entries"});
}

TEST_F(ValidateJointCommand, NanAndInf) {
  msg_.q_des[5] = kNan;
  expect_error(find_error(msg_, kJoints), {"joint_command_t.q_des[5]", "nan"});
  msg_ = random_joint_command(rng_, kJoints);
  msg_.tau_ff[0] = kInf;
  expect_error(find_error(msg_, kJoints), {"joint_command_t.tau_ff[0]", "inf"});
  msg_ = random_joint_command(rng_, kJoints);
  msg_.kp[7] = kNan;
  expect_error(find_error(msg_, kJoints), {"joint_command_t.kp[7]", "nan"});
}

TEST_F(ValidateJointCommand, NegativeGain) {
  msg_.kd[2] = -0.5;
  expect_error(find_error(msg_, kJoints), {"joint_command_t.kd[2]", "-0.5", "negative"});
}

TEST_F(ValidateJointCommand, UnknownMode) {
  msg_.mode = 7;
  expect_error(find_error(msg_, kJoints), {"joint_command_t.mode", "7"});
}

// Scales the 4 entries at quat by s (to make a quaternion slightly or grossly non-unit).
void scale_quaternion(double* quat, double s) {
  for (int i = 0; i < 4; ++i) {
    quat[i] *= s;
  }
}

// --- admm_iterate_t ---

constexpr int kStages = kSampleStages;
constexpr int kQ = kSampleQ;
constexpr int kV = kSampleV;

class ValidateAdmmIterate : public ::testing::Test {
 protected:
  void reset() { msg_ = random_admm_iterate(rng_); }
  std::optional<std::string> check() { return find_error(msg_, kStages, kQ, kV, kFeet); }

  std::mt19937_64 rng_{9};
  concord::admm_iterate_t msg_ = random_admm_iterate(rng_);
};

TEST_F(ValidateAdmmIterate, AcceptsAValidMessage) {
  EXPECT_EQ(check(), std::nullopt);
  EXPECT_EQ(find_error(msg_), std::nullopt);
  EXPECT_EQ(find_error(msg_, kStages), std::nullopt);
  EXPECT_EQ(find_error(msg_, -1, -1, -1, kFeet), std::nullopt);
  // All counts zero: an empty but well-formed message.
  EXPECT_EQ(find_error(random_admm_iterate(rng_, 0, 0, 0, 0)), std::nullopt);
  // Feet without stages, stages without feet.
  EXPECT_EQ(find_error(random_admm_iterate(rng_, 0, kQ, kV, kFeet)), std::nullopt);
  EXPECT_EQ(find_error(random_admm_iterate(rng_, kStages, kQ, kV, 0)), std::nullopt);
  // The centralized problem: no ADMM terms.
  msg_.rho = 0.0;
  msg_.sigma = 0.0;
  msg_.time_budget = 0.0;
  EXPECT_EQ(check(), std::nullopt);
}

TEST_F(ValidateAdmmIterate, WrongCounts) {
  expect_error(find_error(msg_, 21), {"admm_iterate_t.num_stages", "16", "expected 21"});
  expect_error(find_error(msg_, kStages, 25), {"admm_iterate_t.num_q", "19", "expected 25"});
  expect_error(find_error(msg_, kStages, kQ, 24), {"admm_iterate_t.num_v", "18", "expected 24"});
  expect_error(find_error(msg_, kStages, kQ, kV, 2),
               {"admm_iterate_t.num_feet", "4", "expected 2"});
  msg_.num_feet = -1;
  expect_error(find_error(msg_), {"admm_iterate_t.num_feet is -1"});
}

TEST_F(ValidateAdmmIterate, FlatArrayShorterThanItsCount) {
  msg_.q.pop_back();
  expect_error(check(), {"admm_iterate_t.q", "18 entries", "num_q is 19"});
  reset();
  msg_.nominal_force.resize(3);
  expect_error(check(), {"admm_iterate_t.nominal_force", "3 entries", "num_stages is 16"});
}

TEST_F(ValidateAdmmIterate, NestedArrayWithTooFewRows) {
  msg_.base_position.pop_back();
  expect_error(check(), {"admm_iterate_t.base_position", "15 entries", "num_stages is 16"});
  reset();
  msg_.foot_position.clear();
  expect_error(check(), {"admm_iterate_t.foot_position", "0 entries", "num_stages is 16"});
}

TEST_F(ValidateAdmmIterate, NestedRowOfWrongLength) {
  msg_.base_position[5].pop_back();
  expect_error(check(), {"admm_iterate_t.base_position[5] has 2 entries, must have 3"});
  reset();
  msg_.base_quaternion[15].push_back(0.0);
  expect_error(check(), {"admm_iterate_t.base_quaternion[15] has 5 entries, must have 4"});
  reset();
  msg_.wrench[0].resize(5);
  expect_error(check(), {"admm_iterate_t.wrench[0] has 5 entries, must have 6"});
  reset();
  msg_.z[3].clear();
  expect_error(check(), {"admm_iterate_t.z[3] has 0 entries, must have 6"});
  reset();
  msg_.y[9].resize(7);
  expect_error(check(), {"admm_iterate_t.y[9] has 7 entries, must have 6"});
  // Rows whose length is a count.
  reset();
  msg_.contact[3].pop_back();
  expect_error(check(), {"admm_iterate_t.contact[3] has 3 entries but num_feet is 4"});
  reset();
  msg_.held_up[1].push_back(0);
  expect_error(check(), {"admm_iterate_t.held_up[1] has 5 entries but num_feet is 4"});
  reset();
  msg_.foot_position[2].pop_back();
  expect_error(check(), {"admm_iterate_t.foot_position[2] has 3 entries but num_feet is 4"});
  // And the third level.
  reset();
  msg_.foot_position[2][1].pop_back();
  expect_error(check(), {"admm_iterate_t.foot_position[2][1] has 2 entries, must have 3"});
}

TEST_F(ValidateAdmmIterate, NanAndInf) {
  msg_.q[7] = kNan;
  expect_error(check(), {"admm_iterate_t.q[7] is nan"});
  reset();
  msg_.base_position[5][2] = kNan;
  expect_error(check(), {"admm_iterate_t.base_position[5][2] is nan"});
  reset();
  msg_.base_quaternion[1][0] = kNan;
  expect_error(check(), {"admm_iterate_t.base_quaternion[1][0] is nan"});
  reset();
  msg_.foot_position[3][1][2] = -kInf;
  expect_error(check(), {"admm_iterate_t.foot_position[3][1][2] is -inf"});
  reset();
  msg_.end_effector_position[5][0] = kNan;
  expect_error(check(), {"admm_iterate_t.end_effector_position[5][0] is nan"});
  reset();
  msg_.twist_weight[4] = kNan;
  expect_error(check(), {"admm_iterate_t.twist_weight[4] is nan"});
  reset();
  msg_.wrench[14][5] = kInf;
  expect_error(check(), {"admm_iterate_t.wrench[14][5] is inf"});
  reset();
  msg_.sim_time = kNan;
  expect_error(check(), {"admm_iterate_t.sim_time is nan"});
  reset();
  msg_.time_budget = kNan;
  expect_error(check(), {"admm_iterate_t.time_budget is nan"});
}

TEST_F(ValidateAdmmIterate, NonUnitQuaternions) {
  scale_quaternion(msg_.base_quaternion[7].data(), 1.0 + 0.5e-6);
  EXPECT_EQ(check(), std::nullopt);
  scale_quaternion(msg_.base_quaternion[7].data(), 1.0 + 2e-6);
  expect_error(check(), {"admm_iterate_t.base_quaternion[7] has norm"});
  reset();
  scale_quaternion(msg_.q.data() + 3, 0.0);
  expect_error(check(), {"admm_iterate_t.q[3..6] has norm 0"});
  // A q without a floating base part is not checked for one.
  EXPECT_EQ(find_error(random_admm_iterate(rng_, kStages, 6, 6, kFeet)), std::nullopt);
}

TEST_F(ValidateAdmmIterate, ContactAndHeldUpNotBoolean) {
  msg_.contact[2][1] = 2;
  expect_error(check(), {"admm_iterate_t.contact[2][1] is 2, must be 0 or 1"});
  reset();
  msg_.contact[0][0] = -1;
  expect_error(check(), {"admm_iterate_t.contact[0][0] is -1"});
  reset();
  msg_.held_up[4][2] = 3;
  expect_error(check(), {"admm_iterate_t.held_up[4][2] is 3, must be 0 or 1"});
}

TEST_F(ValidateAdmmIterate, EndEffectorFrameCountAndValue) {
  msg_.end_effector_frame.pop_back();
  expect_error(check(), {"admm_iterate_t.end_effector_frame", "15 entries", "num_stages is 16"});
  reset();
  msg_.end_effector_frame[4] = 2;
  expect_error(check(), {"admm_iterate_t.end_effector_frame[4] is 2", "EE_FRAME_WORLD"});
  reset();
  msg_.end_effector_frame.assign(msg_.end_effector_frame.size(),
                                 concord::admm_iterate_t::EE_FRAME_WORLD);
  EXPECT_EQ(check(), std::nullopt);
}

TEST_F(ValidateAdmmIterate, NegativeWeightsBudgetsAndIterations) {
  msg_.rho = -1.0;
  expect_error(check(), {"admm_iterate_t.rho is -1", "negative"});
  reset();
  msg_.sigma = -0.25;
  expect_error(check(), {"admm_iterate_t.sigma is -0.25"});
  reset();
  msg_.wrench_weight = -3.0;
  expect_error(check(), {"admm_iterate_t.wrench_weight is -3"});
  reset();
  msg_.twist_weight[0] = -2.0;
  expect_error(check(), {"admm_iterate_t.twist_weight[0] is -2"});
  reset();
  msg_.nominal_force[4] = -1.0;
  expect_error(check(), {"admm_iterate_t.nominal_force[4] is -1"});
  reset();
  msg_.time_budget = -0.001;
  expect_error(check(), {"admm_iterate_t.time_budget is -0.001"});
  reset();
  msg_.iteration = -1;
  expect_error(check(), {"admm_iterate_t.iteration is -1"});
  reset();
  msg_.max_ipopt_iterations = -3;
  expect_error(check(), {"admm_iterate_t.max_ipopt_iterations is -3"});
}

TEST_F(ValidateAdmmIterate, StructureIsReportedBeforeValues) {
  msg_.q[0] = kNan;
  msg_.wrench[2].pop_back();
  expect_error(check(), {"admm_iterate_t.wrench[2]"});
}

// LCM 1.3.1's decode keeps the old rows of contact when num_feet decodes as 0 (see decode.hpp):
// a message reused for decoding is caught by find_error().
TEST_F(ValidateAdmmIterate, CatchesRowsLeftOverByDecode) {
  const concord::admm_iterate_t no_feet = random_admm_iterate(rng_, kStages, kQ, kV, 0);
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(no_feet.getEncodedSize()));
  ASSERT_EQ(no_feet.encode(buffer.data(), 0, static_cast<int>(buffer.size())),
            static_cast<int>(buffer.size()));
  ASSERT_EQ(lcmutil::decode(buffer.data(), static_cast<int>(buffer.size()), msg_), std::nullopt);
  expect_error(find_error(msg_), {"admm_iterate_t.contact[0] has 4 entries but num_feet is 0"});
  concord::admm_iterate_t fresh;
  ASSERT_EQ(lcmutil::decode(buffer.data(), static_cast<int>(buffer.size()), fresh), std::nullopt);
  EXPECT_EQ(find_error(fresh), std::nullopt);
}

// --- subsystem_solution_t ---

class ValidateSubsystemSolution : public ::testing::Test {
 protected:
  void reset() { msg_ = random_subsystem_solution(rng_); }
  std::optional<std::string> check() { return find_error(msg_, kStages, kJoints); }

  std::mt19937_64 rng_{10};
  concord::subsystem_solution_t msg_ = random_subsystem_solution(rng_);
};

TEST_F(ValidateSubsystemSolution, AcceptsAValidMessage) {
  EXPECT_EQ(check(), std::nullopt);
  EXPECT_EQ(find_error(msg_), std::nullopt);
  EXPECT_EQ(find_error(msg_, kStages), std::nullopt);
  EXPECT_EQ(find_error(random_subsystem_solution(rng_, 0, 0)), std::nullopt);
  msg_.usable = 0;
  msg_.status = -199;  // any Ipopt status
  EXPECT_EQ(check(), std::nullopt);
}

TEST_F(ValidateSubsystemSolution, WrongCounts) {
  expect_error(find_error(msg_, 11), {"subsystem_solution_t.num_stages", "16", "expected 11"});
  expect_error(find_error(msg_, kStages, 6), {"subsystem_solution_t.num_joints", "expected 6"});
  msg_.num_joints = -12;
  expect_error(find_error(msg_), {"subsystem_solution_t.num_joints is -12"});
}

TEST_F(ValidateSubsystemSolution, IntervalsOneFewerThanStages) {
  msg_.num_intervals = kStages;
  expect_error(check(), {"subsystem_solution_t.num_intervals is 16", "expected 15"});
}

TEST_F(ValidateSubsystemSolution, ArraysShorterThanTheirCounts) {
  msg_.mobility.pop_back();
  expect_error(check(), {"subsystem_solution_t.mobility", "14 entries", "num_intervals is 15"});
  reset();
  msg_.joint_index.pop_back();
  expect_error(check(), {"subsystem_solution_t.joint_index", "11 entries", "num_joints is 12"});
  reset();
  msg_.v_next.clear();
  expect_error(check(), {"subsystem_solution_t.v_next", "0 entries", "num_joints is 12"});
}

TEST_F(ValidateSubsystemSolution, NestedRowOfWrongLength) {
  msg_.base_pose[3].pop_back();
  expect_error(check(), {"subsystem_solution_t.base_pose[3] has 6 entries, must have 7"});
  reset();
  msg_.mobility[0].resize(20);
  expect_error(check(), {"subsystem_solution_t.mobility[0] has 20 entries, must have 21"});
  reset();
  msg_.base_twist[15].push_back(1.0);
  expect_error(check(), {"subsystem_solution_t.base_twist[15] has 7 entries, must have 6"});
  reset();
  msg_.free_twist[8].resize(3);
  expect_error(check(), {"subsystem_solution_t.free_twist[8] has 3 entries, must have 6"});
  reset();
  msg_.wrench[3].resize(7);
  expect_error(check(), {"subsystem_solution_t.wrench[3] has 7 entries, must have 6"});
}

TEST_F(ValidateSubsystemSolution, NanAndInf) {
  msg_.cost = kNan;
  expect_error(check(), {"subsystem_solution_t.cost is nan"});
  reset();
  msg_.mobility[4][20] = kNan;
  expect_error(check(), {"subsystem_solution_t.mobility[4][20] is nan"});
  reset();
  msg_.wrench[1][2] = kInf;
  expect_error(check(), {"subsystem_solution_t.wrench[1][2] is inf"});
  reset();
  msg_.base_pose[2][0] = kInf;
  expect_error(check(), {"subsystem_solution_t.base_pose[2][0] is inf"});
  reset();
  msg_.v_next[11] = kNan;
  expect_error(check(), {"subsystem_solution_t.v_next[11] is nan"});
  reset();
  msg_.eval_time = kNan;
  expect_error(check(), {"subsystem_solution_t.eval_time is nan"});
  // Also when the solver says the iterate is unusable: it must send finite numbers.
  reset();
  msg_.usable = 0;
  msg_.tau[0] = kNan;
  expect_error(check(), {"subsystem_solution_t.tau[0] is nan"});
}

TEST_F(ValidateSubsystemSolution, NonUnitQuaternionInBasePose) {
  scale_quaternion(msg_.base_pose[9].data() + 3, 1.0 - 0.5e-6);
  EXPECT_EQ(check(), std::nullopt);
  scale_quaternion(msg_.base_pose[9].data() + 3, 1.0 - 2e-6);
  expect_error(check(), {"subsystem_solution_t.base_pose[9][3..6] has norm"});
}

TEST_F(ValidateSubsystemSolution, FlagsCountsAndDurations) {
  msg_.usable = 2;
  expect_error(check(), {"subsystem_solution_t.usable is 2, must be 0 or 1"});
  reset();
  msg_.ipopt_iterations = -1;
  expect_error(check(), {"subsystem_solution_t.ipopt_iterations is -1"});
  reset();
  msg_.iteration = -1;
  expect_error(check(), {"subsystem_solution_t.iteration is -1"});
  reset();
  msg_.solve_time = -1e-3;
  expect_error(check(), {"subsystem_solution_t.solve_time is -0.001", "negative"});
  reset();
  msg_.receive_to_send = -1.0;
  expect_error(check(), {"subsystem_solution_t.receive_to_send is -1"});
  reset();
  msg_.max_dynamics_residual = -1.0;
  expect_error(check(), {"subsystem_solution_t.max_dynamics_residual is -1"});
}

TEST_F(ValidateSubsystemSolution, JointIndices) {
  msg_.joint_index[4] = -1;
  expect_error(check(), {"subsystem_solution_t.joint_index[4] is -1", "negative"});
  reset();
  msg_.joint_index[7] = msg_.joint_index[2];
  expect_error(check(), {"subsystem_solution_t.joint_index[7]", "as is", "joint_index[2]"});
}

// --- admm_status_t ---

class ValidateAdmmStatus : public ::testing::Test {
 protected:
  void reset() { msg_ = random_admm_status(rng_); }

  std::mt19937_64 rng_{12};
  concord::admm_status_t msg_ = random_admm_status(rng_);
};

TEST_F(ValidateAdmmStatus, AcceptsAValidMessage) {
  EXPECT_EQ(find_error(msg_), std::nullopt);
  EXPECT_EQ(find_error(random_admm_status(rng_, 0, 0)), std::nullopt);
  for (std::int8_t reason = 0; reason <= 4; ++reason) {
    msg_.stop_reason = reason;
    EXPECT_EQ(find_error(msg_), std::nullopt) << int(reason);
  }
}

TEST_F(ValidateAdmmStatus, Sizes) {
  msg_.dual_residual.pop_back();
  expect_error(find_error(msg_),
               {"admm_status_t.dual_residual", "4 entries", "num_iterations is 5"});
  reset();
  msg_.subsystems.emplace_back("arm");
  expect_error(find_error(msg_), {"admm_status_t.subsystems", "3 entries", "num_subsystems is 2"});
  reset();
  msg_.num_iterations = -1;
  expect_error(find_error(msg_), {"admm_status_t.num_iterations is -1"});
}

TEST_F(ValidateAdmmStatus, Values) {
  msg_.rho[2] = kNan;
  expect_error(find_error(msg_), {"admm_status_t.rho[2] is nan"});
  reset();
  msg_.primal_residual[0] = -1.0;
  expect_error(find_error(msg_), {"admm_status_t.primal_residual[0] is -1"});
  reset();
  msg_.converged = 3;
  expect_error(find_error(msg_), {"admm_status_t.converged is 3"});
  reset();
  msg_.stop_reason = 5;
  expect_error(find_error(msg_), {"admm_status_t.stop_reason is 5"});
  msg_.stop_reason = -1;
  expect_error(find_error(msg_), {"admm_status_t.stop_reason is -1"});
  reset();
  msg_.missing_answers = -1;
  expect_error(find_error(msg_), {"admm_status_t.missing_answers is -1"});
  reset();
  msg_.dropped_messages = -7;
  expect_error(find_error(msg_), {"admm_status_t.dropped_messages is -7"});
  reset();
  msg_.iteration = -2;
  expect_error(find_error(msg_), {"admm_status_t.iteration is -2"});
}

// --- mpc_timing_t ---

class ValidateMpcTiming : public ::testing::Test {
 protected:
  void reset() { msg_ = random_mpc_timing(rng_); }

  std::mt19937_64 rng_{13};
  concord::mpc_timing_t msg_ = random_mpc_timing(rng_);
};

TEST_F(ValidateMpcTiming, AcceptsAValidMessage) {
  EXPECT_EQ(find_error(msg_), std::nullopt);
  EXPECT_EQ(find_error(random_mpc_timing(rng_, 0, 0)), std::nullopt);
}

TEST_F(ValidateMpcTiming, Sizes) {
  msg_.solver_busy_time.pop_back();
  expect_error(find_error(msg_),
               {"mpc_timing_t.solver_busy_time", "1 entries", "num_subsystems is 2"});
  reset();
  msg_.round_trip.resize(9);
  expect_error(find_error(msg_), {"mpc_timing_t.round_trip", "9 entries", "num_iterations is 5"});
}

TEST_F(ValidateMpcTiming, Durations) {
  msg_.sim_time = kNan;
  expect_error(find_error(msg_), {"mpc_timing_t.sim_time is nan"});
  reset();
  msg_.tick_time = -1e-6;
  expect_error(find_error(msg_), {"mpc_timing_t.tick_time", "negative"});
  reset();
  msg_.reference_time = kInf;
  expect_error(find_error(msg_), {"mpc_timing_t.reference_time is inf"});
  reset();
  msg_.coordinator_time = -1.0;
  expect_error(find_error(msg_), {"mpc_timing_t.coordinator_time is -1"});
  reset();
  msg_.solve_time[1] = -0.5;
  expect_error(find_error(msg_), {"mpc_timing_t.solve_time[1] is -0.5"});
  reset();
  msg_.critical_compute[3] = kNan;
  expect_error(find_error(msg_), {"mpc_timing_t.critical_compute[3] is nan"});
  reset();
  msg_.round_trip[4] = -1.0;
  expect_error(find_error(msg_), {"mpc_timing_t.round_trip[4] is -1"});
}

// --- all types ---

TEST(Validate, AcceptingAllocatesNothing) {
  std::mt19937_64 rng(16);
  const concord::robot_state_t state = random_robot_state(rng, kJoints, kFeet);
  const concord::joint_command_t command = random_joint_command(rng, kJoints);
  const concord::admm_iterate_t iterate = random_admm_iterate(rng);
  const concord::subsystem_solution_t solution = random_subsystem_solution(rng);
  const concord::admm_status_t status = random_admm_status(rng);
  const concord::mpc_timing_t timing = random_mpc_timing(rng);
  const concord::sim_control_t control = random_sim_control(rng);
  const long before = allocations();
  bool all_valid = true;
  all_valid = all_valid && !find_error(state, kJoints, kFeet);
  all_valid = all_valid && !find_error(command, kJoints);
  all_valid = all_valid && !find_error(iterate, kStages, kQ, kV, kFeet);
  all_valid = all_valid && !find_error(solution, kStages, kJoints);
  all_valid = all_valid && !find_error(status);
  all_valid = all_valid && !find_error(timing);
  all_valid = all_valid && !find_error(control);
  const long after = allocations();
  EXPECT_TRUE(all_valid);
  EXPECT_EQ(after - before, 0);
  // The counter works: a rejection builds its message.
  concord::admm_iterate_t bad = iterate;
  bad.rho = kNan;
  const long before_bad = allocations();
  EXPECT_TRUE(find_error(bad).has_value());
  EXPECT_GT(allocations() - before_bad, 0);
}

// A string with a NUL inside decodes (the length prefix counts it) but cannot be encoded again:
// encode() stops at the NUL while getEncodedSize() counts the whole string (test/fuzz found it).
TEST(Validate, StringsWithANulByteAreRejected) {
  const std::string nul("te\0leop", 7);
  std::mt19937_64 rng(17);
  concord::robot_state_t state = random_robot_state(rng, kJoints, kFeet);
  state.num_floor_contacts = 2;
  state.floor_contacts = {"trunk", nul};
  expect_error(find_error(state, kJoints, kFeet), {"robot_state_t.floor_contacts[1]", "NUL"});
  concord::admm_iterate_t iterate = random_admm_iterate(rng);
  iterate.subsystem = nul;
  expect_error(find_error(iterate), {"admm_iterate_t.subsystem has a NUL byte at 2"});
  concord::subsystem_solution_t solution = random_subsystem_solution(rng);
  solution.subsystem = nul;
  expect_error(find_error(solution), {"subsystem_solution_t.subsystem", "NUL"});
  concord::admm_status_t status = random_admm_status(rng);
  status.subsystems[1] = nul;
  expect_error(find_error(status), {"admm_status_t.subsystems[1]", "NUL"});
  concord::mpc_timing_t timing = random_mpc_timing(rng);
  timing.subsystems[0] = nul;
  expect_error(find_error(timing), {"mpc_timing_t.subsystems[0]", "NUL"});
  concord::sim_control_t control = random_sim_control(rng);
  control.keyframe = nul;
  expect_error(find_error(control), {"sim_control_t.keyframe", "NUL"});
  concord::motion_command_t motion{};
  motion.source = nul;
  expect_error(find_error(motion), {"motion_command_t.source", "NUL"});
  concord::health_t health{};
  health.kind = concord::health_t::KIND_FALL;
  EXPECT_EQ(find_error(health), std::nullopt);
  for (std::string concord::health_t::*field :
       {&concord::health_t::source, &concord::health_t::subject, &concord::health_t::detail}) {
    concord::health_t bad = health;
    bad.*field = nul;
    expect_error(find_error(bad), {"health_t.", "NUL"});
  }
}

// --- sim_control_t ---

TEST(ValidateSimControl, Actions) {
  std::mt19937_64 rng(14);
  concord::sim_control_t msg = random_sim_control(rng);
  msg.action = concord::sim_control_t::ACTION_PUSH;
  EXPECT_EQ(find_error(msg), std::nullopt);
  msg.action = concord::sim_control_t::ACTION_RESET;
  EXPECT_EQ(find_error(msg), std::nullopt);
  msg.keyframe.clear();
  EXPECT_EQ(find_error(msg), std::nullopt);
  msg.action = 2;
  expect_error(find_error(msg), {"sim_control_t.action is 2"});
}

TEST(ValidateSimControl, PushDurationAndForce) {
  std::mt19937_64 rng(15);
  concord::sim_control_t msg = random_sim_control(rng);
  msg.action = concord::sim_control_t::ACTION_PUSH;
  msg.duration = -0.1;
  expect_error(find_error(msg), {"sim_control_t.duration is -0.1", "negative"});
  msg.action = concord::sim_control_t::ACTION_RESET;  // a reset ignores the duration
  EXPECT_EQ(find_error(msg), std::nullopt);
  msg.duration = kNan;
  expect_error(find_error(msg), {"sim_control_t.duration is nan"});
  msg.duration = 0.0;
  msg.force[1] = kNan;
  expect_error(find_error(msg), {"sim_control_t.force[1] is nan"});
}

TEST(ValidateMotionCommand, FiniteAndWithinWhatCanBeAsked) {
  concord::motion_command_t msg{};
  msg.forward = 0.5;
  msg.yaw_rate = -0.5;
  msg.trunk_height = 0.35;
  msg.source = "teleop";
  EXPECT_EQ(find_error(msg), std::nullopt);
  msg.forward = std::nan("");
  expect_error(find_error(msg), {"motion_command_t.forward is nan"});
  msg.forward = 25.0;
  expect_error(find_error(msg), {"motion_command_t.forward is 25", "beyond"});
  msg.forward = 0;
  msg.trunk_height = -0.1;
  expect_error(find_error(msg), {"motion_command_t.trunk_height"});
  msg.trunk_height = 0;
  msg.stop = 3;
  expect_error(find_error(msg), {"motion_command_t.stop"});
  msg.stop = 0;
  msg.gait = "gallop";
  expect_error(find_error(msg), {"motion_command_t.gait", "gallop"});
  msg.gait = "crawl";
  EXPECT_EQ(find_error(msg), std::nullopt);
  msg.deadman_timeout = -1;
  expect_error(find_error(msg), {"motion_command_t.deadman_timeout"});
}

}  // namespace
}  // namespace concord::test

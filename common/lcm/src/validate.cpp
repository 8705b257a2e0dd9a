#include "concord/lcm/validate.hpp"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

namespace concord::lcmutil {
namespace {

std::string format(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::optional<std::string> check_count(const char* type, const char* field, int count,
                                       int expected) {
  if (count < 0 || (expected >= 0 && count != expected)) {
    std::string error = std::string(type) + "." + field + " is " + std::to_string(count);
    if (expected >= 0) {
      error += ", expected " + std::to_string(expected);
    }
    return error;
  }
  return std::nullopt;
}

template <class T>
std::optional<std::string> check_size(const char* type, const char* field,
                                      const std::vector<T>& array, const char* count_field,
                                      int count) {
  if (array.size() != static_cast<std::size_t>(count)) {
    return std::string(type) + "." + field + " has " + std::to_string(array.size()) +
           " entries but " + count_field + " is " + std::to_string(count);
  }
  return std::nullopt;
}

std::optional<std::string> check_finite(const char* type, const char* field, const double* values,
                                        std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(values[i])) {
      return std::string(type) + "." + field + "[" + std::to_string(i) + "] is " +
             format(values[i]);
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_finite(const char* type, const char* field,
                                        const std::vector<double>& values) {
  return check_finite(type, field, values.data(), values.size());
}

std::optional<std::string> check_not_negative(const char* type, const char* field,
                                              const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] < 0.0) {
      return std::string(type) + "." + field + "[" + std::to_string(i) + "] is " +
             format(values[i]) + ", must not be negative";
    }
  }
  return std::nullopt;
}

}  // namespace

// Each check returns its error, so the first failing one is what the caller sees.
#define CONCORD_RETURN_IF_ERROR(check)   \
  do {                                   \
    if (auto error_ = (check); error_) { \
      return error_;                     \
    }                                    \
  } while (false)

std::optional<std::string> validate(const concord::robot_state_t& msg, int expected_joints,
                                    int expected_feet) {
  constexpr const char* type = "robot_state_t";
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_joints", msg.num_joints, expected_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "q", msg.q, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "v", msg.v, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "tau", msg.tau, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_feet", msg.num_feet, expected_feet));
  CONCORD_RETURN_IF_ERROR(check_size(type, "contact", msg.contact, "num_feet", msg.num_feet));

  CONCORD_RETURN_IF_ERROR(check_finite(type, "sim_time", &msg.sim_time, 1));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "base_position", msg.base_position, 3));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "base_quaternion", msg.base_quaternion, 4));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "base_linear_velocity", msg.base_linear_velocity, 3));
  CONCORD_RETURN_IF_ERROR(
      check_finite(type, "base_angular_velocity", msg.base_angular_velocity, 3));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "q", msg.q));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "v", msg.v));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "tau", msg.tau));

  const double* quat = msg.base_quaternion;
  const double norm =
      std::sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] + quat[3] * quat[3]);
  if (!(std::abs(norm - 1.0) <= QUATERNION_NORM_TOLERANCE)) {
    return std::string(type) + ".base_quaternion has norm " + format(norm) +
           ", must be 1 to within " + format(QUATERNION_NORM_TOLERANCE);
  }

  for (std::size_t i = 0; i < msg.contact.size(); ++i) {
    if (msg.contact[i] != 0 && msg.contact[i] != 1) {
      return std::string(type) + ".contact[" + std::to_string(i) + "] is " +
             std::to_string(msg.contact[i]) + ", must be 0 or 1";
    }
  }
  return std::nullopt;
}

std::optional<std::string> validate(const concord::joint_command_t& msg, int expected_joints) {
  constexpr const char* type = "joint_command_t";
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_joints", msg.num_joints, expected_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "tau_ff", msg.tau_ff, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "q_des", msg.q_des, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "v_des", msg.v_des, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "kp", msg.kp, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "kd", msg.kd, "num_joints", msg.num_joints));

  CONCORD_RETURN_IF_ERROR(check_finite(type, "tau_ff", msg.tau_ff));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "q_des", msg.q_des));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "v_des", msg.v_des));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "kp", msg.kp));
  CONCORD_RETURN_IF_ERROR(check_finite(type, "kd", msg.kd));
  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "kp", msg.kp));
  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "kd", msg.kd));

  if (msg.mode != concord::joint_command_t::MODE_NORMAL &&
      msg.mode != concord::joint_command_t::MODE_DAMPING) {
    return std::string(type) + ".mode is " + std::to_string(msg.mode) +
           ", must be MODE_NORMAL (0) or MODE_DAMPING (1)";
  }
  return std::nullopt;
}

#undef CONCORD_RETURN_IF_ERROR

}  // namespace concord::lcmutil

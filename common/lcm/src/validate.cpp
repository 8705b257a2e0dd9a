#include <algorithm>
#include "concord/lcm/validate.hpp"

#include "common/control/motion_command.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <sstream>
#include <vector>

// Each check returns its error, so the first failing one is what the caller sees.
#define CONCORD_RETURN_IF_ERROR(check)   \
  do {                                   \
    if (auto error_ = (check); error_) { \
      return error_;                     \
    }                                    \
  } while (false)

namespace concord::lcmutil {
namespace {

// Everything below allocates only when it builds an error.

std::string format(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// "type.field[i][j]...".
std::string element(const char* type, const char* field, std::initializer_list<std::size_t> index) {
  std::string name = std::string(type) + "." + field;
  for (std::size_t i : index) {
    name += "[" + std::to_string(i) + "]";
  }
  return name;
}

// --- Counts and sizes ---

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

// name has n entries instead of size; count_field names the count that fixes size (nullptr when
// the size is a constant of the message type).
std::string row_size_error(std::string name, std::size_t n, const char* count_field, int size) {
  name += " has " + std::to_string(n) + " entries";
  if (count_field != nullptr) {
    name += std::string(" but ") + count_field + " is " + std::to_string(size);
  } else {
    name += ", must have " + std::to_string(size);
  }
  return name;
}

// A two-level array: count rows (count_field), each of row_size entries (row_count_field, or
// nullptr for a constant size). The counts must have been checked (not negative) before.
template <class T>
std::optional<std::string> check_rows(const char* type, const char* field,
                                      const std::vector<std::vector<T>>& rows,
                                      const char* count_field, int count,
                                      const char* row_count_field, int row_size) {
  CONCORD_RETURN_IF_ERROR(check_size(type, field, rows, count_field, count));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != static_cast<std::size_t>(row_size)) {
      return row_size_error(element(type, field, {i}), rows[i].size(), row_count_field, row_size);
    }
  }
  return std::nullopt;
}

// A three-level array: count x middle (middle_count_field) x inner (a constant).
std::optional<std::string> check_rows(const char* type, const char* field,
                                      const std::vector<std::vector<std::vector<double>>>& rows,
                                      const char* count_field, int count,
                                      const char* middle_count_field, int middle, int inner) {
  CONCORD_RETURN_IF_ERROR(check_size(type, field, rows, count_field, count));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != static_cast<std::size_t>(middle)) {
      return row_size_error(element(type, field, {i}), rows[i].size(), middle_count_field, middle);
    }
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      if (rows[i][j].size() != static_cast<std::size_t>(inner)) {
        return row_size_error(element(type, field, {i, j}), rows[i][j].size(), nullptr, inner);
      }
    }
  }
  return std::nullopt;
}

// --- Values ---

enum class Sign { kAny, kNotNegative };

bool acceptable(double value, Sign sign) {
  return std::isfinite(value) && (sign == Sign::kAny || value >= 0.0);
}

std::string value_error(std::string name, double value) {
  name += " is " + format(value);
  if (std::isfinite(value)) {
    name += ", must not be negative";
  }
  return name;
}

std::optional<std::string> check_scalar(const char* type, const char* field, double value,
                                        Sign sign = Sign::kAny) {
  if (!acceptable(value, sign)) {
    return value_error(std::string(type) + "." + field, value);
  }
  return std::nullopt;
}

std::optional<std::string> check_values(const char* type, const char* field, const double* values,
                                        std::size_t n, Sign sign = Sign::kAny) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!acceptable(values[i], sign)) {
      return value_error(element(type, field, {i}), values[i]);
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_values(const char* type, const char* field,
                                        const std::vector<double>& values, Sign sign = Sign::kAny) {
  return check_values(type, field, values.data(), values.size(), sign);
}

std::optional<std::string> check_values(const char* type, const char* field,
                                        const std::vector<std::vector<double>>& rows,
                                        Sign sign = Sign::kAny) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      if (!acceptable(rows[i][j], sign)) {
        return value_error(element(type, field, {i, j}), rows[i][j]);
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_values(const char* type, const char* field,
                                        const std::vector<std::vector<std::vector<double>>>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      for (std::size_t k = 0; k < rows[i][j].size(); ++k) {
        if (!std::isfinite(rows[i][j][k])) {
          return value_error(element(type, field, {i, j, k}), rows[i][j][k]);
        }
      }
    }
  }
  return std::nullopt;
}

// An integer that counts or indexes something.
std::optional<std::string> check_not_negative(const char* type, const char* field,
                                              std::int64_t value) {
  if (value < 0) {
    return std::string(type) + "." + field + " is " + std::to_string(value) +
           ", must not be negative";
  }
  return std::nullopt;
}

std::string boolean_error(std::string name, std::int8_t value) {
  return name + " is " + std::to_string(value) + ", must be 0 or 1";
}

std::optional<std::string> check_boolean(const char* type, const char* field, std::int8_t value) {
  if (value != 0 && value != 1) {
    return boolean_error(std::string(type) + "." + field, value);
  }
  return std::nullopt;
}

std::optional<std::string> check_booleans(const char* type, const char* field,
                                          const std::vector<std::int8_t>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] != 0 && values[i] != 1) {
      return boolean_error(element(type, field, {i}), values[i]);
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_booleans(const char* type, const char* field,
                                          const std::vector<std::vector<std::int8_t>>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      if (rows[i][j] != 0 && rows[i][j] != 1) {
        return boolean_error(element(type, field, {i, j}), rows[i][j]);
      }
    }
  }
  return std::nullopt;
}

// The norm of the (finite) quaternion quat[0..3] when it is not a unit one.
std::optional<double> non_unit_norm(const double* quat) {
  const double norm =
      std::sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] + quat[3] * quat[3]);
  if (!(std::abs(norm - 1.0) <= QUATERNION_NORM_TOLERANCE)) {
    return norm;
  }
  return std::nullopt;
}

std::string quaternion_error(std::string name, double norm) {
  return name + " has norm " + format(norm) + ", must be 1 to within " +
         format(QUATERNION_NORM_TOLERANCE);
}

// LCM's encode() writes a string up to its first NUL byte (strlen) while getEncodedSize() counts
// the whole std::string, so a decoded string with a NUL inside could not be sent on as received
// (the coordinator re-publishes a motion command's source): its encoding would come out shorter
// than the buffer LCM publishes, the rest of that buffer uninitialized.
std::string nul_error(std::string name, std::size_t at) {
  return name + " has a NUL byte at " + std::to_string(at) + ", LCM cannot encode it";
}

std::optional<std::string> check_string(const char* type, const char* field,
                                        const std::string& value) {
  const std::size_t at = value.find('\0');
  if (at != std::string::npos) return nul_error(std::string(type) + "." + field, at);
  return std::nullopt;
}

std::optional<std::string> check_strings(const char* type, const char* field,
                                         const std::vector<std::string>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::size_t at = values[i].find('\0');
    if (at != std::string::npos) return nul_error(element(type, field, {i}), at);
  }
  return std::nullopt;
}

// Every row rows[k][offset .. offset + 3] of unit norm (rows already checked for size and values).
// suffix is appended to the name of the faulty row, e.g. "[3..6]".
std::optional<std::string> check_unit_quaternions(const char* type, const char* field,
                                                  const std::vector<std::vector<double>>& rows,
                                                  std::size_t offset, const char* suffix) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (auto norm = non_unit_norm(rows[i].data() + offset)) {
      return quaternion_error(element(type, field, {i}) + suffix, *norm);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> find_error(const concord::robot_state_t& msg, int expected_joints,
                                      int expected_feet) {
  constexpr const char* type = "robot_state_t";
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_joints", msg.num_joints, expected_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "q", msg.q, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "v", msg.v, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "tau", msg.tau, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_feet", msg.num_feet, expected_feet));
  CONCORD_RETURN_IF_ERROR(check_size(type, "contact", msg.contact, "num_feet", msg.num_feet));

  CONCORD_RETURN_IF_ERROR(check_scalar(type, "sim_time", msg.sim_time));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_position", msg.base_position, 3));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_quaternion", msg.base_quaternion, 4));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_linear_velocity", msg.base_linear_velocity, 3));
  CONCORD_RETURN_IF_ERROR(
      check_values(type, "base_angular_velocity", msg.base_angular_velocity, 3));
  CONCORD_RETURN_IF_ERROR(check_values(type, "q", msg.q));
  CONCORD_RETURN_IF_ERROR(check_values(type, "v", msg.v));
  CONCORD_RETURN_IF_ERROR(check_values(type, "tau", msg.tau));
  if (auto norm = non_unit_norm(msg.base_quaternion)) {
    return quaternion_error(std::string(type) + ".base_quaternion", *norm);
  }
  CONCORD_RETURN_IF_ERROR(check_booleans(type, "contact", msg.contact));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_floor_contacts", msg.num_floor_contacts, -1));
  CONCORD_RETURN_IF_ERROR(check_size(type, "floor_contacts", msg.floor_contacts,
                                     "num_floor_contacts", msg.num_floor_contacts));
  CONCORD_RETURN_IF_ERROR(check_strings(type, "floor_contacts", msg.floor_contacts));
  if (msg.mode < concord::robot_state_t::MODE_HOLD ||
      msg.mode > concord::robot_state_t::MODE_SAFE_STOP) {
    return std::string(type) + ".mode is " + std::to_string(msg.mode) +
           ", must be one of MODE_* (0..3)";
  }
  if (msg.floor_contact < concord::robot_state_t::FLOOR_FEET_ONLY ||
      msg.floor_contact > concord::robot_state_t::FLOOR_LINKS) {
    return std::string(type) + ".floor_contact is " + std::to_string(msg.floor_contact) +
           ", must be one of FLOOR_* (0..2)";
  }
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::health_t& msg) {
  constexpr const char* type = "health_t";
  CONCORD_RETURN_IF_ERROR(check_string(type, "source", msg.source));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "sim_time", msg.sim_time));
  if (msg.kind < concord::health_t::KIND_PEER_SILENT || msg.kind > concord::health_t::KIND_LATE) {
    return std::string(type) + ".kind is " + std::to_string(msg.kind) +
           ", must be one of KIND_* (1..8)";
  }
  CONCORD_RETURN_IF_ERROR(check_string(type, "subject", msg.subject));
  CONCORD_RETURN_IF_ERROR(check_string(type, "detail", msg.detail));
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::joint_command_t& msg, int expected_joints) {
  constexpr const char* type = "joint_command_t";
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_joints", msg.num_joints, expected_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "tau_ff", msg.tau_ff, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "q_des", msg.q_des, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "v_des", msg.v_des, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "kp", msg.kp, "num_joints", msg.num_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "kd", msg.kd, "num_joints", msg.num_joints));

  CONCORD_RETURN_IF_ERROR(check_values(type, "tau_ff", msg.tau_ff));
  CONCORD_RETURN_IF_ERROR(check_values(type, "q_des", msg.q_des));
  CONCORD_RETURN_IF_ERROR(check_values(type, "v_des", msg.v_des));
  CONCORD_RETURN_IF_ERROR(check_values(type, "kp", msg.kp, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_values(type, "kd", msg.kd, Sign::kNotNegative));

  if (msg.mode != concord::joint_command_t::MODE_NORMAL &&
      msg.mode != concord::joint_command_t::MODE_DAMPING &&
      msg.mode != concord::joint_command_t::MODE_SAFE_STOP) {
    return std::string(type) + ".mode is " + std::to_string(msg.mode) +
           ", must be MODE_NORMAL (0), MODE_DAMPING (1) or MODE_SAFE_STOP (2)";
  }
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::admm_iterate_t& msg, int expected_stages,
                                      int expected_q, int expected_v, int expected_feet) {
  constexpr const char* type = "admm_iterate_t";
  const int n = msg.num_stages;
  const int nf = msg.num_feet;
  // Structure.
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_q", msg.num_q, expected_q));
  CONCORD_RETURN_IF_ERROR(check_size(type, "q", msg.q, "num_q", msg.num_q));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_v", msg.num_v, expected_v));
  CONCORD_RETURN_IF_ERROR(check_size(type, "v", msg.v, "num_v", msg.num_v));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_stages", n, expected_stages));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "base_position", msg.base_position, "num_stages", n, nullptr, 3));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "base_quaternion", msg.base_quaternion, "num_stages", n, nullptr, 4));
  CONCORD_RETURN_IF_ERROR(check_rows(type, "base_linear_velocity", msg.base_linear_velocity,
                                     "num_stages", n, nullptr, 3));
  CONCORD_RETURN_IF_ERROR(check_rows(type, "base_angular_velocity", msg.base_angular_velocity,
                                     "num_stages", n, nullptr, 3));
  CONCORD_RETURN_IF_ERROR(check_size(type, "nominal_force", msg.nominal_force, "num_stages", n));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_feet", nf, expected_feet));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "contact", msg.contact, "num_stages", n, "num_feet", nf));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "held_up", msg.held_up, "num_stages", n, "num_feet", nf));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "foot_position", msg.foot_position, "num_stages", n, "num_feet", nf, 3));
  CONCORD_RETURN_IF_ERROR(check_rows(type, "end_effector_position", msg.end_effector_position,
                                     "num_stages", n, nullptr, 3));
  CONCORD_RETURN_IF_ERROR(
      check_size(type, "end_effector_frame", msg.end_effector_frame, "num_stages", n));
  CONCORD_RETURN_IF_ERROR(check_rows(type, "z", msg.z, "num_stages", n, nullptr, 6));
  CONCORD_RETURN_IF_ERROR(check_rows(type, "y", msg.y, "num_stages", n, nullptr, 6));
  CONCORD_RETURN_IF_ERROR(
      check_count(type, "num_intervals", msg.num_intervals, std::max(0, n - 1)));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "wrench", msg.wrench, "num_intervals", msg.num_intervals, nullptr, 6));

  // Values, in the order of the fields.
  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "iteration", msg.iteration));
  CONCORD_RETURN_IF_ERROR(check_string(type, "subsystem", msg.subsystem));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "sim_time", msg.sim_time));
  CONCORD_RETURN_IF_ERROR(check_values(type, "q", msg.q));
  if (msg.q.size() >= 7) {
    if (auto norm = non_unit_norm(msg.q.data() + 3)) {
      return quaternion_error(std::string(type) + ".q[3..6]", *norm);
    }
  }
  CONCORD_RETURN_IF_ERROR(check_values(type, "v", msg.v));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_position", msg.base_position));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_quaternion", msg.base_quaternion));
  CONCORD_RETURN_IF_ERROR(
      check_unit_quaternions(type, "base_quaternion", msg.base_quaternion, 0, ""));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_linear_velocity", msg.base_linear_velocity));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_angular_velocity", msg.base_angular_velocity));
  CONCORD_RETURN_IF_ERROR(
      check_values(type, "nominal_force", msg.nominal_force, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_booleans(type, "contact", msg.contact));
  CONCORD_RETURN_IF_ERROR(check_booleans(type, "held_up", msg.held_up));
  CONCORD_RETURN_IF_ERROR(check_values(type, "foot_position", msg.foot_position));
  CONCORD_RETURN_IF_ERROR(check_values(type, "end_effector_position", msg.end_effector_position));
  for (std::size_t k = 0; k < msg.end_effector_frame.size(); ++k) {
    const std::int8_t f = msg.end_effector_frame[k];
    if (f != concord::admm_iterate_t::EE_FRAME_TRUNK &&
        f != concord::admm_iterate_t::EE_FRAME_WORLD) {
      return element(type, "end_effector_frame", {k}) + " is " + std::to_string(f) +
             ", must be EE_FRAME_TRUNK (0) or EE_FRAME_WORLD (1)";
    }
  }
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "rho", msg.rho, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "sigma", msg.sigma, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_values(type, "twist_weight", msg.twist_weight, 6, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_values(type, "z", msg.z));
  CONCORD_RETURN_IF_ERROR(check_values(type, "y", msg.y));
  CONCORD_RETURN_IF_ERROR(check_values(type, "wrench", msg.wrench));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "wrench_weight", msg.wrench_weight, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_not_negative(type, "max_ipopt_iterations", msg.max_ipopt_iterations));
  CONCORD_RETURN_IF_ERROR(
      check_not_negative(type, "cold_ipopt_iterations", msg.cold_ipopt_iterations));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "time_budget", msg.time_budget, Sign::kNotNegative));
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::subsystem_solution_t& msg, int expected_stages,
                                      int expected_joints) {
  constexpr const char* type = "subsystem_solution_t";
  const int n = msg.num_stages;
  const int nj = msg.num_joints;
  // Structure.
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_stages", n, expected_stages));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "base_twist", msg.base_twist, "num_stages", n, nullptr, 6));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "base_pose", msg.base_pose, "num_stages", n, nullptr, 7));
  const int ni = msg.num_intervals;
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_intervals", ni, std::max(0, n - 1)));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "free_twist", msg.free_twist, "num_intervals", ni, nullptr, 6));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "mobility", msg.mobility, "num_intervals", ni, nullptr, 21));
  CONCORD_RETURN_IF_ERROR(check_rows(type, "wrench", msg.wrench, "num_intervals", ni, nullptr, 6));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_joints", nj, expected_joints));
  CONCORD_RETURN_IF_ERROR(check_size(type, "joint_index", msg.joint_index, "num_joints", nj));
  CONCORD_RETURN_IF_ERROR(check_size(type, "tau", msg.tau, "num_joints", nj));
  CONCORD_RETURN_IF_ERROR(check_size(type, "q_next", msg.q_next, "num_joints", nj));
  CONCORD_RETURN_IF_ERROR(check_size(type, "v_next", msg.v_next, "num_joints", nj));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "q_plan", msg.q_plan, "num_stages", n, "num_joints", nj));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "v_plan", msg.v_plan, "num_stages", n, "num_joints", nj));
  CONCORD_RETURN_IF_ERROR(
      check_rows(type, "tau_plan", msg.tau_plan, "num_intervals", ni, "num_joints", nj));

  // Values, in the order of the fields.
  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "iteration", msg.iteration));
  CONCORD_RETURN_IF_ERROR(check_string(type, "subsystem", msg.subsystem));
  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "ipopt_iterations", msg.ipopt_iterations));
  CONCORD_RETURN_IF_ERROR(check_boolean(type, "usable", msg.usable));
  CONCORD_RETURN_IF_ERROR(check_boolean(type, "cold_start", msg.cold_start));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "cost", msg.cost));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "max_dynamics_residual", msg.max_dynamics_residual, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "solve_time", msg.solve_time, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "eval_time", msg.eval_time, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "receive_to_send", msg.receive_to_send, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "receive_to_send_cpu", msg.receive_to_send_cpu, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_twist", msg.base_twist));
  CONCORD_RETURN_IF_ERROR(check_values(type, "base_pose", msg.base_pose));
  CONCORD_RETURN_IF_ERROR(check_unit_quaternions(type, "base_pose", msg.base_pose, 3, "[3..6]"));
  CONCORD_RETURN_IF_ERROR(check_values(type, "free_twist", msg.free_twist));
  CONCORD_RETURN_IF_ERROR(check_values(type, "mobility", msg.mobility));
  CONCORD_RETURN_IF_ERROR(check_values(type, "wrench", msg.wrench));
  for (std::size_t i = 0; i < msg.joint_index.size(); ++i) {
    const std::int32_t index = msg.joint_index[i];
    if (index < 0) {
      return element(type, "joint_index", {i}) + " is " + std::to_string(index) +
             ", must not be negative";
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (msg.joint_index[j] == index) {
        return element(type, "joint_index", {i}) + " is " + std::to_string(index) + ", as is " +
               element(type, "joint_index", {j});
      }
    }
  }
  CONCORD_RETURN_IF_ERROR(check_values(type, "tau", msg.tau));
  CONCORD_RETURN_IF_ERROR(check_values(type, "q_next", msg.q_next));
  CONCORD_RETURN_IF_ERROR(check_values(type, "v_next", msg.v_next));
  CONCORD_RETURN_IF_ERROR(check_values(type, "q_plan", msg.q_plan));
  CONCORD_RETURN_IF_ERROR(check_values(type, "v_plan", msg.v_plan));
  CONCORD_RETURN_IF_ERROR(check_values(type, "tau_plan", msg.tau_plan));
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::admm_status_t& msg) {
  constexpr const char* type = "admm_status_t";
  const int ni = msg.num_iterations;
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_subsystems", msg.num_subsystems, -1));
  CONCORD_RETURN_IF_ERROR(
      check_size(type, "subsystems", msg.subsystems, "num_subsystems", msg.num_subsystems));
  CONCORD_RETURN_IF_ERROR(check_strings(type, "subsystems", msg.subsystems));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_iterations", ni, -1));
  CONCORD_RETURN_IF_ERROR(
      check_size(type, "primal_residual", msg.primal_residual, "num_iterations", ni));
  CONCORD_RETURN_IF_ERROR(
      check_size(type, "dual_residual", msg.dual_residual, "num_iterations", ni));
  CONCORD_RETURN_IF_ERROR(check_size(type, "rho", msg.rho, "num_iterations", ni));

  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "iteration", msg.iteration));
  CONCORD_RETURN_IF_ERROR(
      check_values(type, "primal_residual", msg.primal_residual, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_values(type, "dual_residual", msg.dual_residual, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_values(type, "rho", msg.rho, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_boolean(type, "converged", msg.converged));
  if (msg.stop_reason < concord::admm_status_t::STOP_CONVERGED ||
      msg.stop_reason > concord::admm_status_t::STOP_SOLVER_FAILED) {
    return std::string(type) + ".stop_reason is " + std::to_string(msg.stop_reason) +
           ", must be one of STOP_* (0 to 4)";
  }
  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "missing_answers", msg.missing_answers));
  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "dropped_messages", msg.dropped_messages));
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::mpc_timing_t& msg) {
  constexpr const char* type = "mpc_timing_t";
  const int ns = msg.num_subsystems;
  const int ni = msg.num_iterations;
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_subsystems", ns, -1));
  CONCORD_RETURN_IF_ERROR(check_size(type, "subsystems", msg.subsystems, "num_subsystems", ns));
  CONCORD_RETURN_IF_ERROR(check_strings(type, "subsystems", msg.subsystems));
  CONCORD_RETURN_IF_ERROR(check_size(type, "solve_time", msg.solve_time, "num_subsystems", ns));
  CONCORD_RETURN_IF_ERROR(
      check_size(type, "solver_busy_time", msg.solver_busy_time, "num_subsystems", ns));
  CONCORD_RETURN_IF_ERROR(check_count(type, "num_iterations", ni, -1));
  CONCORD_RETURN_IF_ERROR(
      check_size(type, "critical_compute", msg.critical_compute, "num_iterations", ni));
  CONCORD_RETURN_IF_ERROR(check_size(type, "critical_cpu", msg.critical_cpu, "num_iterations", ni));
  CONCORD_RETURN_IF_ERROR(check_size(type, "round_trip", msg.round_trip, "num_iterations", ni));

  CONCORD_RETURN_IF_ERROR(check_not_negative(type, "iteration", msg.iteration));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "sim_time", msg.sim_time));
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "tick_time", msg.tick_time, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "reference_time", msg.reference_time, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "coordinator_time", msg.coordinator_time, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_values(type, "solve_time", msg.solve_time, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_values(type, "solver_busy_time", msg.solver_busy_time, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_values(type, "critical_compute", msg.critical_compute, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_values(type, "critical_cpu", msg.critical_cpu, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_values(type, "round_trip", msg.round_trip, Sign::kNotNegative));
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::sim_control_t& msg) {
  constexpr const char* type = "sim_control_t";
  const bool push = msg.action == concord::sim_control_t::ACTION_PUSH;
  if (!push && msg.action != concord::sim_control_t::ACTION_RESET) {
    return std::string(type) + ".action is " + std::to_string(msg.action) +
           ", must be ACTION_RESET (0) or ACTION_PUSH (1)";
  }
  CONCORD_RETURN_IF_ERROR(check_string(type, "keyframe", msg.keyframe));
  CONCORD_RETURN_IF_ERROR(check_values(type, "force", msg.force, 3));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "duration", msg.duration, push ? Sign::kNotNegative : Sign::kAny));
  return std::nullopt;
}

std::optional<std::string> find_error(const concord::motion_command_t& msg) {
  constexpr const char* type = "motion_command_t";
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "sim_time", msg.sim_time, Sign::kNotNegative));
  // Finite and within what the robot could be asked at all (a guard, not the robot's limits).
  const struct {
    const char* field;
    double value, limit;
  } bounded[] = {{"forward", msg.forward, 2.0},   {"lateral", msg.lateral, 2.0},
                 {"yaw_rate", msg.yaw_rate, 3.0}, {"roll", msg.roll, 0.8},
                 {"pitch", msg.pitch, 0.8},       {"trunk_height", msg.trunk_height, 1.0}};
  for (const auto& b : bounded) {
    CONCORD_RETURN_IF_ERROR(check_scalar(type, b.field, b.value));
    if (std::abs(b.value) > b.limit) {
      return std::string(type) + "." + b.field + " is " + format(b.value) + ", beyond +-" +
             format(b.limit);
    }
  }
  CONCORD_RETURN_IF_ERROR(check_scalar(type, "trunk_height", msg.trunk_height, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_boolean(type, "stop", msg.stop));
  if (!msg.gait.empty() && !control::kGaitNames.parse(msg.gait))
    return std::string(type) + ".gait is '" + msg.gait + "', not a gait concord has (" +
           control::kGaitNames.list() + ")";
  CONCORD_RETURN_IF_ERROR(check_values(type, "end_effector", msg.end_effector, 3));
  for (double p : msg.end_effector) {
    if (std::abs(p) > 2.0) return std::string(type) + ".end_effector is beyond 2 m of the trunk";
  }
  if (!msg.end_effector_trajectory.empty() &&
      !control::kEndEffectorTrajectoryNames.parse(msg.end_effector_trajectory))
    return std::string(type) + ".end_effector_trajectory is '" + msg.end_effector_trajectory +
           "', not a trajectory concord has (\"\" to hold the target, " +
           control::kEndEffectorTrajectoryNames.list() + ")";
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "end_effector_radius", msg.end_effector_radius, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "end_effector_frequency", msg.end_effector_frequency, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(
      check_scalar(type, "deadman_timeout", msg.deadman_timeout, Sign::kNotNegative));
  CONCORD_RETURN_IF_ERROR(check_string(type, "source", msg.source));
  return std::nullopt;
}

}  // namespace concord::lcmutil

#undef CONCORD_RETURN_IF_ERROR

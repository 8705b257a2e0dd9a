#include "decode_target.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <exception>
#include <random>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <concord/admm_iterate_t.hpp>
#include <concord/admm_status_t.hpp>
#include <concord/health_t.hpp>
#include <concord/joint_command_t.hpp>
#include <concord/motion_command_t.hpp>
#include <concord/mpc_timing_t.hpp>
#include <concord/robot_state_t.hpp>
#include <concord/sim_control_t.hpp>
#include <concord/subsystem_solution_t.hpp>

#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "concord/lcm/message_filter.hpp"
#include "concord/lcm/validate.hpp"
#include "samples.hpp"

namespace concord::fuzz {
namespace {

// --- What a message that passed find_error() must be -------------------------------------------
// Written apart from validate.cpp, field by field from lcmtypes/*.lcm: every count agrees with
// its array at every level (and with the receiver's sizes, where it has some), and no double is
// NaN or infinite.

class Findings {
 public:
  explicit Findings(const char* type) : type_(type) {}

  /// count is not negative and the array has count entries.
  void count(const char* field, std::int32_t count, std::size_t size) {
    if (count < 0 || size != static_cast<std::size_t>(count))
      fail(std::string(field) + " has " + std::to_string(size) + " entries, its count is " +
           std::to_string(count));
  }
  /// Each of the rows has n entries.
  template <class Row>
  void rows(const char* field, const std::vector<Row>& rows, std::int32_t n) {
    for (std::size_t i = 0; i < rows.size(); ++i) count(field, n, rows[i].size());
  }
  /// The receiver's size, when it expects one (expected >= 0).
  void expected(const char* field, std::int32_t value, int expected) {
    if (expected >= 0 && value != expected)
      fail(std::string(field) + " is " + std::to_string(value) + ", the receiver expects " +
           std::to_string(expected));
  }
  void finite(const char* field, double value) {
    if (!std::isfinite(value)) fail(std::string(field) + " is " + std::to_string(value));
  }
  template <std::size_t N>
  void finite(const char* field, const double (&values)[N]) {
    for (double v : values) finite(field, v);
  }
  template <class T>
  void finite(const char* field, const std::vector<T>& values) {
    for (const T& v : values) finite(field, v);
  }

  std::optional<std::string> result() const { return first_; }

 private:
  void fail(const std::string& what) {
    if (!first_) first_ = std::string(type_) + "." + what;
  }
  const char* type_;
  std::optional<std::string> first_;
};

std::optional<std::string> disagreement(const concord::robot_state_t& m, int joints,
                                        int feet = -1) {
  Findings f("robot_state_t");
  f.expected("num_joints", m.num_joints, joints);
  f.expected("num_feet", m.num_feet, feet);
  f.count("q", m.num_joints, m.q.size());
  f.count("v", m.num_joints, m.v.size());
  f.count("tau", m.num_joints, m.tau.size());
  f.count("contact", m.num_feet, m.contact.size());
  f.count("floor_contacts", m.num_floor_contacts, m.floor_contacts.size());
  f.finite("sim_time", m.sim_time);
  f.finite("base_position", m.base_position);
  f.finite("base_quaternion", m.base_quaternion);
  f.finite("base_linear_velocity", m.base_linear_velocity);
  f.finite("base_angular_velocity", m.base_angular_velocity);
  f.finite("q", m.q);
  f.finite("v", m.v);
  f.finite("tau", m.tau);
  return f.result();
}

std::optional<std::string> disagreement(const concord::joint_command_t& m, int joints) {
  Findings f("joint_command_t");
  f.expected("num_joints", m.num_joints, joints);
  f.count("tau_ff", m.num_joints, m.tau_ff.size());
  f.count("q_des", m.num_joints, m.q_des.size());
  f.count("v_des", m.num_joints, m.v_des.size());
  f.count("kp", m.num_joints, m.kp.size());
  f.count("kd", m.num_joints, m.kd.size());
  f.finite("tau_ff", m.tau_ff);
  f.finite("q_des", m.q_des);
  f.finite("v_des", m.v_des);
  f.finite("kp", m.kp);
  f.finite("kd", m.kd);
  return f.result();
}

std::optional<std::string> disagreement(const concord::admm_iterate_t& m, int stages = -1,
                                        int nq = -1, int nv = -1, int feet = -1) {
  Findings f("admm_iterate_t");
  f.expected("num_stages", m.num_stages, stages);
  f.expected("num_q", m.num_q, nq);
  f.expected("num_v", m.num_v, nv);
  f.expected("num_feet", m.num_feet, feet);
  f.expected("num_intervals", m.num_intervals, std::max(0, m.num_stages - 1));
  f.count("q", m.num_q, m.q.size());
  f.count("v", m.num_v, m.v.size());
  f.count("base_position", m.num_stages, m.base_position.size());
  f.rows("base_position", m.base_position, 3);
  f.count("base_quaternion", m.num_stages, m.base_quaternion.size());
  f.rows("base_quaternion", m.base_quaternion, 4);
  f.count("base_linear_velocity", m.num_stages, m.base_linear_velocity.size());
  f.rows("base_linear_velocity", m.base_linear_velocity, 3);
  f.count("base_angular_velocity", m.num_stages, m.base_angular_velocity.size());
  f.rows("base_angular_velocity", m.base_angular_velocity, 3);
  f.count("nominal_force", m.num_stages, m.nominal_force.size());
  f.count("contact", m.num_stages, m.contact.size());
  f.rows("contact", m.contact, m.num_feet);
  f.count("held_up", m.num_stages, m.held_up.size());
  f.rows("held_up", m.held_up, m.num_feet);
  f.count("foot_position", m.num_stages, m.foot_position.size());
  f.rows("foot_position", m.foot_position, m.num_feet);
  for (const auto& feet_of_stage : m.foot_position) f.rows("foot_position", feet_of_stage, 3);
  f.count("end_effector_position", m.num_stages, m.end_effector_position.size());
  f.rows("end_effector_position", m.end_effector_position, 3);
  f.count("end_effector_frame", m.num_stages, m.end_effector_frame.size());
  f.count("z", m.num_stages, m.z.size());
  f.rows("z", m.z, 6);
  f.count("y", m.num_stages, m.y.size());
  f.rows("y", m.y, 6);
  f.count("wrench", m.num_intervals, m.wrench.size());
  f.rows("wrench", m.wrench, 6);
  f.finite("sim_time", m.sim_time);
  f.finite("q", m.q);
  f.finite("v", m.v);
  f.finite("base_position", m.base_position);
  f.finite("base_quaternion", m.base_quaternion);
  f.finite("base_linear_velocity", m.base_linear_velocity);
  f.finite("base_angular_velocity", m.base_angular_velocity);
  f.finite("nominal_force", m.nominal_force);
  f.finite("foot_position", m.foot_position);
  f.finite("end_effector_position", m.end_effector_position);
  f.finite("rho", m.rho);
  f.finite("sigma", m.sigma);
  f.finite("twist_weight", m.twist_weight);
  f.finite("z", m.z);
  f.finite("y", m.y);
  f.finite("wrench", m.wrench);
  f.finite("wrench_weight", m.wrench_weight);
  f.finite("time_budget", m.time_budget);
  return f.result();
}

std::optional<std::string> disagreement(const concord::subsystem_solution_t& m, int stages = -1,
                                        int joints = -1) {
  Findings f("subsystem_solution_t");
  f.expected("num_stages", m.num_stages, stages);
  f.expected("num_joints", m.num_joints, joints);
  f.expected("num_intervals", m.num_intervals, std::max(0, m.num_stages - 1));
  f.count("base_twist", m.num_stages, m.base_twist.size());
  f.rows("base_twist", m.base_twist, 6);
  f.count("base_pose", m.num_stages, m.base_pose.size());
  f.rows("base_pose", m.base_pose, 7);
  f.count("free_twist", m.num_intervals, m.free_twist.size());
  f.rows("free_twist", m.free_twist, 6);
  f.count("mobility", m.num_intervals, m.mobility.size());
  f.rows("mobility", m.mobility, 21);
  f.count("wrench", m.num_intervals, m.wrench.size());
  f.rows("wrench", m.wrench, 6);
  f.count("joint_index", m.num_joints, m.joint_index.size());
  f.count("tau", m.num_joints, m.tau.size());
  f.count("q_next", m.num_joints, m.q_next.size());
  f.count("v_next", m.num_joints, m.v_next.size());
  f.count("q_plan", m.num_stages, m.q_plan.size());
  f.rows("q_plan", m.q_plan, m.num_joints);
  f.count("v_plan", m.num_stages, m.v_plan.size());
  f.rows("v_plan", m.v_plan, m.num_joints);
  f.count("tau_plan", m.num_intervals, m.tau_plan.size());
  f.rows("tau_plan", m.tau_plan, m.num_joints);
  f.finite("cost", m.cost);
  f.finite("max_dynamics_residual", m.max_dynamics_residual);
  f.finite("solve_time", m.solve_time);
  f.finite("eval_time", m.eval_time);
  f.finite("receive_to_send", m.receive_to_send);
  f.finite("receive_to_send_cpu", m.receive_to_send_cpu);
  f.finite("base_twist", m.base_twist);
  f.finite("base_pose", m.base_pose);
  f.finite("free_twist", m.free_twist);
  f.finite("mobility", m.mobility);
  f.finite("wrench", m.wrench);
  f.finite("tau", m.tau);
  f.finite("q_next", m.q_next);
  f.finite("v_next", m.v_next);
  f.finite("q_plan", m.q_plan);
  f.finite("v_plan", m.v_plan);
  f.finite("tau_plan", m.tau_plan);
  return f.result();
}

std::optional<std::string> disagreement(const concord::admm_status_t& m) {
  Findings f("admm_status_t");
  f.count("subsystems", m.num_subsystems, m.subsystems.size());
  f.count("primal_residual", m.num_iterations, m.primal_residual.size());
  f.count("dual_residual", m.num_iterations, m.dual_residual.size());
  f.count("rho", m.num_iterations, m.rho.size());
  f.finite("primal_residual", m.primal_residual);
  f.finite("dual_residual", m.dual_residual);
  f.finite("rho", m.rho);
  return f.result();
}

std::optional<std::string> disagreement(const concord::mpc_timing_t& m) {
  Findings f("mpc_timing_t");
  f.count("subsystems", m.num_subsystems, m.subsystems.size());
  f.count("solve_time", m.num_subsystems, m.solve_time.size());
  f.count("solver_busy_time", m.num_subsystems, m.solver_busy_time.size());
  f.count("critical_compute", m.num_iterations, m.critical_compute.size());
  f.count("critical_cpu", m.num_iterations, m.critical_cpu.size());
  f.count("round_trip", m.num_iterations, m.round_trip.size());
  f.finite("sim_time", m.sim_time);
  f.finite("tick_time", m.tick_time);
  f.finite("reference_time", m.reference_time);
  f.finite("coordinator_time", m.coordinator_time);
  f.finite("solve_time", m.solve_time);
  f.finite("solver_busy_time", m.solver_busy_time);
  f.finite("critical_compute", m.critical_compute);
  f.finite("critical_cpu", m.critical_cpu);
  f.finite("round_trip", m.round_trip);
  return f.result();
}

std::optional<std::string> disagreement(const concord::health_t& m) {
  Findings f("health_t");
  f.finite("sim_time", m.sim_time);
  return f.result();
}

std::optional<std::string> disagreement(const concord::sim_control_t& m) {
  Findings f("sim_control_t");
  f.finite("force", m.force);
  f.finite("duration", m.duration);
  return f.result();
}

std::optional<std::string> disagreement(const concord::motion_command_t& m) {
  Findings f("motion_command_t");
  f.finite("sim_time", m.sim_time);
  f.finite("forward", m.forward);
  f.finite("lateral", m.lateral);
  f.finite("yaw_rate", m.yaw_rate);
  f.finite("trunk_height", m.trunk_height);
  f.finite("roll", m.roll);
  f.finite("pitch", m.pitch);
  f.finite("end_effector", m.end_effector);
  f.finite("end_effector_radius", m.end_effector_radius);
  f.finite("end_effector_frequency", m.end_effector_frequency);
  f.finite("deadman_timeout", m.deadman_timeout);
  return f.result();
}

// A message that passed find_error() can be published (validate.hpp: check before publishing
// too): it encodes to as many bytes as it was decoded from, and its encoding decodes back to a
// message with the same encoding.
template <class Msg>
std::optional<std::string> round_trip(const Msg& m, std::size_t decoded_bytes) {
  const std::string type = Msg::getTypeName();
  const int n = m.getEncodedSize();
  if (n < 0 || static_cast<std::size_t>(n) != decoded_bytes)
    return type + " decoded from " + std::to_string(decoded_bytes) +
           " bytes has an encoded size of " + std::to_string(n);
  std::vector<std::uint8_t> once(static_cast<std::size_t>(n));
  const int written = m.encode(once.data(), 0, n);
  if (written != n)
    return type + ": encode() wrote " + std::to_string(written) + " of its " + std::to_string(n) +
           " bytes";
  Msg again;
  if (auto error = lcmutil::decode(once.data(), n, again))
    return type + ": its encoding does not decode: " + *error;
  std::vector<std::uint8_t> twice(static_cast<std::size_t>(n));
  if (again.encode(twice.data(), 0, n) != n || twice != once)
    return type + ": its encoding, decoded and encoded again, differs";
  return std::nullopt;
}

std::uint64_t big_endian_int64(const std::uint8_t* data) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | data[i];
  return v;
}

// The kind of an error: its first four words, numbers as #, up to a quote (what follows one is
// the message's own text). "robot_state_t.q has 3 entries but num_joints is 12" ->
// "robot_state_t.q has # entries"; "motion_command_t.gait is 'x', not a gait" ->
// "motion_command_t.gait is".
std::string kind_of(const std::string& error) {
  std::string out;
  int words = 1;
  for (char c : error) {
    if (c == '\'' || (c == ' ' && ++words > 4)) break;
    if (std::isdigit(static_cast<unsigned char>(c))) {
      if (out.empty() || out.back() != '#') out += '#';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

// --- The receivers ------------------------------------------------------------------------------

class Receiver {
 public:
  virtual ~Receiver() = default;
  virtual const std::string& type() const = 0;
  virtual std::string describe() const = 0;
  virtual std::optional<std::string> receive(const std::uint8_t* data, std::size_t size,
                                             TypeTally& tally,
                                             std::vector<std::string>* features) = 0;
};

namespace {

// One receiver of messages of type Msg on one channel, as its node handles them: lcmutil::decode,
// then MessageFilter::check with the sizes the receiver expects. A node that decodes into a
// member (keeps_message) decodes over its last message (here always `last`, a valid one of its
// sizes, so that an input's outcome does not depend on the inputs before it): LCM's generated
// decode() leaves an array whose count decodes as 0 as it was.
template <class Msg, class... Sizes>
class TypedReceiver final : public Receiver {
 public:
  TypedReceiver(std::string name, std::string channel, std::optional<Msg> last, Sizes... sizes)
      : name_(std::move(name)),
        channel_(std::move(channel)),
        type_(Msg::getTypeName()),
        last_(std::move(last)),
        sizes_(sizes...),
        filter_(test::kSampleRunId) {
    if (last_) {
      if (auto error = validate(*last_))
        throw std::logic_error(name_ + ": its last message is invalid: " + *error);
    }
  }

  const std::string& type() const override { return type_; }

  std::string describe() const override {
    std::string sizes;
    std::apply([&](auto... s) { ((sizes += " " + std::to_string(s)), ...); }, sizes_);
    return name_ + ": " + type_ + " on " + channel_ + (sizes.empty() ? "" : ", sizes" + sizes) +
           (last_ ? ", decoded over its last message" : "");
  }

  std::optional<std::string> receive(const std::uint8_t* data, std::size_t size, TypeTally& tally,
                                     std::vector<std::string>* features) override {
    if (size > static_cast<std::size_t>(INT_MAX)) return std::nullopt;  // no datagram is that long
    // With another type's fingerprint, decode() fails before it writes to the message: what the
    // message holds then does not matter (and copying it for every input would be most of the
    // work).
    const bool addressed =
        size >= 8 && big_endian_int64(data) == static_cast<std::uint64_t>(Msg::getHash());
    if (addressed) {
      if (last_) {
        msg_ = *last_;
      } else {
        msg_ = Msg{};
      }
    }
    std::optional<std::string> decode_error;
    try {
      decode_error = lcmutil::decode(data, static_cast<int>(size), msg_);
    } catch (const std::exception& e) {
      return name_ + ": an exception out of lcmutil::decode: " + e.what();
    } catch (...) {
      return name_ + ": an exception (not a std::exception) out of lcmutil::decode";
    }
    lcmutil::Verdict verdict;
    std::optional<std::string> error;
    try {
      if (decode_error) {
        verdict = filter_.reject(channel_, *decode_error);
        error = decode_error;
      } else {
        error = validate(msg_);
        verdict =
            std::apply([&](auto... s) { return filter_.check(channel_, msg_, s...); }, sizes_);
      }
    } catch (const std::exception& e) {
      return name_ + ": an exception out of find_error or MessageFilter: " + e.what();
    }
    const std::string verdict_name = lcmutil::to_string(verdict);
    if (!addressed) {
      ++tally.other_type;
    } else {
      ++tally.verdicts[verdict_name];
      ++(decode_error ? tally.undecodable : error ? tally.rejected : tally.validated);
      if (features) {
        features->push_back(name_ + " " + verdict_name + (error ? ": " + kind_of(*error) : ""));
      }
    }
    if (decode_error) {
      if (verdict != lcmutil::Verdict::kInvalid)
        return name_ + ": an undecodable message was classified " + verdict_name;
      return std::nullopt;
    }
    if (error) {
      if (verdict == lcmutil::Verdict::kOk)
        return name_ + ": accepted a message find_error() rejects (" + *error + ")";
      return std::nullopt;
    }
    if (verdict == lcmutil::Verdict::kInvalid)
      return name_ + ": a message find_error() accepts was classified invalid (" +
             filter_.counts(channel_).last_error + ")";
    if (auto wrong = std::apply([&](auto... s) { return disagreement(msg_, s...); }, sizes_))
      return name_ + ": passed find_error() but " + *wrong;
    if (auto wrong = round_trip(msg_, size)) return name_ + ": passed find_error() but " + *wrong;
    return std::nullopt;
  }

 private:
  std::optional<std::string> validate(const Msg& m) const {
    return std::apply([&](auto... s) { return lcmutil::find_error(m, s...); }, sizes_);
  }

  std::string name_;
  std::string channel_;
  std::string type_;
  std::optional<Msg> last_;
  std::tuple<Sizes...> sizes_;
  lcmutil::MessageFilter filter_;
  Msg msg_;
};

template <class Msg, class... Sizes>
std::unique_ptr<Receiver> receiver(std::string name, std::string channel, std::optional<Msg> last,
                                   Sizes... sizes) {
  return std::make_unique<TypedReceiver<Msg, Sizes...>>(std::move(name), std::move(channel),
                                                        std::move(last), sizes...);
}

}  // namespace

DecodeTarget::DecodeTarget() {
  // The nodes' receivers (simulator/simulator_node.cpp, coordinator/coordinator_node.cpp,
  // solver/solver_node.cpp) for both robots, and the log reader (analysis/log_reader.cpp), which
  // decodes every channel and checks without sizes.
  std::mt19937_64 rng(20261217);
  using concord::admm_iterate_t;
  using concord::admm_status_t;
  using concord::health_t;
  using concord::joint_command_t;
  using concord::motion_command_t;
  using concord::mpc_timing_t;
  using concord::robot_state_t;
  using concord::sim_control_t;
  using concord::subsystem_solution_t;
  const std::nullopt_t fresh = std::nullopt;
  auto& r = receivers_;
  for (const int nj : {kQuadrupedJoints, kArmRobotJoints}) {
    const std::string robot = nj == kQuadrupedJoints ? " (quadruped)" : " (arm robot)";
    r.push_back(receiver<joint_command_t>("simulator" + robot, channels::JOINT_COMMAND, fresh, nj));
    r.push_back(receiver<robot_state_t>("coordinator" + robot, channels::ROBOT_STATE,
                                        std::optional(test::random_robot_state(rng, nj, kFeet)), nj,
                                        kFeet));
  }
  r.push_back(receiver<admm_iterate_t>(
      "solver front (quadruped)", channels::admm_iterate("front"),
      std::optional(test::random_admm_iterate(rng, kStages, kQuadrupedQ, kQuadrupedV, kFeet)),
      kStages, kQuadrupedQ, kQuadrupedV, kFeet));
  r.push_back(receiver<admm_iterate_t>(
      "solver arm (arm robot)", channels::admm_iterate("arm"),
      std::optional(test::random_admm_iterate(rng, kStages, kArmRobotQ, kArmRobotV, kFeet)),
      kStages, kArmRobotQ, kArmRobotV, kFeet));
  r.push_back(receiver<subsystem_solution_t>(
      "coordinator", channels::subsystem_solution("front"),
      std::optional(test::random_subsystem_solution(rng, kStages, kSubsystemJoints))));
  r.push_back(receiver<motion_command_t>("coordinator", channels::MOTION_COMMAND,
                                         std::optional(sample_motion_command(rng, true))));
  r.push_back(receiver<sim_control_t>("simulator", channels::SIM_CONTROL, fresh));
  const int any = -1;
  r.push_back(receiver<robot_state_t>("log reader", channels::ROBOT_STATE, fresh, any));
  r.push_back(receiver<joint_command_t>("log reader", channels::JOINT_COMMAND, fresh, any));
  r.push_back(receiver<admm_iterate_t>("log reader", channels::admm_iterate("front"), fresh));
  r.push_back(
      receiver<subsystem_solution_t>("log reader", channels::subsystem_solution("front"), fresh));
  r.push_back(receiver<admm_status_t>("log reader", channels::ADMM_STATUS, fresh));
  r.push_back(receiver<mpc_timing_t>("log reader", channels::MPC_TIMING, fresh));
  r.push_back(receiver<health_t>("log reader", channels::HEALTH, fresh));
  r.push_back(receiver<sim_control_t>("log reader", channels::SIM_CONTROL, fresh));
  r.push_back(receiver<motion_command_t>("log reader", channels::MOTION_COMMAND_ACTIVE, fresh));
  for (const auto& each : receivers_) tallies_[each->type()];
}

DecodeTarget::~DecodeTarget() = default;

Outcome DecodeTarget::feed(const std::uint8_t* data, std::size_t size, bool collect_features) {
  Outcome outcome;
  for (const auto& each : receivers_) {
    auto failure = each->receive(data, size, tallies_[each->type()],
                                 collect_features ? &outcome.features : nullptr);
    if (failure && !outcome.failure) outcome.failure = std::move(failure);
  }
  return outcome;
}

std::vector<std::string> DecodeTarget::describe() const {
  std::vector<std::string> lines;
  for (const auto& each : receivers_) lines.push_back(each->describe());
  return lines;
}

}  // namespace concord::fuzz

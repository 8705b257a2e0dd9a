#include "common/messages/translate.hpp"

#include "common/rbd/configuration.hpp"

namespace concord::messages {
namespace {

template <class Vec>
void copy_to(const Vec& from, std::vector<double>& to) {
  to.assign(from.data(), from.data() + from.size());
}

Eigen::VectorXd vector_of(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Rows of fixed-size vectors into a message's rows (each of n entries).
template <int n>
void rows_to(const std::vector<Eigen::Matrix<double, n, 1>>& from,
             std::vector<std::vector<double>>& to) {
  to.resize(from.size());
  for (std::size_t k = 0; k < from.size(); ++k) to[k].assign(from[k].data(), from[k].data() + n);
}

template <int n>
void rows_from(const std::vector<std::vector<double>>& from,
               std::vector<Eigen::Matrix<double, n, 1>>& to) {
  to.resize(from.size());
  for (std::size_t k = 0; k < from.size(); ++k)
    to[k] = Eigen::Map<const Eigen::Matrix<double, n, 1>>(from[k].data());
}

}  // namespace

// ---- robot state ------------------------------------------------------------------------------

// The enums are the messages' constants.
static_assert(
    static_cast<int>(control::PlantMode::kHold) == concord::robot_state_t::MODE_HOLD &&
    static_cast<int>(control::PlantMode::kCommand) == concord::robot_state_t::MODE_COMMAND &&
    static_cast<int>(control::PlantMode::kDamping) == concord::robot_state_t::MODE_DAMPING &&
    static_cast<int>(control::PlantMode::kSafeStop) == concord::robot_state_t::MODE_SAFE_STOP);
static_assert(
    static_cast<int>(control::FloorContact::kFeetOnly) == concord::robot_state_t::FLOOR_FEET_ONLY &&
    static_cast<int>(control::FloorContact::kTrunk) == concord::robot_state_t::FLOOR_TRUNK &&
    static_cast<int>(control::FloorContact::kLinks) == concord::robot_state_t::FLOOR_LINKS);

static_assert(
    static_cast<int>(control::HealthKind::kPeerSilent) == concord::health_t::KIND_PEER_SILENT &&
    static_cast<int>(control::HealthKind::kPeerBack) == concord::health_t::KIND_PEER_BACK &&
    static_cast<int>(control::HealthKind::kFallback) == concord::health_t::KIND_FALLBACK &&
    static_cast<int>(control::HealthKind::kSafeStop) == concord::health_t::KIND_SAFE_STOP &&
    static_cast<int>(control::HealthKind::kDropped) == concord::health_t::KIND_DROPPED &&
    static_cast<int>(control::HealthKind::kFloorContact) == concord::health_t::KIND_FLOOR_CONTACT &&
    static_cast<int>(control::HealthKind::kFall) == concord::health_t::KIND_FALL &&
    static_cast<int>(control::HealthKind::kLate) == concord::health_t::KIND_LATE);

void to_message(const control::RobotState& s, std::int64_t tick, concord::robot_state_t& msg) {
  msg.tick = tick;
  msg.sim_time = s.time;
  for (int k = 0; k < 3; ++k) {
    msg.base_position[k] = s.q[k];
    msg.base_linear_velocity[k] = s.v[k];
    msg.base_angular_velocity[k] = s.v[rbd::kBaseAngular + k];
  }
  for (int k = 0; k < 4; ++k) msg.base_quaternion[k] = s.q[rbd::kBaseQuaternion + k];
  const int n = static_cast<int>(s.q.size()) - rbd::kBaseCoordinates;
  msg.num_joints = n;
  msg.q.assign(s.q.data() + rbd::kBaseCoordinates, s.q.data() + rbd::kBaseCoordinates + n);
  msg.v.assign(s.v.data() + rbd::kBaseTangents, s.v.data() + rbd::kBaseTangents + n);
  copy_to(s.tau, msg.tau);
  msg.num_feet = static_cast<int>(s.contact.size());
  msg.contact.resize(s.contact.size());
  for (std::size_t f = 0; f < s.contact.size(); ++f) msg.contact[f] = s.contact[f] ? 1 : 0;
  msg.command_age = s.command_age;
  msg.mode = static_cast<std::int8_t>(s.mode);
  msg.floor_contact = static_cast<std::int8_t>(s.floor_contact);
  msg.num_floor_contacts = static_cast<int>(s.floor_contacts.size());
  msg.floor_contacts = s.floor_contacts;
}

void from_message(const concord::robot_state_t& msg, control::RobotState& s) {
  const int n = msg.num_joints;
  s.time = msg.sim_time;
  s.q.resize(rbd::kBaseCoordinates + n);
  s.v.resize(rbd::kBaseTangents + n);
  for (int k = 0; k < 3; ++k) {
    s.q[k] = msg.base_position[k];
    s.v[k] = msg.base_linear_velocity[k];
    s.v[rbd::kBaseAngular + k] = msg.base_angular_velocity[k];
  }
  for (int k = 0; k < 4; ++k) s.q[rbd::kBaseQuaternion + k] = msg.base_quaternion[k];
  for (int j = 0; j < n; ++j) {
    s.q[rbd::kBaseCoordinates + j] = msg.q[j];
    s.v[rbd::kBaseTangents + j] = msg.v[j];
  }
  s.tau = vector_of(msg.tau);
  s.contact.assign(msg.contact.begin(), msg.contact.end());
  s.command_age = msg.command_age;
  s.mode = static_cast<control::PlantMode>(msg.mode);  // validated: one of MODE_*
  s.floor_contact = static_cast<control::FloorContact>(msg.floor_contact);
  s.floor_contacts = msg.floor_contacts;
}

// ---- joint command ----------------------------------------------------------------------------

void to_message(const control::JointCommand& c, std::int64_t tick, concord::joint_command_t& msg) {
  msg.tick = tick;
  msg.num_joints = static_cast<int>(c.tau_ff.size());
  copy_to(c.tau_ff, msg.tau_ff);
  copy_to(c.q_des, msg.q_des);
  copy_to(c.v_des, msg.v_des);
  copy_to(c.kp, msg.kp);
  copy_to(c.kd, msg.kd);
  msg.mode = c.safe_stop ? concord::joint_command_t::MODE_SAFE_STOP
             : c.damping ? concord::joint_command_t::MODE_DAMPING
                         : concord::joint_command_t::MODE_NORMAL;
}

void from_message(const concord::joint_command_t& msg, control::JointCommand& c) {
  c.tau_ff = vector_of(msg.tau_ff);
  c.q_des = vector_of(msg.q_des);
  c.v_des = vector_of(msg.v_des);
  c.kp = vector_of(msg.kp);
  c.kd = vector_of(msg.kd);
  c.damping = msg.mode == concord::joint_command_t::MODE_DAMPING;
  c.safe_stop = msg.mode == concord::joint_command_t::MODE_SAFE_STOP;
}

// ---- iterate ----------------------------------------------------------------------------------

void to_message(const control::AdmmIterate& it, concord::admm_iterate_t& msg) {
  msg.tick = it.tick;
  msg.iteration = it.iteration;
  msg.subsystem = it.subsystem;
  msg.sim_time = it.sim_time;
  msg.num_q = static_cast<int>(it.q.size());
  copy_to(it.q, msg.q);
  msg.num_v = static_cast<int>(it.v.size());
  copy_to(it.v, msg.v);
  const int S = static_cast<int>(it.reference.size());
  const int nf = S > 0 ? static_cast<int>(it.reference.front().contact.size()) : 0;
  msg.num_stages = S;
  msg.num_feet = nf;
  msg.base_position.resize(S);
  msg.base_quaternion.resize(S);
  msg.base_linear_velocity.resize(S);
  msg.base_angular_velocity.resize(S);
  msg.nominal_force.resize(S);
  msg.contact.resize(S);
  msg.held_up.resize(S);
  msg.foot_position.resize(S);
  msg.end_effector_position.resize(S);
  msg.end_effector_frame.resize(S);
  for (int k = 0; k < S; ++k) {
    const control::StageReference& r = it.reference[k];
    copy_to(r.base_position, msg.base_position[k]);
    msg.base_quaternion[k] = {r.base_orientation.w(), r.base_orientation.x(),
                              r.base_orientation.y(), r.base_orientation.z()};
    copy_to(r.base_linear_velocity, msg.base_linear_velocity[k]);
    copy_to(r.base_angular_velocity, msg.base_angular_velocity[k]);
    msg.nominal_force[k] = r.nominal_force;
    copy_to(r.end_effector_position, msg.end_effector_position[k]);
    msg.end_effector_frame[k] = static_cast<std::int8_t>(r.end_effector_frame);
    msg.contact[k].resize(nf);
    msg.held_up[k].resize(nf);
    msg.foot_position[k].resize(nf);
    for (int f = 0; f < nf; ++f) {
      msg.contact[k][f] = r.contact[f] ? 1 : 0;
      msg.held_up[k][f] = r.held_up_at(f) ? 1 : 0;
      copy_to(r.foot_position[f], msg.foot_position[k][f]);
    }
  }
  const control::AdmmInputs& a = it.admm;
  msg.rho = a.rho;
  msg.sigma = a.sigma;
  for (int d = 0; d < 6; ++d) msg.twist_weight[d] = a.twist_weight[d];
  rows_to(a.z, msg.z);
  rows_to(a.y, msg.y);
  msg.num_intervals = static_cast<int>(a.wrench.size());
  rows_to(a.wrench, msg.wrench);
  msg.wrench_weight = a.wrench_weight;
  msg.max_ipopt_iterations = it.max_ipopt_iterations;
  msg.cold_ipopt_iterations = it.cold_ipopt_iterations;
  msg.time_budget = it.time_budget;
}

void from_message(const concord::admm_iterate_t& msg, control::AdmmIterate& it) {
  it.tick = msg.tick;
  it.iteration = msg.iteration;
  it.subsystem = msg.subsystem;
  it.sim_time = msg.sim_time;
  it.q = vector_of(msg.q);
  it.v = vector_of(msg.v);
  const int S = msg.num_stages;
  const int nf = msg.num_feet;
  it.reference.resize(S);
  for (int k = 0; k < S; ++k) {
    control::StageReference& r = it.reference[k];
    r.base_position = Eigen::Map<const Eigen::Vector3d>(msg.base_position[k].data());
    r.base_orientation = Eigen::Quaterniond(msg.base_quaternion[k][0], msg.base_quaternion[k][1],
                                            msg.base_quaternion[k][2], msg.base_quaternion[k][3]);
    r.base_linear_velocity = Eigen::Map<const Eigen::Vector3d>(msg.base_linear_velocity[k].data());
    r.base_angular_velocity =
        Eigen::Map<const Eigen::Vector3d>(msg.base_angular_velocity[k].data());
    r.nominal_force = msg.nominal_force[k];
    r.end_effector_position =
        Eigen::Map<const Eigen::Vector3d>(msg.end_effector_position[k].data());
    r.end_effector_frame = msg.end_effector_frame[k] == concord::admm_iterate_t::EE_FRAME_WORLD
                               ? control::EndEffectorFrame::kWorld
                               : control::EndEffectorFrame::kTrunk;
    r.contact.resize(nf);
    r.held_up.resize(nf);
    r.foot_position.resize(nf);
    for (int f = 0; f < nf; ++f) {
      r.contact[f] = msg.contact[k][f] != 0;
      r.held_up[f] = msg.held_up[k][f] != 0;
      r.foot_position[f] = Eigen::Map<const Eigen::Vector3d>(msg.foot_position[k][f].data());
    }
  }
  control::AdmmInputs& a = it.admm;
  a.rho = msg.rho;
  a.sigma = msg.sigma;
  for (int d = 0; d < 6; ++d) a.twist_weight[d] = msg.twist_weight[d];
  rows_from(msg.z, a.z);
  rows_from(msg.y, a.y);
  rows_from(msg.wrench, a.wrench);
  a.wrench_weight = msg.wrench_weight;
  it.max_ipopt_iterations = msg.max_ipopt_iterations;
  it.cold_ipopt_iterations = msg.cold_ipopt_iterations;
  it.time_budget = msg.time_budget;
}

// ---- answer -----------------------------------------------------------------------------------

void to_message(const control::SubsystemSolution& a, concord::subsystem_solution_t& msg) {
  msg.tick = a.tick;
  msg.iteration = a.iteration;
  msg.subsystem = a.subsystem;
  msg.status = a.status;
  msg.ipopt_iterations = a.ipopt_iterations;
  msg.usable = a.usable;
  msg.cold_start = a.cold_start;
  msg.cost = a.cost;
  msg.max_dynamics_residual = a.max_dynamics_residual;
  msg.solve_time = a.solve_time;
  msg.eval_time = a.eval_time;
  msg.receive_to_send = a.receive_to_send;
  msg.receive_to_send_cpu = a.receive_to_send_cpu;
  msg.num_stages = static_cast<int>(a.base_twist.size());
  rows_to(a.base_twist, msg.base_twist);
  rows_to(a.base_pose, msg.base_pose);
  const int N = static_cast<int>(a.free_twist.size());
  msg.num_intervals = N;
  rows_to(a.free_twist, msg.free_twist);
  rows_to(a.wrench, msg.wrench);
  msg.mobility.resize(N);
  for (int k = 0; k < N; ++k) {
    std::vector<double>& row = msg.mobility[k];
    row.resize(kMobilityEntries);
    int e = 0;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j <= i; ++j) row[e++] = a.mobility[k](i, j);
    }
  }
  msg.num_joints = static_cast<int>(a.joint_index.size());
  msg.joint_index.assign(a.joint_index.begin(), a.joint_index.end());
  copy_to(a.tau, msg.tau);
  copy_to(a.q_next, msg.q_next);
  copy_to(a.v_next, msg.v_next);
  msg.q_plan.resize(a.q_plan.size());
  msg.v_plan.resize(a.v_plan.size());
  msg.tau_plan.resize(a.tau_plan.size());
  for (std::size_t k = 0; k < a.q_plan.size(); ++k) copy_to(a.q_plan[k], msg.q_plan[k]);
  for (std::size_t k = 0; k < a.v_plan.size(); ++k) copy_to(a.v_plan[k], msg.v_plan[k]);
  for (std::size_t k = 0; k < a.tau_plan.size(); ++k) copy_to(a.tau_plan[k], msg.tau_plan[k]);
}

void from_message(const concord::subsystem_solution_t& msg, control::SubsystemSolution& a) {
  a.tick = msg.tick;
  a.iteration = msg.iteration;
  a.subsystem = msg.subsystem;
  a.status = msg.status;
  a.ipopt_iterations = msg.ipopt_iterations;
  a.usable = msg.usable;
  a.cold_start = msg.cold_start;
  a.cost = msg.cost;
  a.max_dynamics_residual = msg.max_dynamics_residual;
  a.solve_time = msg.solve_time;
  a.eval_time = msg.eval_time;
  a.receive_to_send = msg.receive_to_send;
  a.receive_to_send_cpu = msg.receive_to_send_cpu;
  rows_from(msg.base_twist, a.base_twist);
  rows_from(msg.base_pose, a.base_pose);
  rows_from(msg.free_twist, a.free_twist);
  rows_from(msg.wrench, a.wrench);
  const int N = msg.num_intervals;
  a.mobility.resize(N);
  for (int k = 0; k < N; ++k) {
    int e = 0;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j <= i; ++j) {
        a.mobility[k](i, j) = msg.mobility[k][e];
        a.mobility[k](j, i) = msg.mobility[k][e++];
      }
    }
  }
  a.joint_index.assign(msg.joint_index.begin(), msg.joint_index.end());
  a.tau = vector_of(msg.tau);
  a.q_next = vector_of(msg.q_next);
  a.v_next = vector_of(msg.v_next);
  a.q_plan.resize(msg.q_plan.size());
  a.v_plan.resize(msg.v_plan.size());
  a.tau_plan.resize(msg.tau_plan.size());
  for (std::size_t k = 0; k < msg.q_plan.size(); ++k) a.q_plan[k] = vector_of(msg.q_plan[k]);
  for (std::size_t k = 0; k < msg.v_plan.size(); ++k) a.v_plan[k] = vector_of(msg.v_plan[k]);
  for (std::size_t k = 0; k < msg.tau_plan.size(); ++k) a.tau_plan[k] = vector_of(msg.tau_plan[k]);
}

// ---- motion command ---------------------------------------------------------------------------

void to_message(const control::MotionCommand& c, double sim_time, concord::motion_command_t& msg) {
  msg.sim_time = sim_time;
  msg.forward = c.forward;
  msg.lateral = c.lateral;
  msg.yaw_rate = c.yaw_rate;
  msg.trunk_height = c.trunk_height;
  msg.roll = c.roll;
  msg.pitch = c.pitch;
  msg.stop = c.stop;
  msg.gait = c.gait ? control::to_string(*c.gait) : "";  // "": keep the gait
  for (int i = 0; i < 3; ++i) msg.end_effector[i] = c.end_effector[i];
  msg.end_effector_trajectory =
      c.end_effector_trajectory ? control::to_string(*c.end_effector_trajectory) : "";  // hold
  msg.end_effector_radius = c.end_effector_radius;
  msg.end_effector_frequency = c.end_effector_frequency;
  msg.deadman_timeout = c.deadman_timeout;
  msg.source = c.source;
}

void from_message(const concord::motion_command_t& msg, control::MotionCommand& c) {
  c.forward = msg.forward;
  c.lateral = msg.lateral;
  c.yaw_rate = msg.yaw_rate;
  c.trunk_height = msg.trunk_height;
  c.roll = msg.roll;
  c.pitch = msg.pitch;
  c.stop = msg.stop;
  c.gait = control::kGaitNames.parse(msg.gait);  // "" (or a name validate refuses): keep it
  for (int i = 0; i < 3; ++i) c.end_effector[i] = msg.end_effector[i];
  c.end_effector_trajectory =
      control::kEndEffectorTrajectoryNames.parse(msg.end_effector_trajectory);
  c.end_effector_radius = msg.end_effector_radius;
  c.end_effector_frequency = msg.end_effector_frequency;
  c.deadman_timeout = msg.deadman_timeout;
  c.source = msg.source;
}

// ---- status and timing ------------------------------------------------------------------------

void to_message(const control::TickRecord& r, std::int64_t dropped_messages,
                concord::admm_status_t& msg) {
  msg.tick = r.tick;
  msg.iteration = r.iterations;
  msg.num_subsystems = static_cast<int>(r.subsystems.size());
  msg.subsystems = r.subsystems;
  msg.num_iterations = static_cast<int>(r.primal_residual.size());
  msg.primal_residual = r.primal_residual;
  msg.dual_residual = r.dual_residual;
  msg.rho = r.rho;
  msg.converged = r.converged;
  msg.stop_reason = static_cast<std::int8_t>(r.stop_reason);
  msg.missing_answers = r.missing_answers;
  msg.dropped_messages = dropped_messages;
}

void to_message(const control::TickRecord& r, concord::mpc_timing_t& msg) {
  msg.tick = r.tick;
  msg.iteration = r.iterations;
  msg.sim_time = r.sim_time;
  msg.tick_time = r.tick_time;
  msg.reference_time = r.reference_time;
  msg.coordinator_time = r.coordinator_time;
  msg.num_subsystems = static_cast<int>(r.subsystems.size());
  msg.subsystems = r.subsystems;
  msg.solve_time = r.solve_time;
  msg.solver_busy_time = r.solver_busy_time;
  msg.num_iterations = static_cast<int>(r.round_trip.size());
  msg.critical_compute = r.critical_compute;
  msg.critical_cpu = r.critical_cpu;
  msg.round_trip = r.round_trip;
}

void to_message(const control::HealthEvent& e, const std::string& source, double sim_time,
                std::int64_t tick, concord::health_t& msg) {
  msg.source = source;
  msg.sim_time = sim_time;
  msg.tick = tick;
  msg.kind = static_cast<std::int8_t>(e.kind);
  msg.subject = e.subject;
  msg.detail = e.detail;
}

}  // namespace concord::messages

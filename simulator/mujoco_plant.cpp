#include "simulator/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace concord::simulator {

MujocoPlant::MujocoPlant(const std::string& mjcf, const std::vector<std::string>& joints,
                         const std::vector<std::string>& feet) {
  if (!std::filesystem::is_regular_file(mjcf))
    throw std::runtime_error(mjcf + ": no such file (the config's robot.mjcf)");
  char error[1000] = "";
  m_ = mj_loadXML(mjcf.c_str(), nullptr, error, sizeof(error));
  if (!m_) {
    std::string why = error;
    std::replace(why.begin(), why.end(), '\n', ' ');  // one line
    throw std::runtime_error(mjcf + ": MuJoCo could not load the scene: " + why);
  }
  d_ = mj_makeData(m_);
  for (int j = 0; j < m_->njnt; ++j) {
    if (m_->jnt_type[j] == mjJNT_FREE) {
      free_qpos_ = m_->jnt_qposadr[j];
      free_dof_ = m_->jnt_dofadr[j];
      trunk_ = m_->jnt_bodyid[j];
    }
  }
  if (trunk_ < 0)
    throw std::runtime_error(mjcf + ": no free joint (the floating base) in the scene");
  for (const auto& name : joints) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw std::runtime_error(mjcf + ": no joint '" + name + "'");
    qpos_adr_.push_back(m_->jnt_qposadr[j]);
    dof_adr_.push_back(m_->jnt_dofadr[j]);
    int act = -1;
    for (int a = 0; a < m_->nu; ++a) {
      if (m_->actuator_trntype[a] == mjTRN_JOINT && m_->actuator_trnid[2 * a] == j) act = a;
    }
    if (act < 0) throw std::runtime_error(mjcf + ": no actuator drives joint '" + name + "'");
    actuator_.push_back(act);
  }
  for (const auto& name : feet) {
    const int b = mj_name2id(m_, mjOBJ_BODY, name.c_str());
    if (b < 0) throw std::runtime_error(mjcf + ": no foot body '" + name + "'");
    int geom = -1;
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] == b && m_->geom_type[g] == mjGEOM_SPHERE) geom = g;
    }
    if (geom < 0) throw std::runtime_error(mjcf + ": foot body '" + name + "' has no sphere geom");
    foot_geom_.push_back(geom);
  }
  for (int g = 0; g < m_->ngeom; ++g) {
    if (m_->geom_type[g] == mjGEOM_PLANE) floor_geom_ = g;
  }
  const int n = num_joints();
  command_.tau_ff.setZero(n);
  command_.q_des.setZero(n);
  command_.v_des.setZero(n);
  command_.kp.setZero(n);
  command_.kd.setZero(n);
  last_tau_.setZero(n);
  reset("stand");
}

MujocoPlant::~MujocoPlant() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoPlant::reset(const std::string& keyframe) {
  const int key = keyframe.empty() ? -1 : mj_name2id(m_, mjOBJ_KEY, keyframe.c_str());
  // Checked before touching the data, so that a bad name leaves the plant as it was.
  if (!keyframe.empty() && key < 0)
    throw std::runtime_error("the scene has no keyframe '" + keyframe + "'");
  mj_resetData(m_, d_);
  if (key >= 0) mj_resetDataKeyframe(m_, d_, key);
  mj_forward(m_, d_);
  find_floor_contacts();
  // Until a command arrives, hold the keyframe posture.
  const PlantState s = state();
  command_.q_des = s.q.tail(num_joints());
  command_.v_des.setZero();
  command_.tau_ff.setZero();
  command_.kp.setConstant(hold_kp_);
  command_.kd.setConstant(hold_kd_);
  command_.damping = false;
  push_until_ = -1;
  last_tau_.setZero();
}

void MujocoPlant::apply_mismatch(const PlantMismatch& x) {
  if (!(std::isfinite(x.trunk_mass_scale) && x.trunk_mass_scale > 0))
    throw std::invalid_argument("trunk mass scale must be > 0");
  if (!(std::isfinite(x.payload_mass) && x.payload_mass >= 0 && x.payload_position.allFinite()))
    throw std::invalid_argument("payload: a mass >= 0 kg at a finite position");
  if (!(std::isfinite(x.friction) && x.friction >= 0))
    throw std::invalid_argument("friction must be >= 0 (0: the scene's)");
  if (!x.any()) return;  // the scene as loaded, to the bit
  // The changes are relative to the model in memory: a second one would compound the first.
  if (mismatched_) throw std::invalid_argument("the plant already has a mismatch (one per plant)");
  mismatched_ = true;
  if (x.friction > 0) {
    // A contact takes the larger of its two geoms' friction: set both sides.
    if (floor_geom_ >= 0) m_->geom_friction[3 * floor_geom_] = x.friction;
    for (int g : foot_geom_) m_->geom_friction[3 * g] = x.friction;
  }
  if (x.trunk_mass_scale != 1.0 || x.payload_mass != 0) set_trunk_inertia(x);
  mj_setConst(m_, d_);  // the derived quantities (subtree masses, ...) from the new ones
}

void MujocoPlant::set_trunk_inertia(const PlantMismatch& x) {
  const int b = trunk_;
  // The trunk's inertia about its centre of mass, in the body frame (MuJoCo keeps its principal
  // axes: body_iquat, body_inertia), scaled; the payload adds a point mass; then back to principal
  // axes about the new centre of mass.
  const Eigen::Quaterniond iq(m_->body_iquat[4 * b], m_->body_iquat[4 * b + 1],
                              m_->body_iquat[4 * b + 2], m_->body_iquat[4 * b + 3]);
  const Eigen::Matrix3d R = iq.toRotationMatrix();
  const Eigen::Vector3d principal(m_->body_inertia[3 * b], m_->body_inertia[3 * b + 1],
                                  m_->body_inertia[3 * b + 2]);
  const double mass = m_->body_mass[b] * x.trunk_mass_scale;
  const Eigen::Vector3d com(m_->body_ipos[3 * b], m_->body_ipos[3 * b + 1],
                            m_->body_ipos[3 * b + 2]);
  Eigen::Matrix3d I = x.trunk_mass_scale * (R * principal.asDiagonal() * R.transpose());
  const double total = mass + x.payload_mass;
  const Eigen::Vector3d c = (mass * com + x.payload_mass * x.payload_position) / total;
  auto shifted = [](double m, const Eigen::Vector3d& d) {  // a point mass m at d from the axis
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  I += shifted(mass, com - c) + shifted(x.payload_mass, x.payload_position - c);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1;  // a rotation
  const Eigen::Quaterniond q(axes);
  m_->body_mass[b] = total;
  for (int i = 0; i < 3; ++i) {
    m_->body_ipos[3 * b + i] = c[i];
    m_->body_inertia[3 * b + i] = eig.eigenvalues()[i];
  }
  m_->body_iquat[4 * b] = q.w();
  m_->body_iquat[4 * b + 1] = q.x();
  m_->body_iquat[4 * b + 2] = q.y();
  m_->body_iquat[4 * b + 3] = q.z();
}

double MujocoPlant::total_mass() const {
  double m = 0;
  for (int b = 0; b < m_->nbody; ++b) m += m_->body_mass[b];
  return m;
}

void MujocoPlant::perturb(unsigned seed, double joint_rad, double height_m, double angle_rad) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < num_joints(); ++i) d_->qpos[qpos_adr_[i]] += joint_rad * u(rng);
  d_->qpos[free_qpos_ + 2] += height_m * u(rng);
  const double roll = angle_rad * u(rng), pitch = angle_rad * u(rng);
  const int a = free_qpos_ + 3;
  const Eigen::Quaterniond q0(d_->qpos[a], d_->qpos[a + 1], d_->qpos[a + 2], d_->qpos[a + 3]);
  const Eigen::Quaterniond q = q0 * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY());
  d_->qpos[a] = q.w();
  d_->qpos[a + 1] = q.x();
  d_->qpos[a + 2] = q.y();
  d_->qpos[a + 3] = q.z();
  for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = 0;
  mj_forward(m_, d_);
  find_floor_contacts();
  command_.q_des = state().q.tail(num_joints());
}

void MujocoPlant::set_hold_gains(double kp, double kd) {
  if (!(std::isfinite(kp) && std::isfinite(kd) && kp >= 0 && kd >= 0))
    throw std::invalid_argument("hold gains must be finite and >= 0");
  hold_kp_ = kp;
  hold_kd_ = kd;
}

void MujocoPlant::set_command(const JointCommand& c) {
  const int n = num_joints();
  for (const Eigen::VectorXd* v : {&c.tau_ff, &c.q_des, &c.v_des, &c.kp, &c.kd}) {
    if (v->size() != n) {
      throw std::invalid_argument("joint command has " + std::to_string(v->size()) +
                                  " entries, the robot " + std::to_string(n) + " joints");
    }
    if (!v->allFinite()) throw std::invalid_argument("joint command carries a NaN or Inf");
  }
  command_ = c;
}

void MujocoPlant::push(const Eigen::Vector3d& force, double duration) {
  push_force_ = force;
  push_until_ = d_->time + duration;
}

double MujocoPlant::damping_limit(int i) const {
  return d_->qM[m_->dof_Madr[dof_adr_[i]]] / m_->opt.timestep;
}

void MujocoPlant::apply_control() {
  for (int i = 0; i < num_joints(); ++i) {
    const double q = d_->qpos[qpos_adr_[i]], v = d_->qvel[dof_adr_[i]];
    // The drives damp continuously; one explicit step of damping kd on a joint of inertia M
    // multiplies its velocity by 1 - kd dt / M, which flips sign above M / dt and diverges
    // above 2 M / dt (the Z1's wrist roll: M = 1.8e-4 kg m^2, so kd 3 is 16 M / dt and it chatters
    // from limit to limit). Above M / dt the step can only stop the joint, so kd is capped there.
    const double kd = std::min(command_.kd[i], damping_limit(i));
    double tau = command_.damping ? -kd * v
                                  : command_.tau_ff[i] + command_.kp[i] * (command_.q_des[i] - q) +
                                        kd * (command_.v_des[i] - v);
    const int a = actuator_[i];
    if (m_->actuator_ctrllimited[a]) {
      tau = std::clamp(tau, m_->actuator_ctrlrange[2 * a], m_->actuator_ctrlrange[2 * a + 1]);
    }
    d_->ctrl[a] = tau;
    last_tau_[i] = tau;
  }
  for (int k = 0; k < 6; ++k) d_->xfrc_applied[6 * trunk_ + k] = 0;
  if (d_->time < push_until_) {
    for (int k = 0; k < 3; ++k) d_->xfrc_applied[6 * trunk_ + k] = push_force_[k];
  }
}

void MujocoPlant::step(int n) {
  for (int i = 0; i < n; ++i) {
    apply_control();
    mj_step(m_, d_);
  }
  find_floor_contacts();
}

void MujocoPlant::find_floor_contacts() {
  floor_contacts_.clear();
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    if (con.geom1 != floor_geom_ && con.geom2 != floor_geom_) continue;
    const int g = con.geom1 == floor_geom_ ? con.geom2 : con.geom1;
    if (std::find(foot_geom_.begin(), foot_geom_.end(), g) != foot_geom_.end()) continue;
    floor_contacts_.push_back(g);
  }
  std::sort(floor_contacts_.begin(), floor_contacts_.end());
  floor_contacts_.erase(std::unique(floor_contacts_.begin(), floor_contacts_.end()),
                        floor_contacts_.end());
}

std::string MujocoPlant::geom_name(int geom) const {
  const char* name = mj_id2name(m_, mjOBJ_GEOM, geom);
  return name ? name : "geom " + std::to_string(geom);
}

bool MujocoPlant::is_trunk_geom(int geom) const { return m_->geom_bodyid[geom] == trunk_; }

PlantState MujocoPlant::state() const {
  const int n = num_joints();
  PlantState s;
  s.time = d_->time;
  s.q.resize(7 + n);
  s.v.resize(6 + n);
  const mjtNum* qp = d_->qpos + free_qpos_;
  const mjtNum* qv = d_->qvel + free_dof_;
  for (int k = 0; k < 7; ++k) s.q[k] = qp[k];  // MuJoCo's quaternion is (w, x, y, z) too
  const Eigen::Quaterniond r(qp[3], qp[4], qp[5], qp[6]);
  const Eigen::Vector3d v_world(qv[0], qv[1], qv[2]);
  s.v.head<3>() = r.normalized().toRotationMatrix().transpose() * v_world;  // to the base frame
  for (int k = 0; k < 3; ++k) s.v[3 + k] = qv[3 + k];                       // already body frame
  for (int i = 0; i < n; ++i) {
    s.q[7 + i] = d_->qpos[qpos_adr_[i]];
    s.v[6 + i] = d_->qvel[dof_adr_[i]];
  }
  s.tau = last_tau_;
  s.contact.assign(foot_geom_.size(), false);
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    for (std::size_t f = 0; f < foot_geom_.size(); ++f) {
      if (con.geom1 == foot_geom_[f] || con.geom2 == foot_geom_[f]) s.contact[f] = true;
    }
  }
  s.floor_contact = control::FloorContact::kFeetOnly;
  for (int g : floor_contacts_) {
    s.floor_contacts.push_back(geom_name(g));
    if (!is_trunk_geom(g)) {
      s.floor_contact = control::FloorContact::kLinks;
    } else if (s.floor_contact == control::FloorContact::kFeetOnly) {
      s.floor_contact = control::FloorContact::kTrunk;
    }
  }
  return s;
}

double MujocoPlant::time() const { return d_->time; }
double MujocoPlant::timestep() const { return m_->opt.timestep; }

}  // namespace concord::simulator

#include "solver/ocp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "common/rbd/lie.hpp"

namespace concord::solver {
namespace {

constexpr double kInf = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)
constexpr double kGravity = 9.81;

/// Left-multiplication matrix: a (x) b = left(a) b, quaternions as (w, x, y, z).
Eigen::Matrix4d quat_left(const Eigen::Vector4d& a) {
  Eigen::Matrix4d m;
  m << a[0], -a[1], -a[2], -a[3],  //
      a[1], a[0], -a[3], a[2],     //
      a[2], a[3], a[0], -a[1],     //
      a[3], -a[2], a[1], a[0];
  return m;
}
/// Right-multiplication matrix: a (x) b = right(b) a.
Eigen::Matrix4d quat_right(const Eigen::Vector4d& b) {
  Eigen::Matrix4d m;
  m << b[0], -b[1], -b[2], -b[3],  //
      b[1], b[0], b[3], -b[2],     //
      b[2], -b[3], b[0], b[1],     //
      b[3], b[2], -b[1], b[0];
  return m;
}
/// e(w) = Exp(w) as a quaternion (w, x, y, z), and its 4 x 3 derivative.
void quat_exp_with_derivative(const Vector3& w, Eigen::Vector4d& e,
                              Eigen::Matrix<double, 4, 3>& de) {
  const double t = w.norm();
  double s, c2;  // s = sin(t/2)/t, c2 = (ds/dt)/t
  if (t < 1e-4) {
    s = 0.5 - t * t / 48.0;
    c2 = -1.0 / 24.0 + t * t / 960.0;
  } else {
    s = std::sin(0.5 * t) / t;
    c2 = (0.5 * t * std::cos(0.5 * t) - std::sin(0.5 * t)) / (t * t * t);
  }
  e << std::cos(0.5 * t), s * w;
  de.row(0) = -0.5 * s * w.transpose();
  de.bottomRows<3>() = s * rbd::Matrix3::Identity() + c2 * w * w.transpose();
}

}  // namespace

struct OcpProblem::StageCache {
  explicit StageCache(const rbd::Model& m, int nf)
      : data(m),
        T(m.nv, m.nq),
        dyn(m.nv),
        dyn_q(m.nv, m.nq),
        dyn_v(m.nv, m.nv),
        Jc(nf),
        integ(m.nq),
        dpos_dquat(3, 4),
        dquat_dquat(4, 4),
        dquat_dw(4, 3),
        slip(nf),
        slip_qc(nf),
        foot_pos(nf),
        foot_pos_qc(nf),
        q(m.nq) {
    forces.resize(nf);
    // Sized and zeroed here: the sparsity pass (emit_jacobian / emit_hessian in the problem's
    // constructor) walks these before the first evaluation.
    T.setZero();
    dyn_q.setZero();
    dyn_v.setZero();
    dpos_dquat.setZero();
    dquat_dquat.setZero();
    dquat_dw.setZero();
    R.setZero();
    Rdt.setZero();
    for (int f = 0; f < nf; ++f) {
      Jc[f].setZero(3, m.nv);
      slip_qc[f].setZero(3, m.nq);
      foot_pos_qc[f].setZero(3, m.nq);
    }
    Hq.setZero(m.nq, m.nq);
  }
  rbd::Data data;
  MatrixX T;  // tangent_from_coordinates at q_k
  VectorX dyn;
  MatrixX dyn_q, dyn_v;  // d dyn / d q_k (coordinates), d dyn / d v_k; d / d v_{k+1} is data.M
  std::vector<rbd::Matrix3X> Jc;  // linear Jacobians of the feet at q_k (3 x nv)
  VectorX integ;                  // q_{k+1} - f(q_k, v_{k+1})
  Eigen::Matrix3d R, Rdt;         // base orientation; d pos / d v_lin
  MatrixX dpos_dquat, dquat_dquat, dquat_dw;
  std::vector<Vector3> slip;         // foot velocity at (q_k, v_{k+1})
  std::vector<MatrixX> slip_qc;      // 3 x nq
  std::vector<Vector3> foot_pos;     // at q_k
  std::vector<MatrixX> foot_pos_qc;  // 3 x nq
  std::vector<rbd::PointForce> forces;
  VectorX q;  // q_k with its quaternion normalized
  VectorX a;  // (v_{k+1} - v_k) / dt
  rbd::Matrix6X J6;
  rbd::Matrix3X dvdq, dvdv;
  MatrixX Hq;  // dense q-block of the cost Hessian
  // The stage's own variables at the last evaluation, and what was computed there: 0 nothing,
  // 1 values, 2 values and derivatives (see evaluate_stage).
  VectorX input;
  unsigned contact_mask = 0;  // the stance feet (bit i: foot i) when the forces depend on them
  bool input_valid = false;
  int level = 0;
};

OcpProblem::OcpProblem(const config::Config& config, const std::string& name, int threads)
    : config_(config), sub_(config.subsystem(name)), threads_(std::max(1, threads)) {
  // The robot's joint list, to check the subsystem against it and map its joints.
  const rbd::Model robot = rbd::build_model(config.robot.urdf, {{}, 1.0, config.robot.feet});
  const std::vector<std::string> robot_joints = robot.joint_names();
  config::check_subsystem(config, sub_, robot_joints);
  rbd::ModelOptions options;
  if (!(sub_.joints.size() == 1 && sub_.joints[0] == "all")) options.joints = sub_.joints;
  options.base_inertia_share = sub_.base_share;
  options.required_frames = sub_.feet;
  model_ = rbd::build_model(config.robot.urdf, options);

  dt_ = config.ocp.stage_dt;
  N_ = static_cast<int>(dt_.size());
  nv_ = model_.nv;
  nq_ = model_.nq;
  nj_ = model_.num_joints();
  nf_ = static_cast<int>(sub_.feet.size());
  // The whole robot has no interface; every other subsystem gets its interface wrench as a
  // variable.
  nw_ = (sub_.joints.size() == 1 && sub_.joints[0] == "all") ? 0 : 6;
  nx_ = nv_ + nq_;
  nu_ = nj_ + 3 * nf_ + nw_;
  n_ = N_ * (nx_ + nu_) + nx_;
  nh_ = config.ocp.swing_clearance > 0 || config.ocp.touchdown_height > 0 ? nf_ : 0;
  rows_per_stage_ = nv_ + nq_ + 7 * nf_ + nh_;
  m_ = N_ * rows_per_stage_;

  for (const auto& j : model_.joint_names()) {
    joint_robot_index_.push_back(static_cast<int>(
        std::find(robot_joints.begin(), robot_joints.end(), j) - robot_joints.begin()));
  }
  posture_.resize(nj_);
  for (int j = 0; j < nj_; ++j)
    posture_[j] = config.robot.nominal_joints.at(model_.joint_names()[j]);
  stance_posture_ = posture_;

  // Which tangent indices can couple in M, dtau/dq, dtau/dv: ancestors and descendants.
  std::vector<int> body_of(nv_);
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    for (int i = 0; i < model_.bodies[b].nv; ++i)
      body_of[model_.bodies[b].idx_v + i] = static_cast<int>(b);
  }
  auto is_ancestor = [&](int a, int b) {  // a is b or an ancestor of b
    for (int x = b; x >= 0; x = model_.bodies[x].parent) {
      if (x == a) return true;
    }
    return false;
  };
  related_.setZero(nv_, nv_);
  for (int r = 0; r < nv_; ++r) {
    for (int c = 0; c < nv_; ++c) {
      related_(r, c) = is_ancestor(body_of[r], body_of[c]) || is_ancestor(body_of[c], body_of[r]);
    }
  }
  for (const auto& foot : sub_.feet) {
    const int frame = model_.frame_id(foot);
    foot_frame_.push_back(frame);
    foot_body_.push_back(model_.frames[frame].body);
    foot_robot_index_.push_back(
        static_cast<int>(std::find(config.robot.feet.begin(), config.robot.feet.end(), foot) -
                         config.robot.feet.begin()));
    std::vector<int> chain(nv_, 0);
    for (int c = 0; c < nv_; ++c) chain[c] = is_ancestor(body_of[c], foot_body_.back());
    foot_chain_v_.push_back(chain);
  }
  joint_foot_.assign(nj_, -1);
  for (int f = 0; f < nf_; ++f) {
    for (int j = 0; j < nj_; ++j) {
      if (foot_chain_v_[f][6 + j]) joint_foot_[j] = f;
    }
  }

  if (!config.robot.end_effector_frame.empty() &&
      model_.has_frame(config.robot.end_effector_frame) &&
      model_.frames[model_.frame_id(config.robot.end_effector_frame)].body != 0) {
    ee_frame_ = model_.frame_id(config.robot.end_effector_frame);
  }
  for (int k = 0; k <= N_; ++k) {
    cache_.push_back(std::make_unique<StageCache>(model_, nf_));
    cache_.back()->input.setZero(k < N_ ? 2 * nq_ + 2 * nv_ + nj_ + 3 * nf_ + nw_ : nq_);
  }
  hess_diag_.setZero(n_);
  int count = 0;
  emit_jacobian([&](int, int, double) { ++count; });
  nnz_jac_ = count;
  count = 0;
  emit_hessian([&](int, int, double) { ++count; });
  nnz_hess_ = count;
  grad_.setZero(n_);
  g_.setZero(m_);
  jac_.setZero(nnz_jac_);
  hess_.setZero(nnz_hess_);

  q0_ = model_.neutral();
  q0_[2] = config.gait.base_height;
  for (int j = 0; j < nj_; ++j) q0_[7 + j] = posture_[j];
  v0_.setZero(nv_);
  ref_.assign(N_ + 1, StageReference{});
  const double weight =
      robot.total_mass() * kGravity / std::max<std::size_t>(1, config.robot.feet.size());
  for (auto& r : ref_) {
    r.base_position = q0_.head<3>();
    r.contact.assign(config.robot.feet.size(), true);
    r.foot_position.assign(config.robot.feet.size(), Vector3::Zero());
    r.nominal_force = weight;
    for (int d = 0; d < 3; ++d) r.end_effector_position[d] = config.robot.end_effector_target[d];
  }
  for (auto& term : make_cost_terms(*this)) add_cost(std::move(term));
}

CostTerm& OcpProblem::add_cost(std::unique_ptr<CostTerm> term) {
  std::vector<Residual> stages(N_ + 1);
  for (int k = 0; k <= N_; ++k) {
    const int d = term->dimension(*this, k);
    stages[k].r.setZero(d);
    stages[k].selection = term->selection();
    if (stages[k].selection) {
      stages[k].index.assign(d, 0);
    } else {
      stages[k].dq.setZero(d, nq_);
    }
  }
  // A selection's indices are known only after its first residual; the Hessian's structure
  // does not depend on them (the v, q and u diagonals are all in it).
  residuals_.push_back(std::move(stages));
  costs_.push_back(std::move(term));
  term_cost_.setZero(static_cast<int>(costs_.size()));
  return *costs_.back();
}

double OcpProblem::stage_weight(int k) const {
  return k < N_ ? dt_[k] : config_.ocp.terminal_factor * dt_[N_ - 1];
}

OcpProblem::~OcpProblem() = default;

void OcpProblem::set_contact_encoding(ContactEncoding encoding) {
  if (encoding == encoding_) return;
  encoding_ = encoding;
  int count = 0;
  emit_jacobian([&](int, int, double) { ++count; });
  nnz_jac_ = count;
  jac_.setZero(nnz_jac_);
  for (auto& c : cache_) c->input_valid = false;  // the dynamics' forces follow the encoding
}

double OcpProblem::swing_floor(int k, int i) const {
  const double radius = config_.robot.foot_radius;  // the frame is the sphere's centre
  const double lift = ref_[k + 1].foot_position[foot_robot_index_[i]].z() - radius;
  // A gait's swing lifts the foot by at most gait.step_height; a foot held up (the two-foot gaits'
  // front feet, held by the joint posture) or coming down from there is far higher: no floor.
  // The lift decides, not StageReference::held_up: as the front feet leave the floor their
  // reference is still low, and the floor row keeps them off it (without it the centralized
  // two-foot walk fell at 14.3 s in one process).
  if (stance(k, i) || lift <= 0 || lift > config_.gait.step_height + 1e-9) return radius - 1.0;
  return radius + config_.ocp.swing_clearance * lift;
}

double OcpProblem::foot_ceiling(int k, int i) const {
  const double h = config_.ocp.touchdown_height;
  if (h <= 0) return kInf;
  // Stage k touches down: the foot's first stance stage after a swing (stage 0's contact is as
  // measured, its touchdown past). Every other stage's bound is far overhead but finite, so that
  // the row's kind never changes (the constant encoding).
  const int f = foot_robot_index_[i];
  const bool touchdown = k > 0 && ref_[k].contact[f] && !ref_[k - 1].contact[f];
  return config_.robot.foot_radius + (touchdown ? h : 10.0);
}

Vector3 OcpProblem::placeholder_force(int k) const {
  // Well inside the pyramid (its apex is where the Newton step degenerates, docs/ocp.md).
  return Vector3(0, 0, std::max(ref_[k].nominal_force, 1.0));
}

void OcpProblem::set_initial_state(const VectorX& q, const VectorX& v) {
  if (q.size() != nq_ || v.size() != nv_) {
    throw std::invalid_argument("subsystem '" + sub_.name + "': initial state has sizes " +
                                std::to_string(q.size()) + "/" + std::to_string(v.size()) +
                                ", expected nq " + std::to_string(nq_) + ", nv " +
                                std::to_string(nv_));
  }
  if (!q.allFinite() || !v.allFinite()) {
    throw std::invalid_argument("subsystem '" + sub_.name + "': initial state is not finite");
  }
  rbd::check_quaternion(q, 1e-3);
  q0_ = q;
  q0_.segment<4>(3).normalize();
  v0_ = v;
}

void OcpProblem::state_from_robot(const double* q_robot, const double* v_robot, VectorX& q,
                                  VectorX& v) const {
  q.resize(nq_);
  v.resize(nv_);
  for (int i = 0; i < 7; ++i) q[i] = q_robot[i];
  for (int i = 0; i < 6; ++i) v[i] = v_robot[i];
  for (int j = 0; j < nj_; ++j) {
    q[7 + j] = q_robot[7 + joint_robot_index_[j]];
    v[6 + j] = v_robot[6 + joint_robot_index_[j]];
  }
}

void OcpProblem::set_reference(const std::vector<StageReference>& reference) {
  if (static_cast<int>(reference.size()) != N_ + 1) {
    throw std::invalid_argument("subsystem '" + sub_.name + "': reference has " +
                                std::to_string(reference.size()) +
                                " stages, expected N + 1 = " + std::to_string(N_ + 1));
  }
  for (const auto& r : reference) {
    if (r.contact.size() != config_.robot.feet.size() ||
        r.foot_position.size() != config_.robot.feet.size()) {
      throw std::invalid_argument("subsystem '" + sub_.name +
                                  "': reference needs one contact flag and "
                                  "one foot position per robot foot");
    }
  }
  ref_ = reference;
  if (config_.ocp.posture_follows_stance) update_stance_posture();
}

void OcpProblem::update_stance_posture() {
  // Damped Gauss-Newton on each stance leg's joints, the trunk at stage 0's reference pose: the
  // foot at its reference position (for a stance foot, where it is), in the trunk's frame.
  stance_posture_ = posture_;
  const StageReference& r = ref_[0];
  const rbd::Matrix3 R = r.base_orientation.normalized().toRotationMatrix();
  VectorX q = model_.neutral();
  q.tail(nj_) = posture_;
  if (!ik_data_) ik_data_ = std::make_unique<rbd::Data>(model_);
  rbd::Data& data = *ik_data_;
  rbd::Matrix6X J;
  for (int i = 0; i < nf_; ++i) {
    if (!stance(0, i)) continue;
    // The trunk where it is horizontally (the references' x and y may step, as on the switch
    // onto two feet), at its reference height and attitude.
    const Vector3 base(q0_[0], q0_[1], r.base_position.z());
    const Vector3 target = R.transpose() * (r.foot_position[foot_robot_index_[i]] - base);
    std::vector<int> chain;  // the leg's joints (tangent indices past the base)
    for (int c = 6; c < nv_; ++c) {
      if (foot_chain_v_[i][c]) chain.push_back(c);
    }
    for (int iteration = 0; iteration < 20; ++iteration) {
      rbd::forward_kinematics(model_, data, q);
      rbd::Matrix3 Rf;
      Vector3 p;
      rbd::frame_placement(model_, data, foot_frame_[i], Rf, p);
      const Vector3 e = target - p;
      if (e.norm() < 1e-5) break;
      rbd::frame_jacobian(model_, data, foot_frame_[i], rbd::ReferenceFrame::kLocalWorldAligned, J);
      MatrixX Jl(3, chain.size());
      for (std::size_t c = 0; c < chain.size(); ++c) Jl.col(c) = J.block<3, 1>(0, chain[c]);
      const MatrixX A = Jl.transpose() * Jl + 1e-4 * MatrixX::Identity(chain.size(), chain.size());
      const VectorX step = A.ldlt().solve(Jl.transpose() * e);
      for (std::size_t c = 0; c < chain.size(); ++c) {
        const int j = chain[c] - 6;
        const rbd::Body& b = model_.bodies[j + 1];
        q[7 + j] = std::clamp(q[7 + j] + step[c], b.lower, b.upper);
      }
    }
    for (const int c : chain) stance_posture_[c - 6] = q[7 + c - 6];
  }
}

void OcpProblem::bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  std::fill(x_l, x_l + n_, -kInf);
  std::fill(x_u, x_u + n_, kInf);
  for (int i = 0; i < nv_; ++i) x_l[idx_v(0) + i] = x_u[idx_v(0) + i] = v0_[i];
  for (int i = 0; i < nq_; ++i) x_l[idx_q(0) + i] = x_u[idx_q(0) + i] = q0_[i];
  for (int k = 1; k <= N_; ++k) {
    for (int j = 0; j < nj_; ++j) {
      const rbd::Body& b = model_.bodies[j + 1];
      x_l[idx_q(k) + 7 + j] = std::max(-kInf, b.lower);
      x_u[idx_q(k) + 7 + j] = std::min(kInf, b.upper);
      x_l[idx_v(k) + 6 + j] = std::max(-kInf, -b.velocity);
      x_u[idx_v(k) + 6 + j] = std::min(kInf, b.velocity);
    }
  }
  const double mu = config_.ocp.friction_mu, fmax = config_.ocp.max_normal_force;
  for (int k = 0; k < N_; ++k) {
    for (int j = 0; j < nj_; ++j) {
      const double e = std::min(kInf, model_.bodies[j + 1].effort);
      x_l[idx_tau(k) + j] = -e;
      x_u[idx_tau(k) + j] = e;
    }
    const int off = constraint_offset(k);
    for (int r = 0; r < nv_ + nq_; ++r) g_l[off + r] = g_u[off + r] = 0.0;
    for (int i = 0; i < nf_; ++i) {
      // The constant-structure encoding: every foot keeps the stance bounds and rows; a swing
      // foot's no-slip rows hold its placeholder force instead (fill_constraints).
      const bool stance =
          ref_[k].contact[foot_robot_index_[i]] || encoding_ == ContactEncoding::kConstantStructure;
      const int il = idx_lambda(k) + 3 * i;
      for (int d = 0; d < 3; ++d) {
        x_l[il + d] = stance ? (d == 2 ? 0.0 : -mu * fmax) : 0.0;
        x_u[il + d] = stance ? (d == 2 ? fmax : mu * fmax) : 0.0;
      }
      const int fr = off + nv_ + nq_ + 4 * i;
      for (int r = 0; r < 4; ++r) {
        g_l[fr + r] = -kInf;
        g_u[fr + r] = stance ? 0.0 : kInf;
      }
      const int sr = off + nv_ + nq_ + 4 * nf_ + 3 * i;
      for (int r = 0; r < 3; ++r) {
        g_l[sr + r] = stance ? 0.0 : -kInf;
        g_u[sr + r] = stance ? 0.0 : kInf;
      }
      if (nh_ > 0) {
        g_l[clearance_row(k, i)] = swing_floor(k, i);
        g_u[clearance_row(k, i)] = foot_ceiling(k, i);
      }
    }
  }
}

template <typename Emit>
void OcpProblem::emit_jacobian(Emit&& emit) const {
  const double mu = config_.ocp.friction_mu;
  for (int k = 0; k < N_; ++k) {
    const StageCache& c = *cache_[k];
    const double dt = dt_[k];
    const int off = constraint_offset(k);
    const int iq = idx_q(k), iv = idx_v(k), ivn = idx_v(k + 1), iqn = idx_q(k + 1);
    // Dynamics: dt * rnea(q_k, v_k, (v_{k+1} - v_k)/dt, lambda_k) - dt S tau_k - dt J_F^T F_k.
    for (int r = 0; r < nv_; ++r) {
      for (int col = 0; col < nq_; ++col) {
        if (col < 7 || related(r, col - 1)) emit(off + r, iq + col, c.dyn_q(r, col));
      }
      for (int col = 0; col < nv_; ++col) {
        if (related(r, col)) emit(off + r, iv + col, c.dyn_v(r, col));
      }
      for (int col = 0; col < nv_; ++col) {
        if (related(r, col)) emit(off + r, ivn + col, c.data.M(r, col));
      }
      if (r >= 6) emit(off + r, idx_tau(k) + r - 6, -dt);
      for (int i = 0; i < nf_; ++i) {
        if (!foot_chain_v_[i][r]) continue;
        const double acts = placeholder(k, i) ? 0.0 : 1.0;  // a placeholder is not a force
        for (int d = 0; d < 3; ++d) {
          emit(off + r, idx_lambda(k) + 3 * i + d, -acts * dt * c.Jc[i](d, r));
        }
      }
      if (r < nw_) emit(off + r, idx_wrench(k) + r, -dt);
    }
    // Integration: q_{k+1} - (q_k (+) v_{k+1} dt), in coordinates.
    const int oi = off + nv_;
    for (int r = 0; r < 3; ++r) {
      emit(oi + r, iq + r, -1.0);
      for (int col = 0; col < 4; ++col) emit(oi + r, iq + 3 + col, -c.dpos_dquat(r, col));
      emit(oi + r, iqn + r, 1.0);
      for (int col = 0; col < 3; ++col) emit(oi + r, ivn + col, -c.Rdt(r, col));
    }
    for (int r = 0; r < 4; ++r) {
      for (int col = 0; col < 4; ++col) emit(oi + 3 + r, iq + 3 + col, -c.dquat_dquat(r, col));
      emit(oi + 3 + r, iqn + 3 + r, 1.0);
      for (int col = 0; col < 3; ++col) emit(oi + 3 + r, ivn + 3 + col, -c.dquat_dw(r, col));
    }
    for (int j = 0; j < nj_; ++j) {
      emit(oi + 7 + j, iq + 7 + j, -1.0);
      emit(oi + 7 + j, iqn + 7 + j, 1.0);
      emit(oi + 7 + j, ivn + 6 + j, -dt);
    }
    // Friction pyramid: +-lambda_x - mu lambda_z <= 0, +-lambda_y - mu lambda_z <= 0.
    const int of = oi + nq_;
    for (int i = 0; i < nf_; ++i) {
      const int il = idx_lambda(k) + 3 * i;
      for (int r = 0; r < 4; ++r) {
        emit(of + 4 * i + r, il + r / 2, (r % 2 == 0) ? 1.0 : -1.0);
        emit(of + 4 * i + r, il + 2, -mu);
      }
    }
    // No slip: the stance foot's velocity at (q_k, v_{k+1}) is zero. With the constant-structure
    // encoding the rows also have entries on the foot's force, for a swing foot's placeholder
    // (force - placeholder_force = 0, its velocity entries then zero).
    const int os = of + 4 * nf_;
    const bool constant = encoding_ == ContactEncoding::kConstantStructure;
    for (int i = 0; i < nf_; ++i) {
      const double moving = placeholder(k, i) ? 0.0 : 1.0;
      for (int d = 0; d < 3; ++d) {
        for (int col = 0; col < nq_; ++col) {
          if (col < 7 || foot_chain_v_[i][col - 1])
            emit(os + 3 * i + d, iq + col, moving * c.slip_qc[i](d, col));
        }
        for (int col = 0; col < nv_; ++col) {
          if (foot_chain_v_[i][col]) emit(os + 3 * i + d, ivn + col, moving * c.Jc[i](d, col));
        }
        if (constant) emit(os + 3 * i + d, idx_lambda(k) + 3 * i + d, 1.0 - moving);
      }
    }
    // Clearance: the foot frame's height at q_{k+1}.
    const StageCache& next = *cache_[k + 1];
    for (int f = 0; f < nh_; ++f) {
      for (int col = 0; col < nq_; ++col) {
        if (col < 7 || foot_chain_v_[f][col - 1])
          emit(clearance_row(k, f), iqn + col, next.foot_pos_qc[f](2, col));
      }
    }
  }
}

template <typename Emit>
void OcpProblem::emit_hessian(Emit&& emit) const {
  // Lower triangle, one order for the structure and the values: per stage the v diagonal, the
  // dense q block (with its diagonal terms), then the u diagonal.
  for (int k = 0; k <= N_; ++k) {
    const StageCache& c = *cache_[k];
    for (int i = 0; i < nv_; ++i) emit(idx_v(k) + i, idx_v(k) + i, hess_diag_[idx_v(k) + i]);
    for (int i = 0; i < nq_; ++i) {
      for (int j = 0; j <= i; ++j) {
        emit(idx_q(k) + i, idx_q(k) + j, c.Hq(i, j) + (i == j ? hess_diag_[idx_q(k) + i] : 0.0));
      }
    }
    if (k == N_) break;
    for (int i = 0; i < nu_; ++i) emit(idx_tau(k) + i, idx_tau(k) + i, hess_diag_[idx_tau(k) + i]);
  }
}

void OcpProblem::jacobian_structure(int* rows, int* cols) const {
  int n = 0;
  emit_jacobian([&](int r, int c, double) {
    rows[n] = r;
    cols[n] = c;
    ++n;
  });
}

void OcpProblem::hessian_structure(int* rows, int* cols) const {
  int n = 0;
  emit_hessian([&](int r, int c, double) {
    rows[n] = r;
    cols[n] = c;
    ++n;
  });
}

bool OcpProblem::stage_inputs_unchanged(int k, const double* x) {
  StageCache& c = *cache_[k];  // c.input is sized in the constructor
  bool same = c.input_valid;
  int n = 0;
  auto take = [&](int start, int len) {
    for (int i = 0; i < len; ++i, ++n) {
      if (!(c.input[n] == x[start + i])) {  // NaN never compares equal: recomputed
        same = false;
        c.input[n] = x[start + i];
      }
    }
  };
  take(idx_q(k), nq_);
  if (k < N_) {
    take(idx_v(k), nv_);
    take(idx_v(k + 1), nv_);
    take(idx_q(k + 1), nq_);
    take(idx_tau(k), nj_);
    take(idx_lambda(k), 3 * nf_);
    if (nw_ > 0) take(idx_wrench(k), nw_);
    // With placeholders the dynamics' forces depend on the contacts too.
    unsigned mask = 0;
    for (int i = 0; i < nf_; ++i) mask |= placeholder(k, i) ? 0u : (1u << i);
    if (mask != c.contact_mask) {
      same = false;
      c.contact_mask = mask;
    }
  }
  c.input_valid = true;
  return same;
}

void OcpProblem::evaluate_stage(int k, const double* x, bool derivatives) {
  // A stage's dynamics, integration and kinematics depend only on its own variables; a
  // warm-started call starts where the last one ended, so most stages are unchanged at its first
  // evaluation (the initial state and the ADMM terms change costs and stage 0 only).
  StageCache& c = *cache_[k];
  if (!stage_inputs_unchanged(k, x)) c.level = 0;
  const int level = derivatives ? 2 : 1;
  if (c.level >= level) return;
  c.level = level;
  const Eigen::Map<const VectorX> q(x + idx_q(k), nq_);
  c.q = q;
  c.q.segment<4>(3).normalize();
  const bool terminal = k == N_;
  if (derivatives) rbd::tangent_from_coordinates(model_, q, c.T);
  if (terminal) {
    rbd::forward_kinematics(model_, c.data, c.q);
  } else {
    // Dynamics: dt * rnea(q_k, v_k, (v_{k+1} - v_k)/dt, lambda_k) - dt S tau_k - dt J_F^T F_k.
    const double dt = dt_[k];
    const Eigen::Map<const VectorX> v(x + idx_v(k), nv_), vn(x + idx_v(k + 1), nv_);
    const Eigen::Map<const VectorX> tau(x + idx_tau(k), nj_), lambda(x + idx_lambda(k), 3 * nf_);
    for (int i = 0; i < nf_; ++i) {
      c.forces[i] = {foot_frame_[i], placeholder(k, i) ? Vector3::Zero().eval()
                                                       : Vector3(lambda.segment<3>(3 * i))};
    }
    c.a = (vn - v) / dt;
    if (derivatives) {
      rbd::rnea_derivatives(model_, c.data, c.q, v, c.a, c.forces);
    } else {
      rbd::rnea(model_, c.data, c.q, v, c.a, c.forces);
    }
    c.dyn = dt * c.data.tau;
    c.dyn.tail(nj_) -= dt * tau;
    if (nw_ > 0) c.dyn.head<6>() -= dt * Eigen::Map<const Vector6>(x + idx_wrench(k));

    // Integration q_{k+1} = q_k (+) v_{k+1} dt on R^3 x SO(3), in q's coordinates.
    const Eigen::Map<const VectorX> qn(x + idx_q(k + 1), nq_);
    const Eigen::Vector4d cq = q.segment<4>(3);
    const double norm = cq.norm();
    const Eigen::Vector4d r = cq / norm;
    c.R = Eigen::Quaterniond(r[0], r[1], r[2], r[3]).toRotationMatrix();
    Eigen::Vector4d e;
    Eigen::Matrix<double, 4, 3> de;
    quat_exp_with_derivative(vn.segment<3>(3) * dt, e, de);
    c.integ.head<3>() = qn.head<3>() - (q.head<3>() + c.R * vn.head<3>() * dt);
    c.integ.segment<4>(3) = qn.segment<4>(3) - quat_left(r) * e;
    c.integ.tail(nj_) = qn.tail(nj_) - (q.tail(nj_) + vn.tail(nj_) * dt);
    if (derivatives) {
      c.dyn_q.noalias() = dt * c.data.dtau_dq * c.T;
      c.dyn_v = dt * c.data.dtau_dv - c.data.M;
      c.Rdt = c.R * dt;
      c.dpos_dquat = -c.R * rbd::skew(vn.head<3>() * dt) * c.T.block<3, 4>(3, 3);
      c.dquat_dquat = quat_right(e) * (Eigen::Matrix4d::Identity() - r * r.transpose()) / norm;
      c.dquat_dw = quat_left(r) * de * dt;
    }
  }
  // The feet: positions (the swing-foot cost) and, at k < N, velocities (no slip).
  for (int i = 0; i < nf_; ++i) {
    rbd::Matrix3 Rf;
    rbd::frame_placement(model_, c.data, foot_frame_[i], Rf, c.foot_pos[i]);
    if (!terminal) {
      const Eigen::Map<const VectorX> vn(x + idx_v(k + 1), nv_);
      c.slip[i] = rbd::frame_velocity(model_, c.data, foot_frame_[i], vn).head<3>();
    }
    if (!derivatives) continue;
    rbd::frame_jacobian(model_, c.data, foot_frame_[i], rbd::ReferenceFrame::kLocalWorldAligned,
                        c.J6);
    c.Jc[i] = c.J6.topRows<3>();
    c.foot_pos_qc[i].noalias() = c.Jc[i] * c.T;
    if (!terminal) {
      const Eigen::Map<const VectorX> vn(x + idx_v(k + 1), nv_);
      rbd::frame_velocity_derivatives(model_, c.data, foot_frame_[i], vn, c.dvdq, c.dvdv);
      c.slip_qc[i].noalias() = c.dvdq * c.T;
    }
  }
}

void OcpProblem::add_costs(const double* x, bool derivatives) {
  cost_ = 0;
  term_cost_.setZero();
  if (derivatives) {
    grad_.setZero();
    hess_diag_.setZero();
  }
  for (int k = 0; k <= N_; ++k) {
    StageCache& c = *cache_[k];
    if (derivatives) c.Hq.setZero();
    const StagePoint s{*this, k,      x,   ref_[k],    ref_[std::min(k, N_ - 1)],
                       c.q,   c.data, c.T, c.foot_pos, c.foot_pos_qc};
    const int iq = idx_q(k);
    for (std::size_t t = 0; t < costs_.size(); ++t) {
      Residual& res = residuals_[t][k];
      const int d = static_cast<int>(res.r.size());
      if (d == 0) continue;
      costs_[t]->residual(s, res, derivatives);
      const bool with_derivatives = derivatives && (only_term_ < 0 || only_term_ == int(t));
      for (int i = 0; i < d; ++i) {
        const double w = costs_[t]->weight(*this, k, i);
        if (w == 0) continue;
        const double r = res.r[i];
        term_cost_[t] += 0.5 * w * r * r;
        if (!with_derivatives) continue;
        if (res.selection) {
          grad_[res.index[i]] += w * r;
          hess_diag_[res.index[i]] += w;
        } else {
          const auto J = res.dq.row(i);
          grad_.segment(iq, nq_).noalias() += (w * r) * J.transpose();
          c.Hq.noalias() += w * J.transpose() * J;
        }
      }
    }
  }
  cost_ = term_cost_.sum();
}

void OcpProblem::fill_constraints(const double* x) {
  const double mu = config_.ocp.friction_mu;
  for (int k = 0; k < N_; ++k) {
    const StageCache& c = *cache_[k];
    const int off = constraint_offset(k);
    g_.segment(off, nv_) = c.dyn;
    g_.segment(off + nv_, nq_) = c.integ;
    for (int i = 0; i < nf_; ++i) {
      const Eigen::Map<const Vector3> l(x + idx_lambda(k) + 3 * i);
      const int of = off + nv_ + nq_ + 4 * i;
      g_[of + 0] = l.x() - mu * l.z();
      g_[of + 1] = -l.x() - mu * l.z();
      g_[of + 2] = l.y() - mu * l.z();
      g_[of + 3] = -l.y() - mu * l.z();
      g_.segment<3>(off + nv_ + nq_ + 4 * nf_ + 3 * i) =
          placeholder(k, i) ? Vector3(l - placeholder_force(k)) : c.slip[i];
      if (nh_ > 0) g_[clearance_row(k, i)] = cache_[k + 1]->foot_pos[i].z();
    }
  }
}

void OcpProblem::evaluate_stages(const double* x, bool derivatives) {
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int k = 0; k <= N_; ++k) evaluate_stage(k, x, derivatives);
}

void OcpProblem::evaluate(const double* x) {
  evaluate_stages(x, true);
  add_costs(x, true);
  fill_constraints(x);
  int n = 0;
  emit_jacobian([&](int, int, double v) { jac_[n++] = v; });
  n = 0;
  emit_hessian([&](int, int, double v) { hess_[n++] = v; });
}

void OcpProblem::evaluate_values(const double* x) {
  evaluate_stages(x, false);
  add_costs(x, false);
  fill_constraints(x);
}

void OcpProblem::interface_terms(const double* x, int k, Vector6& free_twist,
                                 rbd::Matrix6& mobility) const {
  const StageCache& c = *cache_[k];
  VectorX r0 = c.dyn;
  if (nw_ > 0) r0.head<6>() += dt_[k] * Eigen::Map<const Vector6>(x + idx_wrench(k));
  const Eigen::LLT<MatrixX> llt(c.data.M);
  const VectorX dv = llt.solve(r0);
  const Eigen::Map<const VectorX> vn(x + idx_v(k + 1), nv_);
  free_twist = vn.head<6>() - dv.head<6>();
  const MatrixX Minv_JT = llt.solve(MatrixX::Identity(nv_, 6));
  mobility = Minv_JT.topRows<6>();
}

double OcpProblem::max_dynamics_residual() const {
  double worst = 0;
  for (int k = 0; k < N_; ++k) {
    worst = std::max(worst, g_.segment(constraint_offset(k), nv_ + nq_).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace concord::solver

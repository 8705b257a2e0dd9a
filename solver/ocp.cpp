#include "solver/ocp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "common/rbd/lie.hpp"

namespace concord::solver {
namespace {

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
  layout_.N = static_cast<int>(dt_.size());
  layout_.nv = model_.nv;
  layout_.nq = model_.nq;
  layout_.nj = model_.num_joints();
  layout_.nf = static_cast<int>(sub_.feet.size());
  // The whole robot has no interface; every other subsystem gets its interface wrench as a
  // variable.
  layout_.nw = (sub_.joints.size() == 1 && sub_.joints[0] == "all") ? 0 : 6;
  // The path constraints' rows follow the transition rows in their listed order (below).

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
      if (foot_chain_v_[f][rbd::kBaseTangents + j]) joint_foot_[j] = f;
    }
  }

  if (!config.robot.end_effector_frame.empty() &&
      model_.has_frame(config.robot.end_effector_frame) &&
      model_.frames[model_.frame_id(config.robot.end_effector_frame)].body != 0) {
    ee_frame_ = model_.frame_id(config.robot.end_effector_frame);
  }
  constraints_ = make_constraint_terms(*this);
  int path_rows = 0;
  for (const auto& term : constraints_) {
    layout_.term_row.push_back(path_rows);
    path_rows += term->rows(*this);
  }
  layout_.rows_per_stage = layout_.num_transition_rows() + path_rows;
  friction_term_ = find_constraint("friction_cone");
  no_slip_term_ = find_constraint("no_slip");
  foot_height_term_ = find_constraint("foot_height");
  for (int k = 0; k <= N_; ++k) {
    data_.stages.push_back(std::make_unique<StageData>(model_, nf_));
    data_.stages.back()->input.setZero(k < N_ ? 2 * nq_ + 2 * nv_ + nj_ + 3 * nf_ + nw_ : nq_);
  }
  data_.hessian_diagonal.setZero(num_variables());
  TripletWriter counter = TripletWriter::counting();
  emit_jacobian(counter);
  nnz_jac_ = counter.count();
  int count = 0;
  emit_hessian([&](int, int, double) { ++count; });
  nnz_hess_ = count;
  data_.gradient.setZero(num_variables());
  data_.constraints.setZero(num_constraints());
  data_.jacobian.setZero(nnz_jac_);
  data_.hessian.setZero(nnz_hess_);

  q0_ = model_.neutral();
  q0_[2] = config.gait.base_height;
  q0_.tail(nj_) = posture_;
  v0_.setZero(nv_);
  ref_.assign(N_ + 1, StageReference{});
  const double weight =
      robot.total_mass() * -robot.gravity[2] / std::max<std::size_t>(1, config.robot.feet.size());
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
  data_.residuals.push_back(std::move(stages));
  costs_.push_back(std::move(term));
  data_.term_cost.setZero(static_cast<int>(costs_.size()));
  return *costs_.back();
}

double OcpProblem::stage_weight(int k) const {
  return k < N_ ? dt_[k] : config_.ocp.terminal_factor * dt_[N_ - 1];
}

OcpProblem::~OcpProblem() = default;

void OcpProblem::set_contact_encoding(ContactEncoding encoding) {
  if (encoding == encoding_) return;
  encoding_ = encoding;
  TripletWriter counter = TripletWriter::counting();
  emit_jacobian(counter);
  nnz_jac_ = counter.count();
  data_.jacobian.setZero(nnz_jac_);
  for (auto& c : data_.stages) c->input_valid = false;  // the dynamics' forces follow the encoding
}

int OcpProblem::find_constraint(const std::string& name) const {
  for (int t = 0; t < num_constraint_terms(); ++t) {
    if (constraints_[t]->name() == name) return t;
  }
  return -1;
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
  rbd::base_quaternion(q0_).normalize();
  v0_ = v;
}

void OcpProblem::state_from_robot(const double* q_robot, const double* v_robot, VectorX& q,
                                  VectorX& v) const {
  q.resize(nq_);
  v.resize(nv_);
  for (int i = 0; i < rbd::kBaseCoordinates; ++i) q[i] = q_robot[i];
  for (int i = 0; i < rbd::kBaseTangents; ++i) v[i] = v_robot[i];
  for (int j = 0; j < nj_; ++j) {
    q[rbd::kBaseCoordinates + j] = q_robot[rbd::kBaseCoordinates + joint_robot_index_[j]];
    v[rbd::kBaseTangents + j] = v_robot[rbd::kBaseTangents + joint_robot_index_[j]];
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
        const int j = chain[c] - rbd::kBaseTangents;
        const rbd::Body& b = model_.bodies[j + 1];
        q[rbd::kBaseCoordinates + j] =
            std::clamp(q[rbd::kBaseCoordinates + j] + step[c], b.lower, b.upper);
      }
    }
    for (const int c : chain)
      stance_posture_[c - rbd::kBaseTangents] = q[rbd::kBaseCoordinates + c - rbd::kBaseTangents];
  }
}

void OcpProblem::bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  std::fill(x_l, x_l + num_variables(), -kInfinity);
  std::fill(x_u, x_u + num_variables(), kInfinity);
  for (int i = 0; i < nv_; ++i) x_l[idx_v(0) + i] = x_u[idx_v(0) + i] = v0_[i];
  for (int i = 0; i < nq_; ++i) x_l[idx_q(0) + i] = x_u[idx_q(0) + i] = q0_[i];
  for (int k = 1; k <= N_; ++k) {
    for (int j = 0; j < nj_; ++j) {
      const rbd::Body& b = model_.bodies[j + 1];
      x_l[idx_joint_q(k, j)] = std::max(-kInfinity, b.lower);
      x_u[idx_joint_q(k, j)] = std::min(kInfinity, b.upper);
      x_l[idx_joint_v(k, j)] = std::max(-kInfinity, -b.velocity);
      x_u[idx_joint_v(k, j)] = std::min(kInfinity, b.velocity);
    }
  }
  const double mu = config_.ocp.friction_mu, fmax = config_.ocp.max_normal_force;
  for (int k = 0; k < N_; ++k) {
    for (int j = 0; j < nj_; ++j) {
      const double e = std::min(kInfinity, model_.bodies[j + 1].effort);
      x_l[idx_tau(k) + j] = -e;
      x_u[idx_tau(k) + j] = e;
    }
    const int off = constraint_offset(k);
    for (int r = 0; r < nv_ + nq_; ++r) g_l[off + r] = g_u[off + r] = 0.0;
    for (int i = 0; i < nf_; ++i) {
      // The constant-structure encoding: every foot keeps the stance bounds (and its rows keep
      // theirs, the constraint terms: a swing foot's no-slip rows hold its placeholder force).
      const bool stance =
          ref_[k].contact[foot_robot_index_[i]] || encoding_ == ContactEncoding::kConstantStructure;
      const int il = idx_lambda(k) + 3 * i;
      for (int d = 0; d < 3; ++d) {
        x_l[il + d] = stance ? (d == 2 ? 0.0 : -mu * fmax) : 0.0;
        x_u[il + d] = stance ? (d == 2 ? fmax : mu * fmax) : 0.0;
      }
    }
    for (int t = 0; t < num_constraint_terms(); ++t) {
      const int row = constraint_row(k, t);
      constraints_[t]->bounds(*this, k, g_l + row, g_u + row);
    }
  }
}

void OcpProblem::emit_jacobian(TripletWriter& w) const {
  for (int k = 0; k < N_; ++k) {
    const StageData& c = *data_.stages[k];
    const double dt = dt_[k];
    const int off = constraint_offset(k);
    const int iq = idx_q(k), iv = idx_v(k), ivn = idx_v(k + 1), iqn = idx_q(k + 1);
    // Dynamics: dt * rnea(q_k, v_k, (v_{k+1} - v_k)/dt, lambda_k) - dt S tau_k - dt J_F^T F_k.
    for (int r = 0; r < nv_; ++r) {
      for (int col = 0; col < nq_; ++col) {
        if (col < rbd::kBaseCoordinates ||
            related(r, col - rbd::kBaseCoordinates + rbd::kBaseTangents))
          w.add(off + r, iq + col, c.dyn_q(r, col));
      }
      for (int col = 0; col < nv_; ++col) {
        if (related(r, col)) w.add(off + r, iv + col, c.dyn_v(r, col));
      }
      for (int col = 0; col < nv_; ++col) {
        if (related(r, col)) w.add(off + r, ivn + col, c.data.M(r, col));
      }
      if (r >= rbd::kBaseTangents) w.add(off + r, idx_tau(k) + r - rbd::kBaseTangents, -dt);
      for (int i = 0; i < nf_; ++i) {
        if (!foot_chain_v_[i][r]) continue;
        const double acts = placeholder(k, i) ? 0.0 : 1.0;  // a placeholder is not a force
        for (int d = 0; d < 3; ++d) {
          w.add(off + r, idx_lambda(k) + 3 * i + d, -acts * dt * c.Jc[i](d, r));
        }
      }
      if (r < nw_) w.add(off + r, idx_wrench(k) + r, -dt);
    }
    // Integration: q_{k+1} - (q_k (+) v_{k+1} dt), in coordinates.
    const int oi = off + nv_;
    for (int r = 0; r < 3; ++r) {
      w.add(oi + r, iq + r, -1.0);
      for (int col = 0; col < 4; ++col) w.add(oi + r, iq + 3 + col, -c.dpos_dquat(r, col));
      w.add(oi + r, iqn + r, 1.0);
      for (int col = 0; col < 3; ++col) w.add(oi + r, ivn + col, -c.Rdt(r, col));
    }
    for (int r = 0; r < 4; ++r) {
      for (int col = 0; col < 4; ++col) w.add(oi + 3 + r, iq + 3 + col, -c.dquat_dquat(r, col));
      w.add(oi + 3 + r, iqn + 3 + r, 1.0);
      for (int col = 0; col < 3; ++col) w.add(oi + 3 + r, ivn + 3 + col, -c.dquat_dw(r, col));
    }
    for (int j = 0; j < nj_; ++j) {
      w.add(oi + rbd::kBaseCoordinates + j, idx_joint_q(k, j), -1.0);
      w.add(oi + rbd::kBaseCoordinates + j, idx_joint_q(k + 1, j), 1.0);
      w.add(oi + rbd::kBaseCoordinates + j, idx_joint_v(k + 1, j), -dt);
    }
    // The path constraints, each term's rows in the listed order.
    const ConstraintPoint s{*this, k, nullptr, c, *data_.stages[k + 1]};
    for (int t = 0; t < num_constraint_terms(); ++t) {
      constraints_[t]->jacobian(s, constraint_row(k, t), w);
    }
  }
}

template <typename Emit>
void OcpProblem::emit_hessian(Emit&& emit) const {
  // Lower triangle, one order for the structure and the values: per stage the v diagonal, the
  // dense q block (with its diagonal terms), then the u diagonal.
  for (int k = 0; k <= N_; ++k) {
    const StageData& c = *data_.stages[k];
    for (int i = 0; i < nv_; ++i)
      emit(idx_v(k) + i, idx_v(k) + i, data_.hessian_diagonal[idx_v(k) + i]);
    for (int i = 0; i < nq_; ++i) {
      for (int j = 0; j <= i; ++j) {
        emit(idx_q(k) + i, idx_q(k) + j,
             c.Hq(i, j) + (i == j ? data_.hessian_diagonal[idx_q(k) + i] : 0.0));
      }
    }
    if (k == N_) break;
    for (int i = 0; i < layout_.nu(); ++i)
      emit(idx_tau(k) + i, idx_tau(k) + i, data_.hessian_diagonal[idx_tau(k) + i]);
  }
}

void OcpProblem::jacobian_structure(int* rows, int* cols) const {
  TripletWriter w = TripletWriter::structure(rows, cols);
  emit_jacobian(w);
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
  StageData& c = *data_.stages[k];  // c.input is sized in the constructor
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
  StageData& c = *data_.stages[k];
  if (!stage_inputs_unchanged(k, x)) c.level = 0;
  const int level = derivatives ? 2 : 1;
  if (c.level >= level) return;
  c.level = level;
  const Eigen::Map<const VectorX> q(x + idx_q(k), nq_);
  c.q = q;
  rbd::base_quaternion(c.q).normalize();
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
    const Eigen::Vector4d cq = rbd::base_quaternion(q);
    const double norm = cq.norm();
    const Eigen::Vector4d r = cq / norm;
    c.R = Eigen::Quaterniond(r[0], r[1], r[2], r[3]).toRotationMatrix();
    Eigen::Vector4d e;
    Eigen::Matrix<double, 4, 3> de;
    quat_exp_with_derivative(vn.segment<3>(3) * dt, e, de);
    c.integ.head<3>() = qn.head<3>() - (q.head<3>() + c.R * vn.head<3>() * dt);
    rbd::base_quaternion(c.integ) = rbd::base_quaternion(qn) - quat_left(r) * e;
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
  data_.cost = 0;
  data_.term_cost.setZero();
  if (derivatives) {
    data_.gradient.setZero();
    data_.hessian_diagonal.setZero();
  }
  for (int k = 0; k <= N_; ++k) {
    StageData& c = *data_.stages[k];
    if (derivatives) c.Hq.setZero();
    const StagePoint s{*this, k,      x,   ref_[k],    ref_[std::min(k, N_ - 1)],
                       c.q,   c.data, c.T, c.foot_pos, c.foot_pos_qc};
    const int iq = idx_q(k);
    for (std::size_t t = 0; t < costs_.size(); ++t) {
      Residual& res = data_.residuals[t][k];
      const int d = static_cast<int>(res.r.size());
      if (d == 0) continue;
      costs_[t]->residual(s, res, derivatives);
      const bool with_derivatives = derivatives && (only_term_ < 0 || only_term_ == int(t));
      for (int i = 0; i < d; ++i) {
        const double w = costs_[t]->weight(*this, k, i);
        if (w == 0) continue;
        const double r = res.r[i];
        data_.term_cost[t] += 0.5 * w * r * r;
        if (!with_derivatives) continue;
        if (res.selection) {
          data_.gradient[res.index[i]] += w * r;
          data_.hessian_diagonal[res.index[i]] += w;
        } else {
          const auto J = res.dq.row(i);
          data_.gradient.segment(iq, nq_).noalias() += (w * r) * J.transpose();
          c.Hq.noalias() += w * J.transpose() * J;
        }
      }
    }
  }
  data_.cost = data_.term_cost.sum();
}

void OcpProblem::fill_constraints(const double* x) {
  for (int k = 0; k < N_; ++k) {
    const StageData& c = *data_.stages[k];
    const int off = constraint_offset(k);
    data_.constraints.segment(off, nv_) = c.dyn;
    data_.constraints.segment(off + nv_, nq_) = c.integ;
    const ConstraintPoint s{*this, k, x, c, *data_.stages[k + 1]};
    for (int t = 0; t < num_constraint_terms(); ++t) {
      constraints_[t]->values(s, data_.constraints.data() + constraint_row(k, t));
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
  TripletWriter values = TripletWriter::values(data_.jacobian.data());
  emit_jacobian(values);
  int n = 0;
  emit_hessian([&](int, int, double v) { data_.hessian[n++] = v; });
}

void OcpProblem::evaluate_values(const double* x) {
  evaluate_stages(x, false);
  add_costs(x, false);
  fill_constraints(x);
}

void OcpProblem::interface_terms(const double* x, int k, Vector6& free_twist,
                                 rbd::Matrix6& mobility) const {
  const StageData& c = *data_.stages[k];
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
    worst = std::max(
        worst, data_.constraints.segment(constraint_offset(k), nv_ + nq_).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace concord::solver

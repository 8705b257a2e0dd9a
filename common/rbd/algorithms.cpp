#include "common/rbd/algorithms.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace concord::rbd {

Data::Data(const Model& model)
    : R(model.bodies.size()),
      p(model.bodies.size()),
      S(Matrix6X::Zero(6, model.nv)),
      vel(model.bodies.size()),
      acc(model.bodies.size()),
      I(model.bodies.size()),
      f(model.bodies.size()),
      IC(model.bodies.size()),
      BC(model.bodies.size()),
      fC(model.bodies.size()),
      GC(model.bodies.size()),
      IS(Matrix6X::Zero(6, model.nv)),
      BS(Matrix6X::Zero(6, model.nv)),
      GS(Matrix3X::Zero(3, model.nv)),
      M(MatrixX::Zero(model.nv, model.nv)),
      tau(VectorX::Zero(model.nv)),
      dtau_dq(MatrixX::Zero(model.nv, model.nv)),
      dtau_dv(MatrixX::Zero(model.nv, model.nv)) {
  contact_point.reserve(16);
}

namespace {

void check_sizes(const Model& model, const VectorX& q) {
  if (q.size() != model.nq) {
    throw std::invalid_argument("configuration has size " + std::to_string(q.size()) + ", model '" +
                                model.name + "' needs nq = " + std::to_string(model.nq));
  }
}

/// Spatial velocity and acceleration of every body, their spatial inertias and net forces.
void forward_dynamics_pass(const Model& model, Data& data, const VectorX& v, const VectorX& a) {
  const Vector6 a_world = -model.gravity;  // gravity as an upward acceleration of the world
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const auto Si = data.S.middleCols(b.idx_v, b.nv);
    const Vector6 vj = Si * v.segment(b.idx_v, b.nv);
    if (i == 0) {
      data.vel[0] = vj;
      data.acc[0] = a_world + Si * a.segment(0, 6);
    } else {
      data.vel[i] = data.vel[b.parent] + vj;
      data.acc[i] = data.acc[b.parent] + Si * a.segment(b.idx_v, 1) + cross_motion(data.vel[i], vj);
    }
    const Matrix3& Rb = data.R[i];
    data.I[i] = spatial_inertia(b.mass, data.p[i] + Rb * b.com, Rb * b.inertia * Rb.transpose());
    data.f[i] = data.I[i] * data.acc[i] + cross_force(data.vel[i], data.I[i] * data.vel[i]);
  }
}

void apply_point_forces(const Model& model, Data& data, const std::vector<PointForce>& forces) {
  data.contact_point.clear();
  for (const PointForce& pf : forces) {
    const Frame& fr = model.frames.at(pf.frame);
    const Vector3 point = data.R[fr.body] * fr.p + data.p[fr.body];
    data.contact_point.push_back(point);
    data.f[fr.body].head<3>() -= pf.force;
    data.f[fr.body].tail<3>() -= point.cross(pf.force);
  }
}

void backward_force_pass(const Model& model, Data& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) data.fC[i] = data.f[i];
  for (std::size_t i = model.bodies.size() - 1; i > 0; --i) {
    data.fC[model.bodies[i].parent] += data.fC[i];
  }
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    data.tau.segment(b.idx_v, b.nv).noalias() =
        data.S.middleCols(b.idx_v, b.nv).transpose() * data.fC[i];
  }
}

void composite_inertias(const Model& model, Data& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) data.IC[i] = data.I[i];
  for (std::size_t i = model.bodies.size() - 1; i > 0; --i) {
    data.IC[model.bodies[i].parent] += data.IC[i];
  }
}

void fill_mass_matrix(const Model& model, Data& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    data.IS.middleCols(b.idx_v, b.nv).noalias() = data.IC[i] * data.S.middleCols(b.idx_v, b.nv);
  }
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& bi = model.bodies[i];
    const auto ISi = data.IS.middleCols(bi.idx_v, bi.nv);
    for (int j = static_cast<int>(i); j >= 0; j = model.bodies[j].parent) {
      const Body& bj = model.bodies[j];
      data.M.block(bj.idx_v, bi.idx_v, bj.nv, bi.nv).noalias() =
          data.S.middleCols(bj.idx_v, bj.nv).transpose() * ISi;
      if (j != static_cast<int>(i)) {
        data.M.block(bi.idx_v, bj.idx_v, bi.nv, bj.nv) =
            data.M.block(bj.idx_v, bi.idx_v, bj.nv, bi.nv).transpose();
      }
    }
  }
}

}  // namespace

void forward_kinematics(const Model& model, Data& data, const VectorX& q) {
  check_sizes(model, q);
  const double norm = q.segment<4>(3).norm();
  if (!(std::abs(norm - 1.0) <= 1e-6)) {
    std::ostringstream msg;
    msg << "base quaternion (w, x, y, z) = (" << q[3] << ", " << q[4] << ", " << q[5] << ", "
        << q[6] << ") is not unit (norm " << norm << ")";
    throw std::invalid_argument(msg.str());
  }
  data.R[0] = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  data.p[0] = q.head<3>();
  data.S.leftCols<6>() = adjoint(data.R[0], data.p[0]);
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const Matrix3 Rj = data.R[b.parent] * b.parent_R;
    data.R[i] = Rj * Eigen::AngleAxisd(q[b.idx_q], b.axis).toRotationMatrix();
    data.p[i] = data.p[b.parent] + data.R[b.parent] * b.parent_p;
    const Vector3 w = Rj * b.axis;
    data.S.col(b.idx_v).head<3>() = data.p[i].cross(w);
    data.S.col(b.idx_v).tail<3>() = w;
  }
}

void frame_placement(const Model& model, const Data& data, int frame, Matrix3& R, Vector3& p) {
  const Frame& fr = model.frames.at(frame);
  R = data.R[fr.body] * fr.R;
  p = data.R[fr.body] * fr.p + data.p[fr.body];
}

Vector3 frame_position_in_base(const Model& model, const Data& data, int frame) {
  Matrix3 R;
  Vector3 p;
  frame_placement(model, data, frame, R, p);
  return data.R[0].transpose() * (p - data.p[0]);
}

void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                    Matrix6X& J) {
  J.setZero(6, model.nv);
  Matrix3 Rf;
  Vector3 pf;
  frame_placement(model, data, frame, Rf, pf);
  for (int j = model.frames.at(frame).body; j >= 0; j = model.bodies[j].parent) {
    const Body& b = model.bodies[j];
    for (int c = b.idx_v; c < b.idx_v + b.nv; ++c) {
      const Vector6& s = data.S.col(c);
      J.col(c).head<3>() = s.head<3>() + s.tail<3>().cross(pf);
      J.col(c).tail<3>() = s.tail<3>();
    }
  }
  if (rf == ReferenceFrame::kLocal) {
    J.topRows<3>() = Rf.transpose() * J.topRows<3>();
    J.bottomRows<3>() = Rf.transpose() * J.bottomRows<3>();
  }
}

Vector6 frame_velocity(const Model& model, const Data& data, int frame, const VectorX& v) {
  Matrix3 Rf;
  Vector3 pf;
  frame_placement(model, data, frame, Rf, pf);
  Vector6 twist = Vector6::Zero();  // spatial velocity of the frame's body, about the world origin
  for (int j = model.frames.at(frame).body; j >= 0; j = model.bodies[j].parent) {
    const Body& b = model.bodies[j];
    twist += data.S.middleCols(b.idx_v, b.nv) * v.segment(b.idx_v, b.nv);
  }
  Vector6 out;
  out.head<3>() = twist.head<3>() + twist.tail<3>().cross(pf);
  out.tail<3>() = twist.tail<3>();
  return out;
}

void frame_velocity_derivatives(const Model& model, const Data& data, int frame, const VectorX& v,
                                Matrix3X& dvel_dq, Matrix3X& dvel_dv) {
  dvel_dq.setZero(3, model.nv);
  dvel_dv.setZero(3, model.nv);
  Matrix3 Rf;
  Vector3 pf;
  frame_placement(model, data, frame, Rf, pf);
  const int body = model.frames.at(frame).body;
  // Spatial velocities of the frame's body and of each ancestor, accumulated root to leaf.
  Vector6 vk = Vector6::Zero();
  for (int j = body; j >= 0; j = model.bodies[j].parent) {
    const Body& b = model.bodies[j];
    vk += data.S.middleCols(b.idx_v, b.nv) * v.segment(b.idx_v, b.nv);
  }
  for (int j = body; j >= 0; j = model.bodies[j].parent) {
    const Body& b = model.bodies[j];
    // Velocity of the parent of joint j: v_k minus the rates of joints j .. k.
    Vector6 v_parent = vk;
    for (int m = body; m != b.parent; m = model.bodies[m].parent) {
      const Body& bm = model.bodies[m];
      v_parent -= data.S.middleCols(bm.idx_v, bm.nv) * v.segment(bm.idx_v, bm.nv);
    }
    for (int c = b.idx_v; c < b.idx_v + b.nv; ++c) {
      const Vector6& s = data.S.col(c);
      const Vector3 u = s.head<3>() + s.tail<3>().cross(pf);  // displacement of the frame origin
      // Moving joint j turns v_k by s x (v_k - v_parent(j)).
      const Vector6 dvk = cross_motion(s, vk - v_parent);
      dvel_dq.col(c) = dvk.head<3>() + dvk.tail<3>().cross(pf) + vk.tail<3>().cross(u);
      dvel_dv.col(c) = u;
    }
  }
}

const MatrixX& crba(const Model& model, Data& data, const VectorX& q) {
  forward_kinematics(model, data, q);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const Matrix3& Rb = data.R[i];
    data.I[i] = spatial_inertia(b.mass, data.p[i] + Rb * b.com, Rb * b.inertia * Rb.transpose());
  }
  composite_inertias(model, data);
  fill_mass_matrix(model, data);
  return data.M;
}

const VectorX& rnea(const Model& model, Data& data, const VectorX& q, const VectorX& v,
                    const VectorX& a, const std::vector<PointForce>& forces) {
  forward_kinematics(model, data, q);
  forward_dynamics_pass(model, data, v, a);
  apply_point_forces(model, data, forces);
  backward_force_pass(model, data);
  return data.tau;
}

const VectorX& nonlinear_effects(const Model& model, Data& data, const VectorX& q,
                                 const VectorX& v) {
  return rnea(model, data, q, v, VectorX::Zero(model.nv));
}

void rnea_derivatives(const Model& model, Data& data, const VectorX& q, const VectorX& v,
                      const VectorX& a, const std::vector<PointForce>& forces) {
  rnea(model, data, q, v, a, forces);
  const std::size_t nb = model.bodies.size();
  // Per body: B = (v x* I - I v x + (I v) xbar*) / 2, and the composites of B, I and of the
  // contact-force term G (the turn of a world-fixed force as its point of application moves).
  for (std::size_t i = 0; i < nb; ++i) {
    const Vector6 h = data.I[i] * data.vel[i];
    data.BC[i] = 0.5 * (cross_force_matrix(data.vel[i]) * data.I[i] -
                        data.I[i] * cross_motion_matrix(data.vel[i]) + cross_force_bar_matrix(h));
    data.IC[i] = data.I[i];
    data.GC[i].setZero();
  }
  for (std::size_t c = 0; c < forces.size(); ++c) {
    const int b = model.frames.at(forces[c].frame).body;
    const Matrix3 lx = skew(forces[c].force);
    data.GC[b].topRows<3>() -= lx;
    data.GC[b].bottomRows<3>() -= skew(data.contact_point[c]) * lx;
  }
  for (std::size_t i = nb - 1; i > 0; --i) {
    const int par = model.bodies[i].parent;
    data.IC[par] += data.IC[i];
    data.BC[par] += data.BC[i];
    data.GC[par] += data.GC[i];
  }
  fill_mass_matrix(model, data);  // also fills IS = IC S
  for (std::size_t i = 0; i < nb; ++i) {
    const Body& b = model.bodies[i];
    const auto Si = data.S.middleCols(b.idx_v, b.nv);
    data.BS.middleCols(b.idx_v, b.nv).noalias() = data.BC[i].transpose() * Si;
    data.GS.middleCols(b.idx_v, b.nv).noalias() = data.GC[i].transpose() * Si;
  }

  const Vector6 a_world = -model.gravity;
  for (std::size_t j = 0; j < nb; ++j) {
    const Body& bj = model.bodies[j];
    const Vector6 v_par = j == 0 ? Vector6::Zero() : data.vel[bj.parent];
    const Vector6 a_par = j == 0 ? a_world : data.acc[bj.parent];
    for (int c = bj.idx_v; c < bj.idx_v + bj.nv; ++c) {
      const Vector6 s = data.S.col(c);
      const Vector6 psi_d = cross_motion(v_par, s);
      const Vector6 psi_dd = cross_motion(a_par, s) + cross_motion(v_par, psi_d);
      const Vector6 phi = cross_motion(v_par + data.vel[j], s);
      const Vector3 w = s.tail<3>();
      // Joints in the subtree of j (j included).
      for (int i = static_cast<int>(j); i < bj.subtree_end; ++i) {
        const Body& bi = model.bodies[i];
        for (int r = bi.idx_v; r < bi.idx_v + bi.nv; ++r) {
          data.dtau_dq(r, c) =
              data.IS.col(r).dot(psi_dd) + 2.0 * data.BS.col(r).dot(psi_d) + data.GS.col(r).dot(w);
          data.dtau_dv(r, c) = data.IS.col(r).dot(phi) + 2.0 * data.BS.col(r).dot(s);
        }
      }
      if (j == 0) continue;
      // Strict ancestors of j: only the subtree of j moves.
      const Vector6 Aq = cross_force(s, data.fC[j]) + data.GC[j] * w + data.IC[j] * psi_dd +
                         2.0 * data.BC[j] * psi_d;
      const Vector6 Av = data.IC[j] * phi + 2.0 * data.BC[j] * s;
      for (int i = bj.parent; i >= 0; i = model.bodies[i].parent) {
        const Body& bi = model.bodies[i];
        for (int r = bi.idx_v; r < bi.idx_v + bi.nv; ++r) {
          data.dtau_dq(r, c) = data.S.col(r).dot(Aq);
          data.dtau_dv(r, c) = data.S.col(r).dot(Av);
        }
      }
    }
  }
}

}  // namespace concord::rbd

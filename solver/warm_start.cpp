#include "solver/warm_start.hpp"

namespace concord::solver {

VectorX initial_guess(const OcpProblem& p, const std::vector<Vector6>& wrench) {
  const int N = p.num_stages(), nv = p.model().nv, nq = p.model().nq;
  VectorX x = VectorX::Zero(p.num_variables());
  for (int k = 0; k <= N; ++k) {
    x.segment(p.idx_v(k), nv) = k == 0 ? p.initial_v() : VectorX::Zero(nv);
    x.segment(p.idx_q(k), nq) = p.initial_q();
    if (k == N) break;
    for (int i = 0; i < p.num_feet(); ++i) {
      if (p.reference()[k].contact[p.robot_foot(i)])
        x[p.idx_lambda(k) + 3 * i + 2] = p.reference()[k].nominal_force;
    }
    if (p.has_interface() && !wrench.empty()) x.segment<6>(p.idx_wrench(k)) = wrench[k];
  }
  return x;
}

VectorX restrict_from(const OcpProblem& sub, const OcpProblem& whole, const VectorX& xc,
                      const std::vector<Vector6>& wrench) {
  VectorX x = VectorX::Zero(sub.num_variables());
  const auto& joints = sub.robot_joint_index();
  const int N = sub.num_stages();
  for (int k = 0; k <= N; ++k) {
    x.segment(sub.idx_v(k), rbd::kBaseTangents) = xc.segment(whole.idx_v(k), rbd::kBaseTangents);
    x.segment(sub.idx_q(k), rbd::kBaseCoordinates) =
        xc.segment(whole.idx_q(k), rbd::kBaseCoordinates);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const int own = static_cast<int>(j);
      x[sub.idx_joint_v(k, own)] = xc[whole.idx_joint_v(k, joints[j])];
      x[sub.idx_joint_q(k, own)] = xc[whole.idx_joint_q(k, joints[j])];
    }
    if (k == N) break;
    for (std::size_t j = 0; j < joints.size(); ++j)
      x[sub.idx_tau(k) + j] = xc[whole.idx_tau(k) + joints[j]];
    for (int f = 0; f < sub.num_feet(); ++f) {
      // A placeholder of whole's (ContactEncoding::kConstantStructure) is no force: zero, as in
      // the bounds encoding (sub's own placeholders are set by WarmStart::prepare).
      const int foot = sub.robot_foot(f);  // also whole's foot index: it has every foot
      x.segment<3>(sub.idx_lambda(k) + 3 * f) =
          whole.placeholder(k, foot) ? Vector3::Zero().eval()
                                     : Vector3(xc.segment<3>(whole.idx_lambda(k) + 3 * foot));
    }
    if (sub.has_interface() && !wrench.empty()) x.segment<6>(sub.idx_wrench(k)) = wrench[k];
  }
  return x;
}

WarmStart::WarmStart(const OcpProblem& p)
    : p_(p),
      lower_(p.num_variables()),
      upper_(p.num_variables()),
      g_lower_(p.num_constraints()),
      g_upper_(p.num_constraints()),
      was_stance_(static_cast<std::size_t>(p.num_stages() * p.num_feet()), 1) {}

void WarmStart::prepare(VectorX& x, VectorX& z_l, VectorX& z_u, VectorX& lambda) {
  const int nv = p_.model().nv, nq = p_.model().nq;
  x.segment(p_.idx_v(0), nv) = p_.initial_v();
  x.segment(p_.idx_q(0), nq) = p_.initial_q();
  for (int k = 0; k < p_.num_stages(); ++k) {
    const auto& ref = p_.reference()[k];
    for (int i = 0; i < p_.num_feet(); ++i) {
      const int il = p_.idx_lambda(k) + 3 * i;
      char& was_stance = was_stance_[static_cast<std::size_t>(k * p_.num_feet() + i)];
      const bool stance = ref.contact[p_.robot_foot(i)];
      if (p_.placeholder(k, i)) {
        x.segment<3>(il) = p_.placeholder_force(k);
        if (was_stance) {  // its rows' multipliers were those of the stance rows
          z_l.segment<3>(il).setZero();
          z_u.segment<3>(il).setZero();
          if (p_.friction_row(k, i) >= 0) lambda.segment<4>(p_.friction_row(k, i)).setZero();
          if (p_.no_slip_row(k, i) >= 0) lambda.segment<3>(p_.no_slip_row(k, i)).setZero();
        }
      }
      was_stance = stance;
      if (!stance || x[il + 2] >= 1.0) continue;
      // A foot that just became a stance foot: away from the pyramid's apex (docs/ocp.md).
      x.segment<3>(il) = Vector3(0, 0, ref.nominal_force);
      z_l.segment<3>(il).setZero();
      z_u.segment<3>(il).setZero();
      if (p_.friction_row(k, i) >= 0) lambda.segment<4>(p_.friction_row(k, i)).setZero();
    }
  }
  p_.bounds(lower_.data(), upper_.data(), g_lower_.data(), g_upper_.data());
  x = x.cwiseMax(lower_).cwiseMin(upper_);
}

}  // namespace concord::solver

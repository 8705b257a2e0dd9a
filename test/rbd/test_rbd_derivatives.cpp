// Every analytic derivative of the rigid-body library against central finite differences, for both
// robots, at random states (fixed seed). Tangent-space derivatives are differenced along q (+) h
// e_k.
#include <gtest/gtest.h>

#include <random>

#include "common/rbd/algorithms.hpp"
#include "common/rbd/lie.hpp"

namespace concord::rbd {
namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;  // relative to the largest entry of the reference
constexpr int kSamples = 100;

double relative_error(const MatrixX& analytic, const MatrixX& reference) {
  const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
  return (analytic - reference).cwiseAbs().maxCoeff() / scale;
}

struct Sampler {
  explicit Sampler(const Model& m) : model(m) {}
  VectorX q() {
    VectorX x = model.neutral();
    for (int i = 0; i < 3; ++i) x[i] = uniform(-1, 1);
    Eigen::Vector4d c(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    x.segment<4>(3) = c.normalized();
    for (std::size_t i = 1; i < model.bodies.size(); ++i) {
      const Body& b = model.bodies[i];
      x[b.idx_q] = uniform(std::max(b.lower, -3.0), std::min(b.upper, 3.0));
    }
    return x;
  }
  VectorX vec(int n, double s) {
    VectorX x(n);
    for (int i = 0; i < n; ++i) x[i] = uniform(-s, s);
    return x;
  }
  std::vector<PointForce> feet_forces() {
    std::vector<PointForce> f;
    for (const char* name : {"FL_foot", "FR_foot", "RL_foot", "RR_foot", "ee"}) {
      if (!model.has_frame(name)) continue;
      f.push_back(
          {model.frame_id(name), Vector3(uniform(-30, 30), uniform(-30, 30), uniform(0, 90))});
    }
    return f;
  }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  const Model& model;
  std::mt19937 rng{7};
};

class RbdDerivatives : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { model = build_model(std::string(CONCORD_MODELS_DIR) + "/" + GetParam()); }
  Model model;
};

TEST_P(RbdDerivatives, RneaAgainstFiniteDifferences) {
  Data data(model), fd(model);
  Sampler s(model);
  const int nv = model.nv;
  double worst_q = 0, worst_v = 0, worst_a = 0, worst_f = 0;
  for (int n = 0; n < kSamples; ++n) {
    const VectorX q = s.q(), v = s.vec(nv, 2.0), a = s.vec(nv, 5.0);
    const auto forces = s.feet_forces();
    rnea_derivatives(model, data, q, v, a, forces);
    MatrixX num_q(nv, nv), num_v(nv, nv), num_a(nv, nv);
    for (int k = 0; k < nv; ++k) {
      const VectorX e = VectorX::Unit(nv, k);
      const VectorX tp = rnea(model, fd, integrate(model, q, e, kStep), v, a, forces);
      const VectorX tm = rnea(model, fd, integrate(model, q, e, -kStep), v, a, forces);
      num_q.col(k) = (tp - tm) / (2 * kStep);
      // rnea returns a reference into fd: copy before the second call.
      const VectorX vp = rnea(model, fd, q, v + kStep * e, a, forces);
      num_v.col(k) = (vp - rnea(model, fd, q, v - kStep * e, a, forces)) / (2 * kStep);
      const VectorX ap = rnea(model, fd, q, v, a + kStep * e, forces);
      num_a.col(k) = (ap - rnea(model, fd, q, v, a - kStep * e, forces)) / (2 * kStep);
    }
    worst_q = std::max(worst_q, relative_error(data.dtau_dq, num_q));
    worst_v = std::max(worst_v, relative_error(data.dtau_dv, num_v));
    worst_a = std::max(worst_a, relative_error(data.M, num_a));
    // d tau / d f_c = -J_c^T (linear rows of the world-aligned frame Jacobian).
    forward_kinematics(model, data, q);
    Matrix6X J;
    for (std::size_t c = 0; c < forces.size(); ++c) {
      frame_jacobian(model, data, forces[c].frame, ReferenceFrame::kLocalWorldAligned, J);
      MatrixX num_f(nv, 3);
      for (int k = 0; k < 3; ++k) {
        auto fp = forces, fm = forces;
        fp[c].force[k] += kStep;
        fm[c].force[k] -= kStep;
        const VectorX tp = rnea(model, fd, q, v, a, fp);
        num_f.col(k) = (tp - rnea(model, fd, q, v, a, fm)) / (2 * kStep);
      }
      worst_f = std::max(worst_f, relative_error(-J.topRows<3>().transpose(), num_f));
    }
  }
  EXPECT_LT(worst_q, kTolerance);
  EXPECT_LT(worst_v, kTolerance);
  EXPECT_LT(worst_a, kTolerance);
  EXPECT_LT(worst_f, kTolerance);
  RecordProperty("worst_dq", std::to_string(worst_q));
}

TEST_P(RbdDerivatives, FramePositionAndVelocityAgainstFiniteDifferences) {
  Data data(model), fd(model);
  Sampler s(model);
  const int nv = model.nv;
  double worst_p = 0, worst_vq = 0, worst_vv = 0;
  for (int n = 0; n < kSamples; ++n) {
    const VectorX q = s.q(), v = s.vec(nv, 2.0);
    forward_kinematics(model, data, q);
    for (const auto& frame : model.frames) {
      const int id = model.frame_id(frame.name);
      Matrix6X J;
      Matrix3X dvdq, dvdv;
      frame_jacobian(model, data, id, ReferenceFrame::kLocalWorldAligned, J);
      frame_velocity_derivatives(model, data, id, v, dvdq, dvdv);
      MatrixX num_p(3, nv), num_vq(3, nv), num_vv(3, nv);
      for (int k = 0; k < nv; ++k) {
        const VectorX e = VectorX::Unit(nv, k);
        Matrix3 R;
        Vector3 pp, pm;
        forward_kinematics(model, fd, integrate(model, q, e, kStep));
        frame_placement(model, fd, id, R, pp);
        const Vector3 vp = frame_velocity(model, fd, id, v).head<3>();
        forward_kinematics(model, fd, integrate(model, q, e, -kStep));
        frame_placement(model, fd, id, R, pm);
        const Vector3 vm = frame_velocity(model, fd, id, v).head<3>();
        num_p.col(k) = (pp - pm) / (2 * kStep);
        num_vq.col(k) = (vp - vm) / (2 * kStep);
        num_vv.col(k) = (frame_velocity(model, data, id, v + kStep * e).head<3>() -
                         frame_velocity(model, data, id, v - kStep * e).head<3>()) /
                        (2 * kStep);
      }
      worst_p = std::max(worst_p, relative_error(J.topRows<3>(), num_p));
      worst_vq = std::max(worst_vq, relative_error(dvdq, num_vq));
      worst_vv = std::max(worst_vv, relative_error(dvdv, num_vv));
    }
  }
  EXPECT_LT(worst_p, kTolerance);
  EXPECT_LT(worst_vq, kTolerance);
  EXPECT_LT(worst_vv, kTolerance);
}

TEST_P(RbdDerivatives, IntegrateAgainstFiniteDifferences) {
  Sampler s(model);
  const int nv = model.nv;
  const double dt = 0.03;
  double worst_q = 0, worst_v = 0, worst_roundtrip = 0;
  for (int n = 0; n < kSamples; ++n) {
    const VectorX q = s.q(), v = s.vec(nv, 4.0);
    MatrixX dq, dv;
    integrate_derivatives(model, q, v, dt, dq, dv);
    const VectorX q1 = integrate(model, q, v, dt);
    MatrixX num_q(nv, nv), num_v(nv, nv);
    for (int k = 0; k < nv; ++k) {
      const VectorX e = VectorX::Unit(nv, k);
      num_q.col(k) =
          (difference(model, q1, integrate(model, integrate(model, q, e, kStep), v, dt)) -
           difference(model, q1, integrate(model, integrate(model, q, e, -kStep), v, dt))) /
          (2 * kStep);
      num_v.col(k) = (difference(model, q1, integrate(model, q, v + kStep * e, dt)) -
                      difference(model, q1, integrate(model, q, v - kStep * e, dt))) /
                     (2 * kStep);
    }
    worst_q = std::max(worst_q, relative_error(dq, num_q));
    worst_v = std::max(worst_v, relative_error(dv, num_v));
    worst_roundtrip =
        std::max(worst_roundtrip, (difference(model, q, q1) - v * dt).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_q, kTolerance);
  EXPECT_LT(worst_v, kTolerance);
  EXPECT_LT(worst_roundtrip, 1e-12);
}

TEST_P(RbdDerivatives, TangentChainRuleMatchesCoordinateDifferences) {
  // d(frame position)/d(q coordinates) = J_tangent * tangent_from_coordinates(q).
  Data data(model), fd(model);
  Sampler s(model);
  double worst = 0;
  for (int n = 0; n < 20; ++n) {
    const VectorX q = s.q();
    forward_kinematics(model, data, q);
    const MatrixX T = tangent_from_coordinates(model, q);
    for (const char* name : {"FL_foot", "RR_foot"}) {
      const int id = model.frame_id(name);
      Matrix6X J;
      frame_jacobian(model, data, id, ReferenceFrame::kLocalWorldAligned, J);
      MatrixX num(3, model.nq);
      for (int k = 0; k < model.nq; ++k) {
        VectorX qp = q, qm = q;
        qp[k] += kStep * 1e-1;
        qm[k] -= kStep * 1e-1;
        Matrix3 R;
        Vector3 pp, pm;
        forward_kinematics(model, fd, qp);
        frame_placement(model, fd, id, R, pp);
        forward_kinematics(model, fd, qm);
        frame_placement(model, fd, id, R, pm);
        num.col(k) = (pp - pm) / (2 * kStep * 1e-1);
      }
      worst = std::max(worst, relative_error(J.topRows<3>() * T, num));
    }
  }
  EXPECT_LT(worst, kTolerance);
}

INSTANTIATE_TEST_SUITE_P(Robots, RbdDerivatives,
                         ::testing::Values("aliengo.urdf", "aliengo_z1.urdf"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           const std::string file = param.param;
                           return file.substr(0, file.find('.'));
                         });

}  // namespace
}  // namespace concord::rbd

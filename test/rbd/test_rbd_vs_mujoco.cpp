// Dynamics of concord::rbd against MuJoCo on the same robots (models/*.urdf vs models/*_scene.xml):
// mass matrix, bias forces, frame positions, orientations and Jacobians at random states.
//
// Coordinates. Ours: q = [p, quaternion (w, x, y, z), joints], v = [base linear velocity (base
// frame), base angular velocity (base frame), joint rates]. MuJoCo's free joint: qpos has the same
// layout, qvel = [linear velocity of the body origin (world frame), angular velocity (body frame),
// joint rates]. So qvel_mj = T v with T = blockdiag(R, I3, I_n) (plus the joint permutation, found
// by name), and d/dt qvel_mj = T a + [R (w x v_lin); 0; 0]. Hence, for our a = dv/dt = 0:
//   M_ours = T^T M_mj T,   b_ours = T^T (qfrc_bias_mj + M_mj [R (w x v_lin); 0; 0]),
//   J_ours = J_mj T        (J_mj = [jacp; jacr], world axes, w.r.t. qvel_mj).

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/rbd/algorithms.hpp"
#include "common/rbd/model.hpp"

namespace concord::rbd {
namespace {

constexpr int kSamples = 120;
// The scenes write every inertia as `diaginertia` + `quat` (principal moments and axes of the
// URDF's matrix, exact in double; tools/generate_models.py), not `fullinertia`: MuJoCo 2.2.2's
// compiler diagonalizes a `fullinertia` with mju_eig3, which stops once the Jacobi rotation's
// cosine exceeds 1 - 1e-12 (a residual rotation up to ~1.4e-6 rad), so the compiled inertias were
// off by up to ~5e-7 of their size, which showed here as ~5e-9 in M and b. Now M and b agree to
// ~2e-15, like the kinematics; the tolerance keeps a wide margin for other MuJoCo builds.
constexpr double kRelTol = 1e-8;
constexpr double kPi = 3.14159265358979323846;

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

/// A MuJoCo object (body or site) standing for one of our frames.
struct MjFrame {
  std::string frame;  ///< our frame name
  mjtObj type;        ///< mjOBJ_BODY or mjOBJ_SITE
  std::string mj_name;
};

struct RobotCase {
  std::string label;
  std::string urdf;
  std::string scene;
  std::vector<MjFrame> frames;
};

std::ostream& operator<<(std::ostream& os, const RobotCase& c) { return os << c.label; }

std::vector<MjFrame> feet() {
  std::vector<MjFrame> f;
  for (const char* leg : {"FL", "FR", "RL", "RR"}) {
    f.push_back({std::string(leg) + "_foot", mjOBJ_BODY, std::string(leg) + "_foot"});
  }
  return f;
}

/// Largest relative difference max|ours - ref| / max|ref| over all samples, with the worst entry.
class ErrorTracker {
 public:
  explicit ErrorTracker(std::string quantity) : quantity_(std::move(quantity)) {}

  void update(int sample, const MatrixX& ours, const MatrixX& ref,
              const std::vector<std::string>& row_names = {},
              const std::vector<std::string>& col_names = {}) {
    if (ours.rows() != ref.rows() || ours.cols() != ref.cols()) {
      size_error_ = true;
      return;
    }
    const double scale = std::max(ref.cwiseAbs().maxCoeff(), 1e-300);
    Eigen::Index r = 0, c = 0;
    const double diff = (ours - ref).cwiseAbs().maxCoeff(&r, &c);
    const double rel = diff / scale;
    if (rel >= worst_rel_) {
      worst_rel_ = rel;
      std::ostringstream d;
      d << std::setprecision(17) << quantity_ << ": worst at sample " << sample << ", entry ("
        << (r < static_cast<Eigen::Index>(row_names.size()) ? row_names[r] : std::to_string(r))
        << ", "
        << (c < static_cast<Eigen::Index>(col_names.size()) ? col_names[c] : std::to_string(c))
        << "): ours " << ours(r, c) << ", mujoco " << ref(r, c) << ", |diff| " << diff
        << ", max|ref| " << scale << ", relative " << rel;
      detail_ = d.str();
    }
  }

  double worst() const { return worst_rel_; }
  const std::string& quantity() const { return quantity_; }

  ::testing::AssertionResult check(double tol) const {
    if (size_error_) return ::testing::AssertionFailure() << quantity_ << ": sizes differ";
    if (worst_rel_ <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << detail_ << " > tolerance " << tol;
  }

 private:
  std::string quantity_;
  double worst_rel_ = 0;
  bool size_error_ = false;
  std::string detail_;
};

class RbdVsMujoco : public ::testing::TestWithParam<RobotCase> {};

TEST_P(RbdVsMujoco, DynamicsAndKinematicsMatch) {
  const RobotCase& rc = GetParam();
  std::vector<std::string> frame_names;
  for (const auto& f : rc.frames) frame_names.push_back(f.frame);
  ModelOptions options;
  options.required_frames = frame_names;
  const Model model = build_model(rc.urdf, options);
  Data data(model);

  char error[1000] = "";
  const std::unique_ptr<mjModel, MjModelDeleter> m(
      mj_loadXML(rc.scene.c_str(), nullptr, error, sizeof(error)));
  ASSERT_NE(m, nullptr) << rc.scene << ": " << error;
  const std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m.get()));
  ASSERT_NE(d, nullptr);

  // Structure: sizes, the free joint first, joints matched by name (and in the same order).
  ASSERT_EQ(m->nq, model.nq);
  ASSERT_EQ(m->nv, model.nv);
  ASSERT_GE(m->njnt, 1);
  ASSERT_EQ(m->jnt_type[0], mjJNT_FREE);
  ASSERT_EQ(m->jnt_qposadr[0], 0);
  ASSERT_EQ(m->jnt_dofadr[0], 0);
  ASSERT_EQ(m->njnt, model.num_joints() + 1);
  const std::vector<std::string> joints = model.joint_names();
  std::vector<int> qadr(joints.size()), dadr(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, joints[i].c_str());
    ASSERT_GE(id, 0) << rc.scene << " has no joint '" << joints[i] << "'";
    ASSERT_EQ(m->jnt_type[id], mjJNT_HINGE) << joints[i];
    qadr[i] = m->jnt_qposadr[id];
    dadr[i] = m->jnt_dofadr[id];
    EXPECT_EQ(qadr[i], 7 + static_cast<int>(i)) << joints[i] << ": joint orders differ";
    EXPECT_EQ(dadr[i], 6 + static_cast<int>(i)) << joints[i] << ": joint orders differ";
    const Body& b = model.bodies[model.body_of_joint(joints[i])];
    ASSERT_TRUE(m->jnt_limited[id]) << joints[i];
    EXPECT_NEAR(m->jnt_range[2 * id], b.lower, 1e-12) << joints[i];
    EXPECT_NEAR(m->jnt_range[2 * id + 1], b.upper, 1e-12) << joints[i];
  }
  // No armature or damping in the scenes by design (they would make M_mj differ from ours).
  for (int k = 0; k < m->nv; ++k) {
    EXPECT_EQ(m->dof_armature[k], 0.0) << "dof " << k;
    EXPECT_EQ(m->dof_damping[k], 0.0) << "dof " << k;
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m->opt.gravity[k], model.gravity[k]);

  // Total mass.
  const double mj_mass = mj_getTotalmass(m.get());
  EXPECT_NEAR(model.total_mass(), mj_mass, 1e-12 * mj_mass);

  // Our frames and the MuJoCo objects they are compared with.
  std::vector<int> frame_ids, mj_ids;
  for (const auto& f : rc.frames) {
    frame_ids.push_back(model.frame_id(f.frame));
    const int id = mj_name2id(m.get(), f.type, f.mj_name.c_str());
    ASSERT_GE(id, 0) << rc.scene << " has no " << (f.type == mjOBJ_SITE ? "site" : "body") << " '"
                     << f.mj_name << "'";
    mj_ids.push_back(id);
  }

  std::vector<std::string> dof_names = {"base_vx", "base_vy", "base_vz",
                                        "base_wx", "base_wy", "base_wz"};
  dof_names.insert(dof_names.end(), joints.begin(), joints.end());
  const std::vector<std::string> twist_names = {"vx", "vy", "vz", "wx", "wy", "wz"};
  const std::vector<std::string> xyz = {"x", "y", "z"};

  ErrorTracker err_M("mass matrix"), err_b("bias forces");
  std::vector<ErrorTracker> err_pos, err_rot, err_jac;
  for (const auto& f : rc.frames) {
    err_pos.emplace_back(f.frame + " position");
    err_rot.emplace_back(f.frame + " orientation");
    err_jac.emplace_back(f.frame + " Jacobian");
  }

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int nv = model.nv;
  RowMajorMatrix M_mj(nv, nv), jacp(3, nv), jacr(3, nv);
  Matrix6X J_ours(6, nv);

  for (int sample = 0; sample < kSamples; ++sample) {
    // Random state in our coordinates.
    VectorX q(model.nq), v(nv);
    for (int k = 0; k < 3; ++k) q[k] = unit(rng);
    Eigen::Vector4d quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    q.segment<4>(3) = quat.normalized();
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const Body& b = model.bodies[model.body_of_joint(joints[i])];
      const double lo = std::max(b.lower, -kPi), hi = std::min(b.upper, kPi);
      q[7 + static_cast<int>(i)] = lo + (hi - lo) * 0.5 * (unit(rng) + 1.0);
    }
    for (int k = 0; k < nv; ++k) v[k] = rate(rng);

    // The same state in MuJoCo's coordinates.
    const Matrix3 R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).toRotationMatrix();
    for (int k = 0; k < 7; ++k) d->qpos[k] = q[k];
    const Vector3 v_world = R * v.head<3>();
    for (int k = 0; k < 3; ++k) {
      d->qvel[k] = v_world[k];
      d->qvel[3 + k] = v[3 + k];
    }
    for (std::size_t i = 0; i < joints.size(); ++i) {
      d->qpos[qadr[i]] = q[7 + static_cast<int>(i)];
      d->qvel[dadr[i]] = v[6 + static_cast<int>(i)];
    }
    mj_forward(m.get(), d.get());

    // T: qvel_mj = T v (free-joint rotation and the joint permutation).
    MatrixX T = MatrixX::Zero(nv, nv);
    T.topLeftCorner<3, 3>() = R;
    T.block<3, 3>(3, 3).setIdentity();
    for (std::size_t i = 0; i < joints.size(); ++i) T(dadr[i], 6 + static_cast<int>(i)) = 1.0;

    // Mass matrix.
    mj_fullM(m.get(), M_mj.data(), d->qM);
    const MatrixX M_ref = T.transpose() * MatrixX(M_mj) * T;
    const MatrixX M_ours = crba(model, data, q);
    err_M.update(sample, M_ours, M_ref, dof_names, dof_names);

    // Bias forces: MuJoCo's qfrc_bias is at qacc_mj = 0, ours at dv/dt = 0, which is
    // qacc_mj = [R (w x v_lin); 0; 0].
    VectorX qacc_shift = VectorX::Zero(nv);
    qacc_shift.head<3>() = R * v.segment<3>(3).cross(v.head<3>());
    const VectorX bias_mj = Eigen::Map<const VectorX>(d->qfrc_bias, nv);
    const VectorX b_ref = T.transpose() * (bias_mj + MatrixX(M_mj) * qacc_shift);
    const VectorX b_ours = nonlinear_effects(model, data, q, v);
    err_b.update(sample, b_ours, b_ref, dof_names);

    // Frames: position, orientation, world-aligned Jacobian.
    forward_kinematics(model, data, q);
    for (std::size_t f = 0; f < rc.frames.size(); ++f) {
      Matrix3 Rf;
      Vector3 pf;
      frame_placement(model, data, frame_ids[f], Rf, pf);
      const int id = mj_ids[f];
      const bool site = rc.frames[f].type == mjOBJ_SITE;
      const mjtNum* xpos = site ? d->site_xpos + 3 * id : d->xpos + 3 * id;
      const mjtNum* xmat = site ? d->site_xmat + 9 * id : d->xmat + 9 * id;
      const Vector3 p_ref = Eigen::Map<const Vector3>(xpos);
      const Matrix3 R_ref = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(xmat);
      err_pos[f].update(sample, pf, p_ref, xyz);
      err_rot[f].update(sample, Rf, R_ref, xyz, xyz);

      if (site) {
        mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), id);
      } else {
        mj_jacBody(m.get(), d.get(), jacp.data(), jacr.data(), id);
      }
      MatrixX J_mj(6, nv);
      J_mj.topRows(3) = jacp;
      J_mj.bottomRows(3) = jacr;
      frame_jacobian(model, data, frame_ids[f], ReferenceFrame::kLocalWorldAligned, J_ours);
      err_jac[f].update(sample, J_ours, J_mj * T, twist_names, dof_names);
    }
  }

  std::vector<const ErrorTracker*> all = {&err_M, &err_b};
  for (std::size_t f = 0; f < rc.frames.size(); ++f) {
    all.push_back(&err_pos[f]);
    all.push_back(&err_rot[f]);
    all.push_back(&err_jac[f]);
  }
  std::cout << "[ " << rc.label << " ] max relative error over " << kSamples << " samples:\n";
  for (const ErrorTracker* e : all) {
    std::cout << "    " << std::left << std::setw(24) << e->quantity() << std::scientific
              << std::setprecision(2) << e->worst() << std::defaultfloat << "\n";
    EXPECT_TRUE(e->check(kRelTol));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, RbdVsMujoco,
    ::testing::Values(RobotCase{"aliengo", CONCORD_MODELS_DIR "/aliengo.urdf",
                                CONCORD_MODELS_DIR "/aliengo_scene.xml", feet()},
                      RobotCase{"aliengo_z1", CONCORD_MODELS_DIR "/aliengo_z1.urdf",
                                CONCORD_MODELS_DIR "/aliengo_z1_scene.xml",
                                [] {
                                  std::vector<MjFrame> f = feet();
                                  f.push_back({"ee", mjOBJ_SITE, "ee"});
                                  return f;
                                }()}),
    [](const ::testing::TestParamInfo<RobotCase>& param_info) { return param_info.param.label; });

}  // namespace
}  // namespace concord::rbd

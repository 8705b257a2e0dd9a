#include "common/rbd/model.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

namespace concord::rbd {
namespace {

Matrix3 to_matrix(const urdf::Rotation& r) {
  double x, y, z, w;
  r.getQuaternion(x, y, z, w);
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}
Vector3 to_vector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

/// Mass properties accumulated about the body origin, in body axes.
struct MassAccumulator {
  double mass = 0;
  Vector3 first_moment = Vector3::Zero();
  Matrix3 inertia_origin = Matrix3::Zero();
  void add(double m, const Vector3& c, const Matrix3& Ic) {
    mass += m;
    first_moment += m * c;
    inertia_origin += Ic + m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  }
};

class Builder {
 public:
  Builder(const urdf::ModelInterface& urdf, const ModelOptions& options, Model& model)
      : urdf_(urdf), options_(options), model_(model) {
    keep_.insert(options.joints.begin(), options.joints.end());
  }

  void build() {
    Body base;
    base.name = urdf_.getRoot()->name;
    base.joint_name = "floating_base";
    base.nv = 6;
    model_.bodies.push_back(base);
    mass_.emplace_back();
    visit(*urdf_.getRoot(), 0, Matrix3::Identity(), Vector3::Zero());
    finish();
  }

 private:
  void visit(const urdf::Link& link, int body, const Matrix3& R, const Vector3& p) {
    model_.frames.push_back({link.name, body, R, p});
    if (link.inertial) {
      const auto& in = *link.inertial;
      const Matrix3 Ri = R * to_matrix(in.origin.rotation);
      Matrix3 Ic;
      Ic << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      mass_[body].add(in.mass, R * to_vector(in.origin.position) + p, Ri * Ic * Ri.transpose());
    }
    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::sort(joints.begin(), joints.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& joint : joints) {
      const auto child = urdf_.getLink(joint->child_link_name);
      const Matrix3 Rj = R * to_matrix(joint->parent_to_joint_origin_transform.rotation);
      const Vector3 pj = R * to_vector(joint->parent_to_joint_origin_transform.position) + p;
      if (joint->type == urdf::Joint::FIXED) {
        visit(*child, body, Rj, pj);
        continue;
      }
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
        throw std::runtime_error(model_.source + ": joint '" + joint->name +
                                 "' has a type concord does not support (only revolute, "
                                 "continuous and fixed)");
      }
      if (!keep_.empty() && !keep_.count(joint->name)) continue;  // drop this limb's subtree
      kept_.insert(joint->name);
      Body b;
      b.name = child->name;
      b.joint_name = joint->name;
      b.parent = body;
      b.parent_R = Rj;
      b.parent_p = pj;
      const Vector3 axis = to_vector(joint->axis);
      if (!(axis.norm() > 1e-9)) {
        throw std::runtime_error(model_.source + ": joint '" + joint->name + "' has a zero axis");
      }
      b.axis = axis.normalized();
      if (joint->type == urdf::Joint::REVOLUTE && joint->limits) {
        b.lower = joint->limits->lower;
        b.upper = joint->limits->upper;
      }
      if (joint->limits) {
        if (joint->limits->effort > 0) b.effort = joint->limits->effort;
        if (joint->limits->velocity > 0) b.velocity = joint->limits->velocity;
      }
      model_.bodies.push_back(b);
      mass_.emplace_back();
      const int index = static_cast<int>(model_.bodies.size()) - 1;
      visit(*child, index, Matrix3::Identity(), Vector3::Zero());
      model_.bodies[index].subtree_end = static_cast<int>(model_.bodies.size());
    }
  }

  void finish() {
    for (const auto& name : keep_) {
      if (!kept_.count(name)) {
        throw std::runtime_error(model_.source + ": joint '" + name +
                                 "' asked for in the subset is not a movable joint reachable "
                                 "through kept joints");
      }
    }
    model_.bodies[0].subtree_end = static_cast<int>(model_.bodies.size());
    int iq = 7, iv = 6;
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
      Body& b = model_.bodies[i];
      MassAccumulator m = mass_[i];
      if (i == 0) {
        m.mass *= options_.base_inertia_share;
        m.first_moment *= options_.base_inertia_share;
        m.inertia_origin *= options_.base_inertia_share;
        b.idx_q = 0;
        b.idx_v = 0;
      } else {
        b.idx_q = iq++;
        b.idx_v = iv++;
      }
      b.mass = m.mass;
      b.com = m.mass > 0 ? Vector3(m.first_moment / m.mass) : Vector3::Zero();
      b.inertia = m.inertia_origin -
                  m.mass * (b.com.squaredNorm() * Matrix3::Identity() - b.com * b.com.transpose());
    }
    model_.nq = iq;
    model_.nv = iv;
    for (const auto& f : options_.required_frames) {
      if (!model_.has_frame(f)) {
        throw std::runtime_error(model_.source + ": required frame '" + f +
                                 "' is not in the model");
      }
    }
  }

  const urdf::ModelInterface& urdf_;
  const ModelOptions& options_;
  Model& model_;
  std::set<std::string> keep_, kept_;
  std::vector<MassAccumulator> mass_;
};

}  // namespace

int Model::frame_id(const std::string& frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].name == frame_name) return static_cast<int>(i);
  }
  throw std::out_of_range("model '" + name + "' has no frame '" + frame_name + "'");
}

bool Model::has_frame(const std::string& frame_name) const {
  return std::any_of(frames.begin(), frames.end(),
                     [&](const Frame& f) { return f.name == frame_name; });
}

int Model::body_of_joint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].joint_name == joint_name) return static_cast<int>(i);
  }
  throw std::out_of_range("model '" + name + "' has no joint '" + joint_name + "'");
}

double Model::total_mass() const {
  double m = 0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

std::vector<std::string> Model::joint_names() const {
  std::vector<std::string> names;
  for (std::size_t i = 1; i < bodies.size(); ++i) names.push_back(bodies[i].joint_name);
  return names;
}

VectorX Model::neutral() const {
  VectorX q = VectorX::Zero(nq);
  q[3] = 1.0;  // w
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    q[bodies[i].idx_q] = std::clamp(0.0, bodies[i].lower, bodies[i].upper);
  }
  return q;
}

Model build_model(const std::string& urdf_path, const ModelOptions& options) {
  if (!std::filesystem::is_regular_file(urdf_path)) {
    throw std::runtime_error(urdf_path + ": URDF file not found");
  }
  if (!(options.base_inertia_share >= 0.0 && options.base_inertia_share <= 1.0)) {
    throw std::runtime_error(urdf_path + ": base_inertia_share must lie in [0, 1], got " +
                             std::to_string(options.base_inertia_share));
  }
  std::ifstream in(urdf_path);
  std::stringstream text;
  text << in.rdbuf();
  // urdfdom prints its own complaint on the console; ours names the file.
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(text.str());
  if (!urdf || !urdf->getRoot()) {
    throw std::runtime_error(urdf_path + ": malformed URDF (urdfdom could not parse it)");
  }
  Model model;
  model.name = urdf->getName();
  model.source = urdf_path;
  Builder(*urdf, options, model).build();
  return model;
}

}  // namespace concord::rbd

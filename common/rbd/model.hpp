#pragma once
// A floating-base rigid-body tree built from a URDF, immutable once built (Pinocchio's Model idea).
// Conventions (docs/conventions.md): q = [p (world, m), quaternion (w, x, y, z), joint angles];
// v = [base linear velocity (base frame), base angular velocity (base frame), joint rates].
// Bodies are ordered depth-first, children visited in the order of their joint names, so every
// subtree is a contiguous range of bodies; fixed joints are merged into their parent body and every
// merged link stays a named frame.

#include <limits>
#include <string>
#include <vector>

#include "common/rbd/configuration.hpp"
#include "common/rbd/spatial.hpp"

namespace concord::rbd {

/// One rigid body: the floating base (index 0) or the child of one revolute joint.
struct Body {
  std::string name;        ///< URDF link that starts the body
  std::string joint_name;  ///< joint connecting it to its parent ("floating_base" for the base)
  int parent = -1;         ///< parent body index, -1 for the base
  Matrix3 parent_R = Matrix3::Identity();  ///< joint frame orientation in the parent body frame
  Vector3 parent_p = Vector3::Zero();      ///< joint frame origin in the parent body frame (m)
  Vector3 axis = Vector3::UnitZ();         ///< unit rotation axis in the body (joint) frame
  double lower = -std::numeric_limits<double>::infinity();  ///< joint limits (rad)
  double upper = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();    ///< torque limit (N m)
  double velocity = std::numeric_limits<double>::infinity();  ///< rate limit (rad/s)
  double mass = 0;                                            ///< kg, merged fixed links included
  Vector3 com = Vector3::Zero();      ///< centre of mass in the body frame (m)
  Matrix3 inertia = Matrix3::Zero();  ///< rotational inertia about the com, body axes (kg m^2)
  int idx_q = 0;                      ///< first entry in q
  int idx_v = 0;                      ///< first entry in v (tangent space)
  int nv = 1;                         ///< 6 for the base, 1 for a revolute joint
  int subtree_end = 0;                ///< one past the last body of this body's subtree
};

/// A named frame rigidly attached to a body (every URDF link, merged or not).
struct Frame {
  std::string name;
  int body = 0;
  Matrix3 R = Matrix3::Identity();  ///< frame orientation in the body frame
  Vector3 p = Vector3::Zero();      ///< frame origin in the body frame (m)
};

/// Which part of a URDF to build: all of it, or the base plus a subset of the movable joints.
struct ModelOptions {
  /// Movable joints to keep, by name; empty keeps every joint. A kept joint's ancestors must be
  /// kept too; the subtree below a dropped joint is dropped with it (frames included).
  std::vector<std::string> joints;
  /// Share of the base body's mass and inertia given to this model (1 for the whole robot; the
  /// shares of all subsystems add up to 1, see docs/conventions.md).
  double base_inertia_share = 1.0;
  /// Frames that must exist (e.g. the feet); building fails naming any that is missing.
  std::vector<std::string> required_frames;
};

struct Model {
  std::string name;
  std::string source;  ///< file it was read from
  std::vector<Body> bodies;
  std::vector<Frame> frames;
  int nq = 7;
  int nv = 6;
  Vector6 gravity = (Vector6() << 0, 0, -9.81, 0, 0, 0).finished();  ///< spatial, world

  int num_joints() const { return nv - kBaseTangents; }
  /// Index of a frame by name; throws std::out_of_range naming it when absent.
  int frame_id(const std::string& frame_name) const;
  /// Index of the body whose joint has this name; throws when absent.
  int body_of_joint(const std::string& joint_name) const;
  bool has_frame(const std::string& frame_name) const;
  double total_mass() const;
  /// Names of the movable joints in q/v order (after the base).
  std::vector<std::string> joint_names() const;
  /// The q of the base at the origin, identity orientation, joints at zero (clamped into limits).
  VectorX neutral() const;
};

/// Builds the model of the URDF at `urdf_path`, its root link becoming the floating base.
/// Throws std::runtime_error naming the file on a missing or malformed file, an unsupported joint
/// type, a bad option or a missing required frame.
Model build_model(const std::string& urdf_path, const ModelOptions& options = {});

}  // namespace concord::rbd

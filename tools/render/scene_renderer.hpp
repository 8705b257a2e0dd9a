#pragma once
// MuJoCo 2.2's offscreen renderer (mjv_ scene, mjr_ context drawing into an offscreen buffer) on
// a hidden GLFW window's OpenGL context: the robot's MJCF scene posed at a logged robot state,
// drawn as an RGB image. Where there is no display, run under Xvfb (xvfb-run -a).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <concord/robot_state_t.hpp>

#include "tools/render/image.hpp"

namespace concord::render {

/// No OpenGL context can be made here (no display, GLFW missing or failing, no offscreen buffer).
class NoGlContext : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A camera looking at the robot's centre of mass (the trunk body's subtree), from azimuth and
/// elevation (degrees, MuJoCo's convention: azimuth 90 looks along +y, so that +x, the way the
/// robot walks, is to the right) at a distance (m).
struct View {
  double azimuth = 90;
  double elevation = -15;
  double distance = 1.5;
};

/// A polyline drawn into the scene (world frame, m): capsules of `width` m between neighbours.
struct Polyline {
  std::vector<Eigen::Vector3d> points;
  std::array<float, 4> rgba{0, 0, 1, 1};
  double width = 0.003;
};

class SceneRenderer {
 public:
  /// Loads the MJCF scene, finds its free joint and the joints (by name, in the controller's
  /// order of the robot state), and makes the GL context and an offscreen buffer of width x height
  /// pixels. Throws NoGlContext when OpenGL is not there (the reason: DISPLAY not set, glfwInit
  /// or the window failing, no offscreen buffer of that size), std::runtime_error naming the file
  /// or joint for a bad model. One renderer per process (it owns GLFW).
  SceneRenderer(const std::string& mjcf, const std::vector<std::string>& joints, int width,
                int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  int width() const;
  int height() const;

  /// Sets the scene's robot to the state's pose (base position, quaternion (w, x, y, z) and joint
  /// positions: MuJoCo's qpos, which has the controller's layout; velocities are not drawn) and
  /// computes its kinematics. Throws std::invalid_argument when the state's joint count is not
  /// the model's.
  void pose(const concord::robot_state_t& state);

  /// Draws the posed robot with the lines, `label` (if not empty) in the top left corner; where
  /// nothing was drawn (above the horizon), a light sky.
  Image render(const View& view, const std::vector<Polyline>& lines, const std::string& label);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace concord::render

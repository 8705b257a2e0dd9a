#pragma once
// An optional MuJoCo window (GLFW + MuJoCo 2.2's mjv_/mjr_ rendering) showing the plant. Built
// with GLFW when cmake finds it; otherwise open() always reports why there is no window.

#include <memory>
#include <string>

#include "simulator/mujoco_plant.hpp"

namespace concord::simulator {

class Viewer {
 public:
  /// Opens a window on the display, the camera tracking the trunk (drag with the left button to
  /// rotate, the right one to move, the wheel to zoom). Returns nullptr, with the reason in *why,
  /// when there is no display (DISPLAY not set, glfwInit or the window failing) or no GLFW. The
  /// plant must outlive the viewer. Call everything on the thread that opened it.
  static std::unique_ptr<Viewer> open(const MujocoPlant& plant, std::string* why);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Draws the plant's current state with `overlay` (lines of text) in a corner and handles the
  /// window's events. Returns false once the window was closed.
  bool render(const std::string& overlay);

  struct Impl;

 private:
  explicit Viewer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace concord::simulator

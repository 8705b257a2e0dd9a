#include "simulator/viewer.hpp"

#include <cstdlib>

#if CONCORD_SIMULATOR_HAVE_GLFW
#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>
#endif

namespace concord::simulator {

#if CONCORD_SIMULATOR_HAVE_GLFW

struct Viewer::Impl {
  const MujocoPlant* plant = nullptr;
  GLFWwindow* window = nullptr;
  mjvCamera camera;
  mjvOption option;
  mjvScene scene;
  mjrContext context;
  bool button_left = false, button_right = false, button_middle = false;
  double last_x = 0, last_y = 0;

  ~Impl() {
    if (window) {
      glfwMakeContextCurrent(window);
      mjv_freeScene(&scene);
      mjr_freeContext(&context);
      glfwDestroyWindow(window);
    }
    glfwTerminate();
  }

  static Impl* of(GLFWwindow* w) { return static_cast<Impl*>(glfwGetWindowUserPointer(w)); }

  static void on_button(GLFWwindow* w, int, int, int) {
    Impl* v = of(w);
    v->button_left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    v->button_right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    v->button_middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    glfwGetCursorPos(w, &v->last_x, &v->last_y);
  }

  static void on_move(GLFWwindow* w, double x, double y) {
    Impl* v = of(w);
    const double dx = x - v->last_x, dy = y - v->last_y;
    v->last_x = x;
    v->last_y = y;
    if (!v->button_left && !v->button_right && !v->button_middle) return;
    int width = 1, height = 1;
    glfwGetWindowSize(w, &width, &height);
    const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    int action = mjMOUSE_ZOOM;
    if (v->button_right) {
      action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
    } else if (v->button_left) {
      action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
    }
    mjv_moveCamera(v->plant->model(), action, dx / height, dy / height, &v->scene, &v->camera);
  }

  static void on_scroll(GLFWwindow* w, double, double yoffset) {
    Impl* v = of(w);
    mjv_moveCamera(v->plant->model(), mjMOUSE_ZOOM, 0, -0.05 * yoffset, &v->scene, &v->camera);
  }
};

std::unique_ptr<Viewer> Viewer::open(const MujocoPlant& plant, std::string* why) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    if (why) *why = "DISPLAY is not set";
    return nullptr;
  }
  glfwSetErrorCallback(nullptr);
  if (!glfwInit()) {
    if (why) *why = "glfwInit failed";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->plant = &plant;
  glfwWindowHint(GLFW_SAMPLES, 4);
  impl->window = glfwCreateWindow(1200, 900, "concord_simulator", nullptr, nullptr);
  if (!impl->window) {
    if (why) *why = "GLFW cannot open a window with an OpenGL context";
    return nullptr;  // ~Impl terminates GLFW
  }
  glfwMakeContextCurrent(impl->window);
  glfwSwapInterval(0);  // never block the simulation on the display's refresh
  glfwSetWindowUserPointer(impl->window, impl.get());
  glfwSetMouseButtonCallback(impl->window, &Impl::on_button);
  glfwSetCursorPosCallback(impl->window, &Impl::on_move);
  glfwSetScrollCallback(impl->window, &Impl::on_scroll);

  mjv_defaultCamera(&impl->camera);
  mjv_defaultOption(&impl->option);
  mjv_defaultScene(&impl->scene);
  mjr_defaultContext(&impl->context);
  mjv_makeScene(plant.model(), &impl->scene, 2000);
  mjr_makeContext(plant.model(), &impl->context, mjFONTSCALE_150);
  impl->camera.type = mjCAMERA_TRACKING;
  impl->camera.trackbodyid = plant.trunk_body();
  impl->camera.distance = 2.0;
  impl->camera.azimuth = 135;
  impl->camera.elevation = -20;
  return std::unique_ptr<Viewer>(new Viewer(std::move(impl)));
}

bool Viewer::render(const std::string& overlay) {
  Impl& v = *impl_;
  if (glfwWindowShouldClose(v.window)) return false;
  glfwMakeContextCurrent(v.window);
  mjrRect viewport = {0, 0, 0, 0};
  glfwGetFramebufferSize(v.window, &viewport.width, &viewport.height);
  // mjv_updateScene only reads the data here (no perturbation); its signature is not const.
  mjv_updateScene(v.plant->model(), const_cast<mjData*>(v.plant->data()), &v.option, nullptr,
                  &v.camera, mjCAT_ALL, &v.scene);
  mjr_render(viewport, &v.scene, &v.context);
  if (!overlay.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.c_str(), nullptr, &v.context);
  glfwSwapBuffers(v.window);
  glfwPollEvents();
  return !glfwWindowShouldClose(v.window);
}

#else  // built without GLFW

struct Viewer::Impl {};

std::unique_ptr<Viewer> Viewer::open(const MujocoPlant&, std::string* why) {
  if (why) *why = "built without GLFW";
  return nullptr;
}

bool Viewer::render(const std::string&) { return false; }

#endif

Viewer::Viewer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Viewer::~Viewer() = default;

}  // namespace concord::simulator

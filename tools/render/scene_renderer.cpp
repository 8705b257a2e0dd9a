#include "tools/render/scene_renderer.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#if CONCORD_RENDER_HAVE_GLFW
#include <GLFW/glfw3.h>
#endif

namespace concord::render {

namespace {

// MuJoCo's errors end the process (its default handler does too, with exit 1): while the GL
// context is made they mean OpenGL is unusable (exit 3, concord_render's "no GL context"), later
// a bug (exit 1). A C library cannot unwind a C++ exception, hence the exit.
int mujoco_error_exit = 1;
void on_mujoco_error(const char* message) {
  std::fprintf(stderr, "concord_render: MuJoCo: %s\n", message);
  std::exit(mujoco_error_exit);
}

}  // namespace

struct SceneRenderer::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int free_qpos = -1, trunk = -1;
  std::vector<int> qpos_adr;
  int width = 0, height = 0;
#if CONCORD_RENDER_HAVE_GLFW
  GLFWwindow* window = nullptr;
  bool glfw = false;
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  bool gl_made = false;
#endif
  std::vector<float> depth;
  std::vector<unsigned char> pixels;

  ~Impl() {
#if CONCORD_RENDER_HAVE_GLFW
    if (gl_made) {
      glfwMakeContextCurrent(window);
      mjv_freeScene(&scene);
      mjr_freeContext(&context);
    }
    if (window) glfwDestroyWindow(window);
    if (glfw) glfwTerminate();
#endif
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

SceneRenderer::SceneRenderer(const std::string& mjcf, const std::vector<std::string>& joints,
                             int width, int height)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::invalid_argument("image size " + std::to_string(width) + " x " +
                                std::to_string(height) + ": must be 16 .. 8192 pixels each way");
  r.width = width;
  r.height = height;
  if (!std::filesystem::is_regular_file(mjcf))
    throw std::runtime_error(mjcf + ": no such file (the config's robot.mjcf)");
  mju_user_error = &on_mujoco_error;
  char error[1000] = "";
  r.m = mj_loadXML(mjcf.c_str(), nullptr, error, sizeof(error));
  if (!r.m) {
    std::string why = error;
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw std::runtime_error(mjcf + ": MuJoCo could not load the scene: " + why);
  }
  r.d = mj_makeData(r.m);
  for (int j = 0; j < r.m->njnt; ++j) {
    if (r.m->jnt_type[j] == mjJNT_FREE) {
      r.free_qpos = r.m->jnt_qposadr[j];
      r.trunk = r.m->jnt_bodyid[j];
    }
  }
  if (r.trunk < 0) throw std::runtime_error(mjcf + ": no free joint (the floating base)");
  for (const std::string& name : joints) {
    const int j = mj_name2id(r.m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw std::runtime_error(mjcf + ": no joint '" + name + "'");
    r.qpos_adr.push_back(r.m->jnt_qposadr[j]);
  }
  mj_forward(r.m, r.d);

#if CONCORD_RENDER_HAVE_GLFW
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw NoGlContext(
        "DISPLAY is not set (tools/render.sh starts an Xvfb; or run under xvfb-run -a)");
  glfwSetErrorCallback(nullptr);
  if (!glfwInit()) throw NoGlContext("glfwInit failed (DISPLAY " + std::string(display) + ")");
  r.glfw = true;
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  r.window = glfwCreateWindow(64, 64, "concord_render", nullptr, nullptr);
  if (!r.window) throw NoGlContext("GLFW cannot make a window with an OpenGL context");
  glfwMakeContextCurrent(r.window);

  // The offscreen buffer's size is the model's (visual/global offwidth, offheight).
  r.m->vis.global.offwidth = width;
  r.m->vis.global.offheight = height;
  mjv_defaultOption(&r.option);
  mjv_defaultScene(&r.scene);
  mjr_defaultContext(&r.context);
  mujoco_error_exit = 3;
  mjv_makeScene(r.m, &r.scene, r.m->ngeom + 4000);  // room for the lines
  // The label's font: about 20 px high, 30 from 700 px on.
  mjr_makeContext(r.m, &r.context, height >= 700 ? mjFONTSCALE_200 : mjFONTSCALE_150);
  r.gl_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  mujoco_error_exit = 1;
  if (r.context.currentBuffer != mjFB_OFFSCREEN)
    throw NoGlContext("this OpenGL has no offscreen framebuffer");
  if (r.context.offWidth < width || r.context.offHeight < height)
    throw NoGlContext("the offscreen buffer is " + std::to_string(r.context.offWidth) + " x " +
                      std::to_string(r.context.offHeight) + ", not " + std::to_string(width) +
                      " x " + std::to_string(height));
#else
  throw NoGlContext("concord_render was built without GLFW (libglfw3-dev)");
#endif
}

SceneRenderer::~SceneRenderer() = default;

int SceneRenderer::width() const { return impl_->width; }
int SceneRenderer::height() const { return impl_->height; }

void SceneRenderer::pose(const concord::robot_state_t& s) {
  Impl& r = *impl_;
  if (s.num_joints != static_cast<int>(r.qpos_adr.size()) ||
      s.q.size() != static_cast<std::size_t>(s.num_joints))
    throw std::invalid_argument("a robot state with " + std::to_string(s.num_joints) +
                                " joints, the model has " + std::to_string(r.qpos_adr.size()));
  mjtNum* qpos = r.d->qpos;
  for (int i = 0; i < 3; ++i) qpos[r.free_qpos + i] = s.base_position[i];
  for (int i = 0; i < 4; ++i) qpos[r.free_qpos + 3 + i] = s.base_quaternion[i];
  for (std::size_t j = 0; j < r.qpos_adr.size(); ++j) qpos[r.qpos_adr[j]] = s.q[j];
  mju_zero(r.d->qvel, r.m->nv);
  mj_forward(r.m, r.d);
}

#if CONCORD_RENDER_HAVE_GLFW

Image SceneRenderer::render(const View& view, const std::vector<Polyline>& lines,
                            const std::string& label) {
  Impl& r = *impl_;
  glfwMakeContextCurrent(r.window);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = r.d->subtree_com[3 * r.trunk + i];
  camera.azimuth = view.azimuth;
  camera.elevation = view.elevation;
  camera.distance = view.distance;
  mjv_updateScene(r.m, r.d, &r.option, nullptr, &camera, mjCAT_ALL, &r.scene);
  for (const Polyline& line : lines) {
    for (std::size_t i = 1; i < line.points.size() && r.scene.ngeom < r.scene.maxgeom; ++i) {
      const Eigen::Vector3d& a = line.points[i - 1];
      const Eigen::Vector3d& b = line.points[i];
      if ((b - a).norm() < 1e-9) continue;
      mjvGeom* g = r.scene.geoms + r.scene.ngeom;
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, line.rgba.data());
      mjv_makeConnector(g, mjGEOM_CAPSULE, line.width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
      g->category = mjCAT_DECOR;
      ++r.scene.ngeom;
    }
  }
  const mjrRect viewport = {0, 0, r.width, r.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  mjr_render(viewport, &r.scene, &r.context);
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  r.depth.resize(n);
  r.pixels.resize(3 * n);
  mjr_readPixels(nullptr, r.depth.data(), viewport, &r.context);  // before the label's text
  if (!label.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label.c_str(), nullptr, &r.context);
  mjr_readPixels(r.pixels.data(), nullptr, viewport, &r.context);

  // OpenGL's rows go bottom to top; the image's top to bottom. Background (depth 1): a sky from
  // light blue at the top to white at the bottom, unless the label's text is there.
  Image image(r.width, r.height);
  for (int y = 0; y < r.height; ++y) {
    const int gl_row = r.height - 1 - y;
    const unsigned char* src = r.pixels.data() + static_cast<std::size_t>(3) * r.width * gl_row;
    const float* z = r.depth.data() + static_cast<std::size_t>(r.width) * gl_row;
    unsigned char* dst = image.row(y);
    const double f = static_cast<double>(y) / r.height;
    const unsigned char sky[3] = {static_cast<unsigned char>(200 + 50 * f),
                                  static_cast<unsigned char>(220 + 33 * f),
                                  static_cast<unsigned char>(245 + 10 * f)};
    for (int x = 0; x < r.width; ++x) {
      const unsigned char* p = src + 3 * x;
      const bool background = z[x] >= 1.0f && p[0] == 0 && p[1] == 0 && p[2] == 0;
      for (int c = 0; c < 3; ++c) dst[3 * x + c] = background ? sky[c] : p[c];
    }
  }
  return image;
}

#else

Image SceneRenderer::render(const View&, const std::vector<Polyline>&, const std::string&) {
  return Image();
}

#endif

}  // namespace concord::render

#include "simulator/simulator_process.hpp"

#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "common/config/config.hpp"
#include "common/rbd/model.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "simulator/mujoco_plant.hpp"
#include "simulator/simulator_core.hpp"
#include "simulator/simulator_node.hpp"
#include "simulator/viewer.hpp"

namespace concord::simulator {

namespace {

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "concord_simulator: %s\n", message.c_str());
  return code;
}

/// Runs the node on lcm until done; the progress line first, the behind-real-time count after.
int run_node(const CommandLine& cl, lcm::LCM& lcm, const std::string& url, MujocoPlant& plant,
             SimulatorCore& core, Viewer* viewer, const std::atomic<bool>* stop,
             std::function<void(const HealthEvent&)>& health) {
  SimulatorNode node(lcm, core, cl.run_id);
  health = [&node](const HealthEvent& e) { node.publish_health(e); };
  node.set_stop_flag(stop);
  if (viewer) {
    node.set_frame_callback([&] {
      char text[128];
      std::snprintf(text, sizeof(text), "t %.2f s  tick %lld  %s", core.sim_time(),
                    static_cast<long long>(core.tick()), to_string(core.mode()));
      return viewer->render(text);
    });
  }
  if (!cl.options.quiet) {
    std::printf("concord_simulator: %s, %d joints, %s clock at %g Hz (%d steps of %g s), LCM %s\n",
                cl.config.c_str(), plant.num_joints(), to_string(cl.options.clock), cl.options.rate,
                core.substeps(), core.timestep(), url.c_str());
  }
  const int code = node.run();
  health = nullptr;
  if (node.behind_count() > 1) {
    std::fprintf(stderr, "concord_simulator: fell behind real time %d times\n",
                 node.behind_count());
  }
  return code;
}

}  // namespace

int run_simulator(const CommandLine& cl, const std::atomic<bool>* stop) {
  std::function<void(const HealthEvent&)> health;  // set once the node exists
  std::unique_ptr<MujocoPlant> plant;
  std::unique_ptr<SimulatorCore> core;
  try {
    const config::Config cfg = config::load(cl.config);
    const std::vector<std::string> joints = rbd::build_model(cfg.robot.urdf).joint_names();
    plant = std::make_unique<MujocoPlant>(cfg.robot.mjcf, joints, cfg.robot.feet);
    Output output;
    output.info = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    output.event = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    output.health = [&health](const HealthEvent& e) {
      if (health) health(e);
    };
    SimulatorOptions options = cl.options;
    // The standing posture is the scene's keyframe "stand", where the plant starts.
    options.safe_stop =
        safe_stop_options(cfg.safe_stop, joints, plant->state().q.tail(plant->num_joints()));
    core = std::make_unique<SimulatorCore>(*plant, options, output);
  } catch (const std::exception& e) {
    return fail(e.what(), 2);
  }
  if (cl.check) return 0;

  const std::string url = cl.lcm_url.empty() ? lcmutil::lcm_url() : cl.lcm_url;
  lcm::LCM lcm(url);
  if (!lcm.good()) return fail("cannot open LCM on '" + url + "'", 2);

  std::unique_ptr<Viewer> viewer;
  if (cl.viewer) {
    std::string why;
    viewer = Viewer::open(*plant, &why);
    if (!viewer)
      std::fprintf(stderr, "concord_simulator: no display, running headless (%s)\n", why.c_str());
  }

  int code = 0;
  try {
    code = run_node(cl, lcm, url, *plant, *core, viewer.get(), stop, health);
  } catch (const std::exception& e) {
    code = fail(e.what(), 1);
  }
  std::printf("%s\n", core->summary_line().c_str());
  std::fflush(stdout);
  return code;
}

}  // namespace concord::simulator

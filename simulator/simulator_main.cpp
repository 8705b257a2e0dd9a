// concord_simulator: the MuJoCo plant as a process on LCM (thin main: the logic is in
// simulator_core, the LCM wiring and clocks in simulator_node). See --help.
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "common/config/config.hpp"
#include "common/rbd/model.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "simulator/command_line.hpp"
#include "simulator/mujoco_plant.hpp"
#include "simulator/simulator_core.hpp"
#include "simulator/simulator_node.hpp"
#include "simulator/viewer.hpp"

using namespace concord;

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int) { g_stop.store(true); }

void install_signal_handlers() {
  struct sigaction action = {};
  action.sa_handler = &on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait returns with EINTR
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "concord_simulator: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they are printed
  simulator::CommandLine cl;
  try {
    cl = simulator::parse_command_line(argc, argv);
  } catch (const std::exception& e) {
    return fail(std::string(e.what()) + " (--help for usage)", 2);
  }
  if (cl.help) {
    std::fputs(simulator::usage().c_str(), stdout);
    return 0;
  }
  install_signal_handlers();

  std::unique_ptr<simulator::MujocoPlant> plant;
  std::unique_ptr<simulator::SimulatorCore> core;
  try {
    const config::Config cfg = config::load(cl.config);
    const std::vector<std::string> joints = rbd::build_model(cfg.robot.urdf).joint_names();
    plant = std::make_unique<simulator::MujocoPlant>(cfg.robot.mjcf, joints, cfg.robot.feet);
    simulator::Output output;
    output.info = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    output.event = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    core = std::make_unique<simulator::SimulatorCore>(*plant, cl.options, output);
  } catch (const std::exception& e) {
    return fail(e.what(), 2);
  }

  const std::string url = cl.lcm_url.empty() ? lcmutil::lcm_url() : cl.lcm_url;
  lcm::LCM lcm(url);
  if (!lcm.good()) return fail("cannot open LCM on '" + url + "'", 2);

  std::unique_ptr<simulator::Viewer> viewer;
  if (cl.viewer) {
    std::string why;
    viewer = simulator::Viewer::open(*plant, &why);
    if (!viewer)
      std::fprintf(stderr, "concord_simulator: no display, running headless (%s)\n", why.c_str());
  }

  int code = 0;
  try {
    simulator::SimulatorNode node(lcm, *core);
    node.set_stop_flag(&g_stop);
    if (viewer) {
      node.set_frame_callback([&] {
        char text[128];
        std::snprintf(text, sizeof(text), "t %.2f s  tick %lld  %s", core->sim_time(),
                      static_cast<long long>(core->tick()), simulator::to_string(core->mode()));
        return viewer->render(text);
      });
    }
    if (!cl.options.quiet) {
      std::printf(
          "concord_simulator: %s, %d joints, %s clock at %g Hz (%d steps of %g s), LCM %s\n",
          cl.config.c_str(), plant->num_joints(), simulator::to_string(cl.options.clock),
          cl.options.rate, core->substeps(), core->timestep(), url.c_str());
    }
    code = node.run();
    if (node.behind_count() > 1) {
      std::fprintf(stderr, "concord_simulator: fell behind real time %d times\n",
                   node.behind_count());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_simulator: %s\n", e.what());
    code = 1;
  }
  std::printf("%s\n", core->summary_line().c_str());
  std::fflush(stdout);
  return code;
}

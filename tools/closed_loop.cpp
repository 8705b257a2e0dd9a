// concord_closed_loop: the centralized MPC on the MuJoCo plant in one process (a development
// harness for the OCP; the product is the multi-process system). Prints a trace and a summary.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/config/scenario.hpp"
#include "common/rbd/algorithms.hpp"
#include "tools/in_process_admm.hpp"

using namespace concord;

namespace {
void usage() {
  std::printf(
      "usage: concord_closed_loop [--config FILE] [--stand S] [--duration S] [--speed V] [--rate "
      "HZ]\n"
      "                           [--iterations N] [--threads T] [--linear-solver "
      "riccati|mumps-cached|mumps]\n"
      "                           [--quiet]\n"
      "       concord_closed_loop --scenario FILE [--duration S] [--trace-every N]\n"
      "                           [--start-from-centralized] [--quiet]\n"
      "Runs the centralized MPC on the MuJoCo plant in one process: stand for --stand seconds, "
      "then\n"
      "the config's gait at --speed m/s until --duration. Prints a trace per second and a "
      "summary;\n"
      "exits 1 if the robot falls. With --scenario, the scenario's coordinator and all its solvers "
      "run\n"
      "in this process through the LCM message types (ADMM for a distributed scenario);\n"
      "--start-from-centralized starts the subsystems from a centralized solve (diagnostic).\n"
      "--linear-solver: the KKT solver, for comparison (docs/ocp.md): riccati (default; the stage\n"
      "recursion, MUMPS where it does not apply), mumps-cached (MUMPS, analysis kept per pattern)\n"
      "or mumps (Ipopt's own MUMPS interface).\n");
}
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  std::string config_path = std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml";
  tools::LoopSettings loop;
  coordinator::MpcSettings settings;
  bool quiet = false;
  std::string scenario_path;
  bool from_centralized = false;
  int trace_every = 100;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "concord_closed_loop: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (a == "--config") {
      config_path = next();
    } else if (a == "--stand") {
      loop.stand = std::atof(next());
    } else if (a == "--duration") {
      loop.duration = std::atof(next());
    } else if (a == "--speed") {
      loop.speed = std::atof(next());
    } else if (a == "--rate") {
      loop.rate = std::atof(next());
    } else if (a == "--iterations") {
      settings.solver.max_iterations = std::atoi(next());
    } else if (a == "--threads") {
      settings.threads = std::atoi(next());
    } else if (a == "--linear-solver") {
      settings.solver.linear_solver = next();
    } else if (a == "--scenario") {
      scenario_path = next();
    } else if (a == "--start-from-centralized") {
      from_centralized = true;
    } else if (a == "--trace-every") {
      trace_every = std::max(1, std::atoi(next()));
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::fprintf(stderr, "concord_closed_loop: unknown argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  try {
    if (!scenario_path.empty()) {
      const config::Scenario sc = config::load_scenario(scenario_path);
      tools::InProcessAdmm controller(sc);
      controller.start_from_centralized(from_centralized);
      simulator::MujocoPlant plant(sc.config.robot.mjcf,
                                   controller.coordinator().robot().joint_names(),
                                   sc.config.robot.feet);
      // End-effector error in the trunk frame, when the robot has one (after the stand phase).
      const rbd::Model& robot = controller.coordinator().robot();
      rbd::Data data(robot);
      const std::string& ee_name = sc.config.robot.end_effector_frame;
      const int ee = !ee_name.empty() && robot.has_frame(ee_name) ? robot.frame_id(ee_name) : -1;
      const rbd::Vector3 ee_target(sc.config.robot.end_effector_target.data());
      std::vector<double> ee_error;
      std::vector<std::vector<double>> solve_times;  // per subsystem, per tick
      int tick = 0;
      const auto result = tools::run_in_process_admm(
          controller, plant, loop, [&](double t, const simulator::PlantState& s) {
            if (ee >= 0 && t >= sc.stand) {
              rbd::VectorX q = s.q;
              q.segment<4>(3).normalize();
              rbd::forward_kinematics(robot, data, q);
              ee_error.push_back((rbd::frame_position_in_base(robot, data, ee) - ee_target).norm());
            }
            const auto& tm = controller.timing();
            solve_times.resize(tm.num_subsystems);
            for (int i = 0; i < tm.num_subsystems; ++i) solve_times[i].push_back(tm.solve_time[i]);
            if (quiet || (tick++ % trace_every) != 0) return;
            const auto& st = controller.status();
            std::printf(
                "t %5.2f  x %6.3f  y %6.3f  z %5.3f  ADMM %d it, primal %.2e dual %.2e, tick %.2f "
                "ms (sum of solvers)\n",
                t, s.q[0], s.q[1], s.q[2], st.num_iterations,
                st.num_iterations ? st.primal_residual.back() : 0.0,
                st.num_iterations ? st.dual_residual.back() : 0.0,
                1e3 * controller.timing().tick_time);
          });
      std::printf(
          "summary: %s, %d ticks, mean forward speed %.3f m/s over the last %.1f s (command %.2f), "
          "mean height %.3f m, fallbacks %d\n",
          result.fell ? "FELL" : (result.non_finite ? "NaN" : "no fall"), result.ticks,
          result.mean_speed, loop.window, sc.speed, result.mean_height, result.fallbacks);
      for (int i = 0; i < controller.num_solvers(); ++i) {
        const auto& kkt = controller.solver(i).kkt_cache_stats();
        std::printf("solver [%s]: solve median %.2f ms per tick (one after the other here); %s\n",
                    controller.problem(i).subsystem().name.c_str(),
                    i < static_cast<int>(solve_times.size()) ? 1e3 * median(solve_times[i]) : 0.0,
                    solver::kkt_summary(kkt).c_str());
      }
      if (!ee_error.empty()) {
        std::sort(ee_error.begin(), ee_error.end());
        std::printf(
            "end effector: error median %.4f m, p90 %.4f m (trunk frame, after the stand)\n",
            ee_error[ee_error.size() / 2], ee_error[ee_error.size() * 9 / 10]);
      }
      if (result.fell) std::printf("fell at t = %.2f s\n", result.fall_time);
      return result.fell || result.non_finite ? 1 : 0;
    }
    const config::Config cfg = config::load(config_path);
    coordinator::MpcController mpc(cfg, settings);
    simulator::MujocoPlant plant(cfg.robot.mjcf, mpc.robot().joint_names(), cfg.robot.feet);
    int tick = 0;
    const int every = std::max(1, static_cast<int>(loop.rate));
    const auto result = tools::run_in_process_loop(
        mpc, plant, loop,
        [&](double t, const simulator::PlantState& s, const coordinator::TickInfo& info) {
          if (quiet || tick++ % every != 0) return;
          const Eigen::Quaterniond r(s.q[3], s.q[4], s.q[5], s.q[6]);
          std::printf(
              "t %5.2f  x %6.3f  y %6.3f  z %5.3f  vx %6.3f  solve %6.2f ms  %s  max dyn residual "
              "%.1e\n",
              t, s.q[0], s.q[1], s.q[2], (r.normalized() * s.v.head<3>()).x(),
              1e3 * info.solve.wall_time, info.solve.status_text.c_str(),
              info.solve.max_dynamics_residual);
        });
    std::printf(
        "summary: %s, %d ticks, mean forward speed %.3f m/s over the last %.1f s (command %.2f), "
        "mean height "
        "%.3f m (reference %.3f), solve median %.2f ms, fallbacks %d\n",
        result.fell ? "FELL" : (result.non_finite ? "NaN" : "no fall"), result.ticks,
        result.mean_speed, loop.window, loop.speed, result.mean_height, cfg.gait.base_height,
        1e3 * median(result.solve_times), result.fallbacks);
    const auto& kkt = mpc.solver().kkt_cache_stats();
    std::printf("%s\n", solver::kkt_summary(kkt).c_str());
    if (result.fell) std::printf("fell at t = %.2f s\n", result.fall_time);
    return result.fell || result.non_finite ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_closed_loop: %s\n", e.what());
    return 2;
  }
}

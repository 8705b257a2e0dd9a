// concord_closed_loop: a scenario's whole controller on the MuJoCo plant in one process (a
// development harness: the processes' rules over direct calls, in_process/), with a trace and a
// summary. Exits 1 when the robot falls.
#include <cstdio>

#include "common/cli/cli.hpp"
#include "common/paths/data_dir.hpp"
#include "solver/solver_cli.hpp"
#include "common/control/fall.hpp"
#include "common/rbd/algorithms.hpp"
#include "in_process/closed_loop.hpp"

using namespace concord;

int main(int argc, char** argv) {
  std::string scenario = "quadruped_trot_centralized";
  in_process::LoopSettings loop;
  solver::SolverOptions options;
  int trace_every = 100;
  bool trace_state = false;
  cli::Parser cl("concord_closed_loop", "[--scenario NAME|FILE] [options]",
                 "Runs the scenario's coordinator and all its solvers in this process (the solvers "
                 "one after\nanother) on the MuJoCo plant: a trace line every --trace-every ticks "
                 "and a summary.");
  cl.option("--scenario", scenario, "NAME|FILE",
            "config/scenarios/NAME.yaml or a file (default quadruped_trot_centralized)")
      .option("--duration", loop.duration, "S", "simulated seconds (default 10)")
      .option("--window", loop.window, "S", "final window of the averages (default 6)")
      .option("--trace-every", trace_every, "N", "ticks between trace lines, 0: none (default 100)")
      .flag("--trace-state", trace_state,
            "each trace line with the trunk's roll, pitch and yaw (deg), then each foot's\n"
            "x and height (m, its sphere's lowest point) and contact, then the joints (rad)\n"
            "and the joint torques the plant applied in its last step (N m)");
  solver::add_solver_options(cl, options, "every solver's");
  if (int code = 0; !cli::parse_or_exit(cl, argc, argv, code)) return code;
  try {
    const config::Scenario sc = config::load_scenario(paths::scenario_file(scenario));
    in_process::InProcessController controller(sc, options);
    simulator::MujocoPlant plant(
        sc.config.robot.mjcf, controller.coordinator().robot().joint_names(), sc.config.robot.feet);
    const rbd::Model& robot = controller.coordinator().robot();
    rbd::Data data(robot);
    auto print_state = [&](const control::RobotState& s) {
      double roll = 0, pitch = 0;
      control::roll_pitch(s.q[3], s.q[4], s.q[5], s.q[6], roll, pitch);
      const double yaw = 2 * std::atan2(s.q[6], s.q[3]);  // about z, for small roll and pitch
      std::printf("   roll %6.1f  pitch %6.1f  yaw %6.1f deg\n   feet", roll * 180 / M_PI,
                  pitch * 180 / M_PI, yaw * 180 / M_PI);
      Eigen::VectorXd q = s.q;
      q.segment<4>(3).normalize();
      rbd::forward_kinematics(robot, data, q);
      for (std::size_t f = 0; f < sc.config.robot.feet.size(); ++f) {
        rbd::Matrix3 R;
        rbd::Vector3 p;
        rbd::frame_placement(robot, data, robot.frame_id(sc.config.robot.feet[f]), R, p);
        std::printf("  %s x %6.3f z %6.3f %s", sc.config.robot.feet[f].c_str(), p.x(),
                    p.z() - sc.config.robot.foot_radius,
                    f < s.contact.size() && s.contact[f] ? "down" : "up");
      }
      std::printf("\n   joints");
      for (Eigen::Index j = 7; j < s.q.size(); ++j) std::printf(" %.3f", s.q[j]);
      std::printf("\n   torques");
      for (Eigen::Index j = 0; j < s.tau.size(); ++j) std::printf(" %.1f", s.tau[j]);
      std::printf("\n");
    };
    const auto result = in_process::run_closed_loop(
        controller, plant, loop, [&](const control::RobotState& s, const control::TickRecord& r) {
          if (trace_every <= 0 || r.tick % trace_every != 0) return;
          std::printf(
              "t %5.2f  x %6.3f  y %6.3f  z %5.3f  ADMM %d it, primal %.2e, tick %.2f ms "
              "(solvers one after another)\n",
              s.time, s.q[0], s.q[1], s.q[2], r.iterations,
              r.primal_residual.empty() ? 0.0 : r.primal_residual.back(), 1e3 * r.tick_time);
          if (trace_state) print_state(s);
        });
    std::printf(
        "summary: %s, %d ticks, mean forward speed %.3f m/s over the last %.1f s (command %.2f), "
        "mean height %.3f m, fallbacks %d\n",
        result.fell ? "FELL" : (result.non_finite ? "NaN" : "no fall"), result.ticks,
        result.mean_speed, loop.window, sc.speed, result.mean_height, result.fallbacks);
    for (int i = 0; i < controller.num_solvers(); ++i)
      std::printf("solver [%s]: %s; %s\n", sc.solvers[i].c_str(),
                  controller.solver(i).one_iteration_calls().summary().c_str(),
                  solver::kkt_summary(controller.solver(i).solver().kkt_cache_stats()).c_str());
    if (result.fell) std::printf("fell at t = %.2f s\n", result.fall_time);
    return result.fell || result.non_finite ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_closed_loop: %s\n", e.what());
    return 2;
  }
}

#include "in_process/closed_loop.hpp"

#include <cmath>

#include "common/control/fall.hpp"

namespace concord::in_process {

LoopResult run_closed_loop(InProcessController& controller, simulator::MujocoPlant& plant,
                           const LoopSettings& settings, const Trace& trace) {
  const config::Scenario& sc = controller.coordinator().scenario();
  const double height_ref = sc.config.gait.base_height;
  LoopResult result;
  const int substeps =
      std::max(1, static_cast<int>(std::lround(1.0 / (sc.mpc_rate * plant.timestep()))));
  const double t_window = std::max(sc.stand, settings.duration - settings.window);
  double x_start = 0, t_start = -1, height_sum = 0;
  int height_n = 0;
  std::int64_t tick = 0;
  std::size_t next_push = 0;
  while (plant.time() < settings.duration - 1e-9) {
    const control::RobotState s = plant.state();
    if (!s.q.allFinite() || !s.v.allFinite()) {
      result.non_finite = true;
      break;
    }
    if (control::fallen(s, sc.fall)) {  // the one rule: height, tilt, what touches the floor
      result.fell = true;
      result.fall_time = s.time;
      break;
    }
    const control::TickRecord& r = controller.tick(s, tick++);
    if (r.stop_reason >= control::StopReason::kSolverTimeout) ++result.fallbacks;
    const control::JointCommand& command = r.command;
    if (!command.tau_ff.allFinite() || !command.q_des.allFinite() || !command.v_des.allFinite()) {
      result.non_finite = true;
      break;
    }
    if (trace) trace(s, r);
    if (result.ticks > 0) result.solve_times.push_back(r.tick_time);
    ++result.ticks;
    plant.set_command(command);
    for (const config::Push& p : config::take_due_pushes(sc.pushes, s.time, next_push))
      plant.push(Eigen::Vector3d(p.force[0], p.force[1], p.force[2]), p.duration);
    if (s.time >= t_window) {
      if (t_start < 0) {
        t_start = s.time;
        x_start = s.q[0];
      }
      height_sum += s.q[2];
      ++height_n;
      result.max_height_error = std::max(result.max_height_error, std::abs(s.q[2] - height_ref));
    }
    plant.step(substeps);
  }
  const control::RobotState end = plant.state();
  if (t_start >= 0 && end.time > t_start)
    result.mean_speed = (end.q[0] - x_start) / (end.time - t_start);
  if (height_n) result.mean_height = height_sum / height_n;
  return result;
}

}  // namespace concord::in_process

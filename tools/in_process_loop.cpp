#include "tools/in_process_loop.hpp"

#include <cmath>

namespace concord::tools {

bool fallen(const Eigen::VectorXd& q) {
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double limit = 45.0 * M_PI / 180.0;
  return q[2] < 0.20 || std::abs(roll) > limit || std::abs(pitch) > limit;
}

LoopResult run_loop(simulator::MujocoPlant& plant, double rate, double stand, double height_ref,
                    const LoopSettings& settings, const ControllerStep& step) {
  LoopResult result;
  const int substeps = std::max(1, static_cast<int>(std::lround(1.0 / (rate * plant.timestep()))));
  const double t_window = std::max(stand, settings.duration - settings.window);
  double x_start = 0, t_start = -1, height_sum = 0;
  int height_n = 0;
  simulator::JointCommand command;
  while (plant.time() < settings.duration - 1e-9) {
    const simulator::PlantState s = plant.state();
    if (!s.q.allFinite() || !s.v.allFinite()) {
      result.non_finite = true;
      break;
    }
    if (fallen(s.q)) {
      result.fell = true;
      result.fall_time = s.time;
      break;
    }
    double tick_time = 0;
    result.fallbacks += step(s, command, tick_time) ? 0 : 1;
    if (!command.tau_ff.allFinite() || !command.q_des.allFinite() || !command.v_des.allFinite()) {
      result.non_finite = true;
      break;
    }
    if (result.ticks > 0) result.solve_times.push_back(tick_time);
    ++result.ticks;
    plant.set_command(command);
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
  const simulator::PlantState end = plant.state();
  if (t_start >= 0 && end.time > t_start)
    result.mean_speed = (end.q[0] - x_start) / (end.time - t_start);
  if (height_n) result.mean_height = height_sum / height_n;
  return result;
}

LoopResult run_in_process_loop(coordinator::MpcController& mpc, simulator::MujocoPlant& plant,
                               const LoopSettings& settings,
                               const std::function<void(double, const simulator::PlantState&,
                                                        const coordinator::TickInfo&)>& trace) {
  mpc.references().scheduler().start(settings.stand);
  return run_loop(
      plant, settings.rate, settings.stand, mpc.problem().config().gait.base_height, settings,
      [&](const simulator::PlantState& s, simulator::JointCommand& out, double& tick_time) {
        mpc.references().set_command({s.time >= settings.stand ? settings.speed : 0.0, 0, 0});
        coordinator::TickInfo info;
        const coordinator::Command c = mpc.tick(s.time, s.q, s.v, &info);
        tick_time = info.solve.wall_time;
        if (trace) trace(s.time, s, info);
        out = {c.tau_ff, c.q_des, c.v_des, c.kp, c.kd, false};
        return !info.fallback;
      });
}

}  // namespace concord::tools

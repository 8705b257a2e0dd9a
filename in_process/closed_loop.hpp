#pragma once
// The in-process closed loop (a harness for tests, benchmarks and development, not the product):
// the MuJoCo plant at its timestep, a scenario's controller at the scenario's rate, the command's
// PD law applied at every simulation step, the fall rule checked at every tick.

#include <functional>
#include <vector>

#include "in_process/in_process_controller.hpp"
#include "simulator/mujoco_plant.hpp"

namespace concord::in_process {

struct LoopSettings {
  double duration = 10.0;  ///< s in all (the scenario's stand included)
  double window = 6.0;     ///< s at the end over which speed and height are averaged
};

struct LoopResult {
  bool fell = false;
  double fall_time = 0;
  bool non_finite = false;  ///< a NaN or Inf in the state or the command
  int ticks = 0, fallbacks = 0;
  double mean_speed = 0;            ///< m/s, world x over the final window
  double mean_height = 0;           ///< m, over the final window
  double max_height_error = 0;      ///< m, |z - reference| over the final window
  std::vector<double> solve_times;  ///< s, tick time per tick after the first
};

/// Called once per tick with the plant's state and the tick's record.
using Trace = std::function<void(const control::RobotState&, const control::TickRecord&)>;

/// Runs the scenario's controller on the plant from its current state until settings.duration;
/// ticks are numbered from 0.
LoopResult run_closed_loop(InProcessController& controller, simulator::MujocoPlant& plant,
                           const LoopSettings& settings, const Trace& trace = {});

}  // namespace concord::in_process

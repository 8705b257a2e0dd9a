#pragma once
// The in-process closed loop (a harness for tests and development, not the product): MuJoCo at
// its timestep, the MPC at its rate, the command's PD law applied at every simulation step.

#include <functional>
#include <string>
#include <vector>

#include "coordinator/mpc_controller.hpp"
#include "simulator/mujoco_plant.hpp"

namespace concord::tools {

struct LoopSettings {
  double stand = 2.0;      ///< s standing before the gait starts
  double duration = 10.0;  ///< s in all
  double speed = 0.3;      ///< m/s forward command once the gait runs
  double rate = 100.0;     ///< Hz of the MPC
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
  std::vector<double> solve_times;  ///< s, per tick after the first
};

/// Fall as in docs/conventions.md: trunk below 0.20 m, or roll or pitch beyond 45 degrees.
bool fallen(const Eigen::VectorXd& q);

/// One controller tick: from the plant's state, the command to apply until the next tick. Returns
/// false when the controller fell back (its previous command kept); times the tick in `tick_time`.
using ControllerStep = std::function<bool(const simulator::PlantState& state,
                                          simulator::JointCommand& command, double& tick_time)>;

/// The loop shared by every in-process harness: fall and NaN checks, the command applied at every
/// simulation step, speed and height over the final window. rate: Hz of the controller.
LoopResult run_loop(simulator::MujocoPlant& plant, double rate, double stand, double height_ref,
                    const LoopSettings& settings, const ControllerStep& step);

/// Runs the loop; `trace` (if set) is called once per tick with the time, state and tick info.
LoopResult run_in_process_loop(coordinator::MpcController& mpc, simulator::MujocoPlant& plant,
                               const LoopSettings& settings,
                               const std::function<void(double, const simulator::PlantState&,
                                                        const coordinator::TickInfo&)>& trace = {});

}  // namespace concord::tools

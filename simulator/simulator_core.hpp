#pragma once
// The simulator process's logic, without LCM: ticks and sim time, the command in force (hold,
// command, damping or the safe stop), the real-time watchdog, resets and pushes, counters, falls,
// floor contacts, health events, progress and summary lines. simulator_node.hpp wires it to LCM;
// the clocks (lockstep, realtime) live there.

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/control/fall.hpp"
#include "common/control/health_event.hpp"
#include "simulator/mujoco_plant.hpp"

namespace concord::simulator {

enum class Clock {
  kLockstep,  ///< wait for the command of each tick: deterministic
  kRealtime,  ///< advance with the wall clock; a stale command times out into the safe stop
};

/// The safe stop (docs/faults.md#the-safe-stop): from whatever the robot does, PD to the
/// standing posture (all feet down) for stand_time, then a smooth lowering to the rest posture over
/// lower_time, held from then on: the trunk ends on its belly with the legs folded under it.
struct SafeStopOptions {
  Eigen::VectorXd stand;  ///< rad per joint; empty: the scene's keyframe "stand"
  Eigen::VectorXd rest;   ///< rad per joint; empty: the standing posture (nothing folds)
  double stand_time = 0.3, lower_time = 1.5;  ///< s
  double kp = 100, kd = 5;                    ///< N m/rad, N m s/rad
};

/// The config's safe stop (section safe_stop) for a plant with these joints (its order) standing
/// in `stand` (rad per joint): joints the config does not list rest at their standing angle.
SafeStopOptions safe_stop_options(const config::SafeStopConfig& config,
                                  const std::vector<std::string>& joints,
                                  const Eigen::VectorXd& stand);

/// "lockstep" or "realtime".
const char* to_string(Clock clock);

struct SimulatorOptions {
  Clock clock = Clock::kLockstep;
  double rate = 100;    ///< Hz, control rate: states published, commands expected
  double duration = 0;  ///< s simulated; 0 runs until stopped
  /// Realtime: simulated seconds per wall-clock second (1: real time; 0.5: half speed, so that a
  /// slower machine keeps the control period; every realtime wait scales with it).
  double real_time_factor = 1;
  /// s of the realtime clock (wall clock times real_time_factor): command staleness before the
  /// safe stop
  double deadline = 0.1;
  /// Gains of the keyframe posture hold before the first command and after a reset (N m/rad,
  /// N m s/rad). The plant's own default (kp 20, kd 3) lets the trunk sink to 0.20 m in 0.5 s.
  double hold_kp = 200, hold_kd = 5;
  double republish_period = 0.05;  ///< s wall clock, lockstep: re-send the state while waiting
  double command_timeout = 60;     ///< s wall clock, lockstep: safe stop, then exit 3
  SafeStopOptions safe_stop;
  double progress_period = 1.0;  ///< s simulated between progress lines
  bool quiet = false;            ///< no progress lines (events and the summary still printed)
  control::FallRule fall;        ///< what counts as a fall (the scenario's `fall`)
  /// The controller's margin (tools/margin_table.sh): the plant unlike the controller's model,
  /// each command applied latency_ticks control periods late, and the start moved by seeded
  /// random offsets (perturbation_seed 0: none; joints +-0.03 rad, trunk height +-5 mm, roll and
  /// pitch +-1 degree).
  PlantMismatch mismatch;
  int latency_ticks = 0;
  unsigned perturbation_seed = 0;
};

/// What the plant applies (robot_state_t.mode).
using Mode = control::PlantMode;

/// "hold", "command", "damping" or "safe stop".
const char* to_string(Mode mode);

/// Why a received message was dropped.
enum class Drop {
  kInvalid,     ///< undecodable, wrong size, NaN, bad mode
  kStale,       ///< seq not newer than the last accepted one (duplicate or out of order)
  kMismatched,  ///< lockstep: a command for another tick than the one awaited
  kIgnored,     ///< a command after the safe stop began (only a reset ends it)
  kForeign,     ///< of another run (its run_id is not the simulator's --run-id)
};

struct Statistics {
  std::int64_t ticks = 0;        ///< control periods simulated
  std::uint64_t applied = 0;     ///< commands applied
  std::uint64_t invalid = 0;     ///< joint commands dropped as invalid
  std::uint64_t stale = 0;       ///< ... as stale or duplicate
  std::uint64_t mismatched = 0;  ///< ... as for another tick (lockstep)
  std::uint64_t ignored = 0;     ///< ... as arriving during the safe stop
  std::uint64_t foreign = 0;     ///< ... as of another run (a replayed log, another launch)
  std::uint64_t controls = 0;    ///< sim_control_t messages applied (resets and pushes)
  std::uint64_t controls_dropped = 0;
  std::uint64_t resets = 0, pushes = 0;
  std::uint64_t watchdog_trips = 0;  ///< times the realtime watchdog started the safe stop
  double damping_time = 0;           ///< s simulated with the damping law applied
  int safe_stops = 0;                ///< safe stops begun
  double safe_stop_time = -1;        ///< s simulated at the last one's start (-1: none)
  int falls = 0;                     ///< times the robot went from standing to fallen
  std::uint64_t dropped() const { return invalid + stale + mismatched + ignored + foreign; }
};

/// A fault or recovery for the health channel.
using control::HealthEvent;

/// Where the lines go: `info` for progress and the summary (stdout in the process), `event` for
/// "concord_simulator: ..." notices (stderr), `health` for the health channel. Any may be empty
/// (discarded).
struct Output {
  std::function<void(const std::string&)> info, event;
  std::function<void(const HealthEvent&)> health;
};

/// Fall as in docs/conventions.md: the one rule, concord::control::fallen
/// (common/control/fall.hpp).
using control::fallen;

class SimulatorCore {
 public:
  /// Takes the plant by reference (it must outlive the core), sets its hold gains and resets it
  /// to the keyframe "stand". Throws std::invalid_argument when the options are out of range or the
  /// control period is not a whole number of the scene's timesteps.
  SimulatorCore(MujocoPlant& plant, const SimulatorOptions& options, Output output = {});

  const SimulatorOptions& options() const { return options_; }
  const MujocoPlant& plant() const { return plant_; }
  int num_joints() const { return plant_.num_joints(); }
  /// Timesteps per control period (10 at 100 Hz with a 1 ms timestep).
  int substeps() const { return substeps_; }
  /// s, the scene's timestep.
  double timestep() const { return plant_.timestep(); }
  /// The tick of the current state: control periods simulated so far (continues over resets).
  std::int64_t tick() const { return stats_.ticks; }
  /// s simulated: timesteps taken times the timestep (continues over resets; MuJoCo's own time
  /// restarts at 0 on a reset).
  double sim_time() const { return static_cast<double>(steps_) * plant_.timestep(); }
  /// Whether --duration is reached (never when it is 0).
  bool finished() const;
  /// The plant's state with time = sim_time().
  PlantState state() const;
  Mode mode() const { return mode_; }
  /// Whether the safe stop is on (until a reset).
  bool in_safe_stop() const { return mode_ == Mode::kSafeStop; }
  /// Whether the safe stop has lowered the robot and now holds it at rest.
  bool at_rest() const;
  const Statistics& statistics() const { return stats_; }

  /// Applies a valid command from now on (throws std::invalid_argument on a wrong size or NaN, as
  /// MujocoPlant::set_command; the node validates first). wall_time: s, any steady origin, for the
  /// watchdog. A MODE_SAFE_STOP command starts the safe stop; during the safe stop every command is
  /// dropped (counted as ignored): only a reset ends it.
  /// tick: the command's (for robot_state_t.command_age; -1 unknown).
  void apply(const JointCommand& command, double wall_time, std::int64_t tick = -1);
  /// Starts the safe stop (nothing when it is on already): an event line and a health event.
  void safe_stop(const std::string& why);
  /// Counts a dropped joint command; the first drop of each kind prints an event line with `why`.
  void drop(Drop reason, const std::string& why);
  /// Counts a dropped sim_control_t; the first one prints an event line with `why`.
  void drop_control(const std::string& why);

  /// Realtime watchdog, called with the wall time (s): once a command was applied, no command for
  /// longer than options().deadline starts the safe stop. Before the first command (and after a
  /// reset) the plant holds the keyframe posture.
  void check_deadline(double wall_time);

  /// Back to a keyframe ("stand" if empty) holding its posture; tick and sim time continue; the
  /// watchdog waits for a first command again. Throws std::runtime_error on an unknown keyframe
  /// (nothing changed).
  void reset(const std::string& keyframe);
  /// A force (N, world frame) on the trunk's centre of mass for `duration` s from now.
  void push(const Eigen::Vector3d& force, double duration);

  /// One timestep. Returns true when it completes a control period (tick() then is one more);
  /// checks for a fall there and prints the progress line every progress_period.
  bool step();
  /// One control period (substeps() timesteps).
  void advance_tick();

  /// Prints "concord_simulator: <line>" on the event output.
  void event(const std::string& line) const;
  /// Prints line on the info output.
  void info(const std::string& line) const;

  /// "t 1.000 s  base 0.001 -0.000 0.376  tick 100  mode command"
  std::string progress_line() const;
  /// "summary: ticks 50, simulated 0.500 s, commands applied 50, dropped 2 (invalid 2, stale 0,
  /// mismatched 0, ignored 0, foreign 0), damping 0.000 s, safe stops 0, falls 0, ..."
  std::string summary_line() const;

 private:
  void end_of_tick();
  void health(control::HealthKind kind, const std::string& subject,
              const std::string& detail) const;
  /// The safe stop's command at `elapsed` s after its start.
  void set_safe_stop_command(double elapsed);

  MujocoPlant& plant_;
  SimulatorOptions options_;
  Output output_;
  int substeps_ = 10;
  std::int64_t steps_ = 0;
  Statistics stats_;
  Mode mode_ = Mode::kHold;
  bool have_command_ = false;  ///< a command applied since the start or the last reset
  double last_command_wall_ = 0;
  bool is_fallen_ = false;
  std::vector<std::string> floor_contacts_;  ///< as in the last state: health on each change
  Eigen::VectorXd safe_from_, safe_stand_, safe_rest_;  ///< joints at its start, stand, rest
  JointCommand safe_command_;
  std::deque<JointCommand> delayed_;  ///< commands not applied yet (latency_ticks)
  double safe_start_ = 0;             ///< s simulated
  std::int64_t command_tick_ = -1;    ///< the tick of the command in force (-1: none or unknown)
  std::int64_t next_progress_step_ = 0;
  bool told_invalid_ = false, told_stale_ = false, told_mismatched_ = false, told_ignored_ = false,
       told_foreign_ = false;
  bool told_control_ = false;
};

}  // namespace concord::simulator

#pragma once
// A scenario (config/scenarios/*.yaml): which robot config, which subsystems get a solver process,
// the command, and the ADMM settings. The launch script asks the coordinator for these.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/control/fall.hpp"
#include "common/control/motion_command.hpp"

namespace concord::config {

struct AdmmConfig {
  int max_iterations = 1;                ///< per tick in steady state
  int first_tick_iterations = 20;        ///< ADMM iterations on the first tick (cold start)
  int first_tick_ipopt_iterations = 30;  ///< Ipopt iterations per ADMM iteration on the first tick
  /// Ipopt iterations per ADMM iteration after the first tick: 1, the real-time iteration (the
  /// two-foot walk's centralized controller takes 3, docs/motions.md).
  int ipopt_iterations = 1;
  double rho = 0;                         ///< consensus penalty (0: centralized, no consensus)
  double sigma = 0;                       ///< proximal weight
  double eps_abs = 1e-4, eps_rel = 1e-3;  ///< Boyd's stopping test
  double time_budget = 0;                 ///< s per tick for the ADMM loop, 0 = none
  bool adaptive_rho = false;              ///< residual balancing (Boyd 3.4.1)
  /// Over-relaxation alpha in (0, 2) of the twist consensus (Boyd 3.4.3): the z and y updates use
  /// alpha x_i + (1 - alpha) z_old in place of x_i; 1 = plain ADMM.
  double over_relaxation = 1.0;
  /// Each tick, move the consensus twist z_k by the change of stage k's base twist reference since
  /// the last tick (a warm start of z: the subsystems' anchor follows a new command at once).
  bool shift_consensus_with_reference = true;
  double wrench_relaxation = 1.0;  ///< F <- a F_new + (1 - a) F_old, a in (0, 1] (formula only)
  /// How the interface wrenches are coupled (docs/admm.md): kFormula pins each F_i to the
  /// coordinator's formula; kSharing lets each subsystem move its F_i and enforces sum_i F_i = 0
  /// by ADMM (Boyd et al. 7.3) next to the twist consensus.
  enum class Coupling { kFormula, kSharing };
  Coupling coupling = Coupling::kFormula;
  /// Which multiplier of sum_i F_i = 0 each subsystem sees (sharing; docs/admm.md): kCommon, one
  /// for all (the fixed point is the centralized optimum whatever the weights); kScaled, the scaled
  /// dual u shared, so subsystem i sees rho_F,i u: with unequal weights a subsystem with a small
  /// rho_F plans as if its wrench cost the others almost nothing (a biased fixed point, which the
  /// arm and the two-foot controllers need at one ADMM iteration per tick). Equal weights: the
  /// same.
  enum class SharingDual { kCommon, kScaled };
  SharingDual sharing_dual = SharingDual::kCommon;
  double wrench_weight = 1e6;  ///< weight of ||F_i - target||^2 in each subsystem (rho_F)
  /// Per-subsystem rho_F overriding wrench_weight (scenario key subsystem_wrench_weight: a map
  /// from subsystem name to weight), e.g. a light arm whose base should follow the trunk freely
  /// (with sharing_dual kScaled; with kCommon the weights change the rate, not the fixed point).
  std::map<std::string, double> subsystem_wrench_weight;
  double wrench_weight_of(const std::string& subsystem) const;
  std::array<double, 6> twist_weight{1, 1, 1, 1, 1, 1};  ///< diagonal weight of the base twist
};

/// The couplings' names (`admm.coupling`).
inline constexpr control::NameTable<AdmmConfig::Coupling, 2> kCouplingNames{
    "coupling",
    {{{AdmmConfig::Coupling::kFormula, "formula"}, {AdmmConfig::Coupling::kSharing, "sharing"}}}};

/// The sharing duals' names (`admm.sharing_dual`).
inline constexpr control::NameTable<AdmmConfig::SharingDual, 2> kSharingDualNames{
    "sharing_dual",
    {{{AdmmConfig::SharingDual::kCommon, "common"}, {AdmmConfig::SharingDual::kScaled, "scaled"}}}};

/// How fast the references may follow a change of the command (0 = at once, a step).
struct CommandLimits {
  double linear_acceleration = 0;  ///< m/s^2, forward and lateral
  double yaw_acceleration = 0;     ///< rad/s^2
  double height_rate = 0;          ///< m/s, trunk height
  double angle_rate = 0;           ///< rad/s, roll and pitch offsets
};

/// A push on the trunk (docs/motions.md#pushes): `force` (N, world frame, at the trunk's centre of
/// mass) for `duration` s from simulated time `t`; the coordinator asks the simulator for it.
struct Push {
  double t = 0;
  std::array<double, 3> force{0, 0, 0};
  double duration = 0;
};

/// The pushes due by simulated time t, from index `next` on (then advanced past them): what the
/// coordinator asks the simulator for, once each.
inline std::vector<Push> take_due_pushes(const std::vector<Push>& pushes, double t,
                                         std::size_t& next) {
  std::vector<Push> due;
  while (next < pushes.size() && pushes[next].t <= t + 1e-9) due.push_back(pushes[next++]);
  return due;
}

struct Scenario {
  std::string source;       ///< the scenario file
  std::string name;         ///< file stem
  std::string config_path;  ///< the robot config it uses (absolute or relative to the cwd)
  Config config;
  std::vector<std::string> solvers;  ///< subsystems with a solver process each
  double stand = 1.0;                ///< s standing before the gait starts
  double duration = 10.0;  ///< s: how long a run of it lasts (tools/launch.sh's default --duration)
  double speed = 0.3;      ///< m/s forward command (without a `commands` timeline)
  /// The motion's commands in time order, each from its t on (key `commands`: a list of maps with
  /// t and the fields that change; each entry starts from the one before). Without the key: stand
  /// still until `stand`, then forward at `speed`.
  std::vector<control::TimedCommand> commands;
  /// Pushes in time order (key `pushes`: a list of {t, force: [x, y, z], duration}).
  std::vector<Push> pushes;
  CommandLimits command_limits;  ///< key `command_limits`
  /// key `fall`: {min_height (m), max_roll, max_pitch (degrees)}; without it docs/conventions.md's
  /// rule (docs/motions.md: a motion may have its own, the two-foot ones roll alone).
  control::FallRule fall;
  double mpc_rate = 100;  ///< Hz (the simulator's control rate must match)
  double solver_timeout =
      2.0;  ///< s to wait for an answer per ADMM iteration, after the first tick
  double startup_timeout = 60;  ///< s to wait for the first answers (solvers starting)
  /// s, lockstep: re-send an iterate to a solver that has not answered after this long (a lost
  /// datagram costs this, not solver_timeout). The realtime clock uses 0.5 control periods.
  double resend_period = 0.05;
  /// s a subsystem's joints may follow its last plan while its answers are missing (at most the
  /// horizon); then the safe stop.
  double plan_hold = 0.3;
  AdmmConfig admm;
};

/// Reads a scenario and the robot config it names; checks that every solver is a subsystem of it.
Scenario load_scenario(const std::string& path);

/// The scenario file a user means by `name_or_file`: an existing file as it is, else
/// <scenario_dir>/<name>.yaml. Throws std::invalid_argument naming what is missing.
std::string scenario_file(const std::string& name_or_file, const std::string& scenario_dir);

}  // namespace concord::config

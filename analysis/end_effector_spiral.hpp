#pragma once

/// @file
/// The triangular spirals of a run (docs/motions.md, the paper's Fig. 1 bottom), scored from
/// its log: each MOTION_COMMAND_ACTIVE that starts an end_effector_trajectory
/// "triangular_spiral" starts one at t_s = its sim_time + triangular_spiral::kApproach. The
/// reference is recomputed from the definition (common/control/triangular_spiral.hpp), anchored
/// at the logged trunk position of the first valid ROBOT_STATE at or after t_s, and the end
/// effector's world position of every robot state in [t_s, t_s + 12 s] (forward kinematics of
/// the robot config's model) is scored against it. The controller's own stage-0 references
/// (the iterates, when logged) are checked against the same definition.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/log_reader.hpp"
#include "common/rbd/model.hpp"

namespace concord::analysis {

class EndEffector;  // run_report.hpp

/// docs/motions.md's bounds: RMS error standing and trotting, largest error (m).
inline constexpr double kSpiralRmsStanding = 0.005;
inline constexpr double kSpiralRmsTrotting = 0.010;
inline constexpr double kSpiralMaxError = 0.020;
/// A spiral counts as trotting when a foot is out of contact in more than this share of its
/// robot states (standing: all four down throughout).
inline constexpr double kSpiralTrotShare = 0.05;

/// One robot state of a spiral's window.
struct SpiralSample {
  int spiral = 0;  ///< 1, 2, ...
  double tau = 0;  ///< s since t_s
  double sim_time = 0;
  concord::rbd::Vector3 reference = concord::rbd::Vector3::Zero();  ///< m, world (definition)
  concord::rbd::Vector3 actual = concord::rbd::Vector3::Zero();     ///< m, world (the state's)
};

/// One spiral's figures.
struct SpiralScore {
  int index = 0;            ///< 1, 2, ... in log order
  double command_time = 0;  ///< s, sim time the command took effect
  double start = 0;         ///< s, t_s
  concord::rbd::Vector3 anchor = concord::rbd::Vector3::Constant(std::nan(""));  ///< m, trunk
  bool anchored = false;       ///< a robot state at or after t_s was logged
  double off_floor_share = 0;  ///< share of its states with a foot out of contact
  bool trotting = false;       ///< off_floor_share > kSpiralTrotShare
  std::size_t states = 0;      ///< robot states scored
  double covered = 0;          ///< s, from t_s to the last state scored
  bool complete = false;       ///< states up to t_s + 12 s (within one control period)
  double rms_error = std::nan(""), max_error = std::nan("");  ///< m, world frame
  /// m: the largest distance of the logged stage-0 world-frame targets in the window to the
  /// definition; NaN when no iterate of the window was logged.
  double reference_mismatch = std::nan("");
  std::size_t references_checked = 0;
  /// Complete, RMS below kSpiralRmsTrotting (trotting) or kSpiralRmsStanding, max below
  /// kSpiralMaxError (a fall is the summary's: see spirals_pass()).
  bool pass = false;
};

/// Every spiral of the run; samples (if given) gets each scored state. The states' joints must be
/// the model's (others are left out and counted by ee.mismatched()); ee.enabled() false: none.
std::vector<SpiralScore> score_spirals(const RunLog& run, EndEffector& ee,
                                       std::vector<SpiralSample>* samples = nullptr);

/// All spirals pass, there is at least one, and the run did not fall.
bool spirals_pass(const std::vector<SpiralScore>& spirals, std::uint64_t falls);

/// report.txt's lines (none without a spiral).
void write_spiral_text(std::ostream& out, const std::vector<SpiralScore>& spirals,
                       std::uint64_t falls);

/// end_effector_spiral.csv: spiral, tau, sim_time, reference and actual (world, m), error (m).
void write_spiral_csv(std::ostream& out, const std::vector<SpiralSample>& samples);

/// The spirals' keys ("end_effector_spirals", "end_effector_spiral<i>_..."), one
/// `  "key": value` line each, for a flat JSON object.
std::vector<std::string> spiral_json_lines(const std::vector<SpiralScore>& spirals,
                                           std::uint64_t falls);

/// Adds the lines to the flat JSON object of the file at path (concord_log_summary --json's
/// summary.json), replacing earlier keys that start with key_prefix (an earlier report's).
/// Throws std::runtime_error naming the file when it cannot be read or written, or holds no JSON
/// object.
void add_to_json_file(const std::string& path, const std::vector<std::string>& lines,
                      const std::string& key_prefix);

}  // namespace concord::analysis

#pragma once
// concord_render's job: a run's pictures from its lcm-logger log (docs/running.md, "Pictures"):
// snapshots of the robot at chosen sim times, the strip of them side by side (the paper's
// Fig. 1), and, where ffmpeg is on PATH, a video; with a triangular spiral the end effector's
// reference (blue) and path (green) are drawn in.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace concord::render {

/// Exit status of concord_render: no OpenGL context could be made (the caller may skip).
inline constexpr int kExitNoGl = 3;

struct RenderOptions {
  std::string log;      ///< the lcm-logger log
  std::string config;   ///< the run's robot config; empty: the simulator's --config in launch.log
  std::string out_dir;  ///< empty: the log's directory
  int count = 6;        ///< snapshots, spread evenly from the first to the last robot state
  std::vector<double> times;  ///< s, sim times of the snapshots (instead of count)
  int width = 640, height = 480;
  /// Degrees, degrees, m; NaN: the defaults, a side view (azimuth 90, elevation -15, distance
  /// 1.5); with a triangular spiral 160, -12, 1.7 (the spiral's y-z plane towards the camera).
  double azimuth, elevation, distance;
  bool video = true;
  double fps = 30;    ///< video frames per second
  double speed = 1;   ///< sim seconds per video second
  bool paths = true;  ///< draw the spiral's reference and path
  /// Only make the OpenGL context and offscreen buffer for the config's model (no log needed).
  bool check = false;
  RenderOptions();
};

/// Parses "1.5,3,4.25" (s); throws std::invalid_argument naming the bad item.
std::vector<double> parse_times(const std::string& text);

/// Completes and checks the options of the command line: times_text (--times, when given) parsed
/// into options.times. False, with "concord_render: <the option and why> (see --help)" on err,
/// for a missing LOG, both --count and --times, or a value out of range (count 1 .. 100, width
/// and height 16 .. 8192, 0 < fps <= 240, speed > 0, a given distance > 0).
bool check_options(RenderOptions& options, const std::string* times_text, bool count_given,
                   bool distance_given, std::ostream& err);

/// Renders the pictures and writes them into the output directory: snapshot_<k>_t<time>.png
/// (k = 1..), strip.png, video.mp4 (each file named on `say` as it is written, with progress).
/// Returns the exit status: 0 written, 1 the log, model or an output cannot be read or written
/// (the message on stderr), 2 a bad option value only the log can tell (a time outside the run),
/// kExitNoGl no OpenGL context. A missing ffmpeg is one line on `say`, not an error.
int render_run(const RenderOptions& options, const std::function<void(const std::string&)>& say);

}  // namespace concord::render

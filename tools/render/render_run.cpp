#include "tools/render/render_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "analysis/end_effector_spiral.hpp"
#include "analysis/log_reader.hpp"
#include "analysis/run_report.hpp"
#include "common/config/config.hpp"
#include "common/control/triangular_spiral.hpp"
#include "common/rbd/model.hpp"
#include "tools/render/scene_renderer.hpp"

namespace concord::render {

namespace fs = std::filesystem;

RenderOptions::RenderOptions()
    : azimuth(std::nan("")), elevation(std::nan("")), distance(std::nan("")) {}

std::vector<double> parse_times(const std::string& text) {
  std::vector<double> times;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double t = 0;
    try {
      t = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(t) || t < 0)
      throw std::invalid_argument("--times " + text + ": '" + item +
                                  "' is not a time in s >= 0 (give e.g. 1,2.5,4)");
    times.push_back(t);
  }
  if (times.empty()) throw std::invalid_argument("--times: no time given");
  return times;
}

namespace {

// The simulator's --config in the launch.log beside the log (tools/launch.sh writes every
// process's command line there); empty when there is none.
std::string config_from_launch_log(const std::string& log) {
  const fs::path launch_log = fs::path(log).parent_path() / "launch.log";
  std::ifstream in(launch_log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("started concord_simulator:") == std::string::npos) continue;
    std::stringstream words(line);
    std::string word;
    while (words >> word) {
      if (word == "--config" && words >> word) return word;
    }
  }
  return "";
}

bool ffmpeg_on_path() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string exe = dir + "/ffmpeg";
    if (::access(exe.c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

// The robot states in order of sim time, and the one nearest a time.
class Timeline {
 public:
  explicit Timeline(const analysis::RunLog& run) : run_(run) {
    for (std::size_t i = 0; i < run.robot_states.size(); ++i) order_.push_back(i);
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
      return run.robot_states[a].msg.sim_time < run.robot_states[b].msg.sim_time;
    });
  }
  double first() const { return at(order_.front()).sim_time; }
  double last() const { return at(order_.back()).sim_time; }
  const concord::robot_state_t& nearest(double t) const {
    auto it = std::lower_bound(order_.begin(), order_.end(), t,
                               [&](std::size_t i, double value) { return at(i).sim_time < value; });
    if (it == order_.end()) return at(order_.back());
    if (it != order_.begin() && t - at(*(it - 1)).sim_time < at(*it).sim_time - t) --it;
    return at(*it);
  }

 private:
  const concord::robot_state_t& at(std::size_t i) const { return run_.robot_states[i].msg; }
  const analysis::RunLog& run_;
  std::vector<std::size_t> order_;
};

// The triangular spirals' reference and end-effector path (analysis/end_effector_spiral.hpp).
class SpiralPaths {
 public:
  SpiralPaths(const analysis::RunLog& run, const std::string& config) {
    analysis::EndEffector ee(config);
    if (!ee.enabled()) return;
    std::vector<analysis::SpiralSample> samples;
    const std::vector<analysis::SpiralScore> scores = analysis::score_spirals(run, ee, &samples);
    for (const analysis::SpiralScore& s : scores) starts_[s.index] = s.start;
    for (const analysis::SpiralSample& s : samples) samples_[s.spiral].push_back(s);
  }
  bool any() const { return !samples_.empty(); }

  /// The lines at sim time t: of the last spiral started by t, until 2 s after its end, the whole
  /// reference (blue) and the path up to t (green).
  std::vector<Polyline> at(double t) const {
    int chosen = -1;
    for (const auto& [index, start] : starts_) {
      if (start <= t && t <= start + control::triangular_spiral::kDuration + 2.0) chosen = index;
    }
    auto it = samples_.find(chosen);
    if (it == samples_.end()) return {};
    Polyline reference, actual;
    reference.rgba = {0.1f, 0.25f, 1.0f, 1.0f};
    reference.width = 0.0025;
    actual.rgba = {0.05f, 0.75f, 0.15f, 1.0f};
    actual.width = 0.0035;
    const std::vector<analysis::SpiralSample>& s = it->second;
    for (std::size_t i = 0; i < s.size(); i += 2) {
      reference.points.push_back(s[i].reference);
      if (s[i].sim_time <= t) actual.points.push_back(s[i].actual);
    }
    return {reference, actual};
  }

 private:
  std::map<int, double> starts_;
  std::map<int, std::vector<analysis::SpiralSample>> samples_;
};

class RenderJob {
 public:
  RenderJob(const RenderOptions& options, const std::function<void(const std::string&)>& say)
      : o_(options), say_(say) {}

  int run() {
    if (o_.check) return check();
    if (!fs::is_regular_file(o_.log)) {
      std::cerr << "concord_render: " << o_.log << ": no such log file\n";
      return 1;
    }
    const std::string config = robot_config();
    if (config.empty()) {
      std::cerr << "concord_render: no --config given and no launch.log beside " << o_.log
                << " naming the simulator's --config: give --config FILE (the run's robot "
                   "config, e.g. config/aliengo.yaml)\n";
      return 2;
    }
    const config::Config cfg = config::load(config);
    const std::vector<std::string> joints = rbd::build_model(cfg.robot.urdf).joint_names();
    const analysis::RunLog run = analysis::load_run(o_.log);
    if (run.robot_states.empty()) {
      std::cerr << "concord_render: " << o_.log << ": no robot state of run " << run.run_id.id
                << " in the log: nothing to draw\n";
      return 1;
    }
    const int logged_joints = run.robot_states.front().msg.num_joints;
    if (logged_joints != static_cast<int>(joints.size())) {
      std::cerr << "concord_render: the log's robot states have " << logged_joints << " joints, "
                << config << "'s model " << joints.size() << ": the wrong --config?\n";
      return 1;
    }
    const Timeline timeline(run);
    say_("log " + o_.log + ": " + std::to_string(run.robot_states.size()) +
         " robot states, sim time " + fixed(timeline.first(), 2) + " .. " +
         fixed(timeline.last(), 2) + " s (run id " + std::to_string(run.run_id.id) + ")");

    const std::vector<double> times = snapshot_times(timeline);
    for (double t : times) {
      if (t < timeline.first() - 1e-6 || t > timeline.last() + 1e-6) {
        std::cerr << "concord_render: --times: " << t << " s is outside the run's robot states ("
                  << fixed(timeline.first(), 2) << " .. " << fixed(timeline.last(), 2) << " s)\n";
        return 2;
      }
    }

    const SpiralPaths spirals(run, config);
    const View view = camera(spirals.any());
    const std::string out =
        o_.out_dir.empty() ? fs::path(o_.log).parent_path().string() : o_.out_dir;
    const fs::path out_dir = out.empty() ? fs::path(".") : fs::path(out);
    SceneRenderer renderer(cfg.robot.mjcf, joints, o_.width, o_.height);
    fs::create_directories(out_dir);
    for (const auto& entry : fs::directory_iterator(out_dir)) {  // an earlier render's snapshots
      const std::string name = entry.path().filename().string();
      if (name.rfind("snapshot_", 0) == 0 && entry.path().extension() == ".png")
        fs::remove(entry.path());
    }
    say_("model " + cfg.robot.mjcf + " (" + std::to_string(joints.size()) + " joints), " +
         std::to_string(o_.width) + " x " + std::to_string(o_.height) + " px, camera azimuth " +
         fixed(view.azimuth, 0) + " elevation " + fixed(view.elevation, 0) + " distance " +
         fixed(view.distance, 2) + " m, tracking the robot" +
         (spirals.any() && o_.paths ? "; the spirals' reference (blue) and path (green)" : ""));

    std::vector<Image> snapshots;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const concord::robot_state_t& s = timeline.nearest(times[k]);
      const Image image = draw(renderer, view, spirals, s);
      const fs::path path =
          out_dir / ("snapshot_" + std::to_string(k + 1) + "_t" + fixed(s.sim_time, 2) + ".png");
      write_png(path.string(), image);
      say_("snapshot " + std::to_string(k + 1) + "/" + std::to_string(times.size()) +
           " at t = " + fixed(s.sim_time, 2) + " s: " + path.string());
      snapshots.push_back(image);
    }
    const fs::path strip = out_dir / "strip.png";
    write_png(strip.string(), side_by_side(snapshots, 4));
    say_("strip of " + std::to_string(snapshots.size()) + " snapshots: " + strip.string());

    if (!o_.video) return 0;
    if (!ffmpeg_on_path()) {
      say_("ffmpeg is not on PATH: no video (install ffmpeg for video.mp4)");
      return 0;
    }
    return video(renderer, view, spirals, timeline, out_dir / "video.mp4");
  }

 private:
  // --config, else the simulator's in launch.log (said); empty when neither.
  std::string robot_config() const {
    if (!o_.config.empty() || o_.log.empty()) return o_.config;
    const std::string config = config_from_launch_log(o_.log);
    if (!config.empty()) say_("robot config " + config + " (the simulator's, from launch.log)");
    return config;
  }

  // --times, else --count times spread evenly from the first to the last robot state.
  std::vector<double> snapshot_times(const Timeline& timeline) const {
    if (!o_.times.empty()) return o_.times;
    const int n = std::max(1, o_.count);
    const double first = timeline.first(), span = timeline.last() - timeline.first();
    std::vector<double> times;
    for (int k = 0; k < n; ++k)
      times.push_back(n == 1 ? first + 0.5 * span : first + span * k / (n - 1));
    return times;
  }

  // The side view, or with a spiral the spiral's y-z plane towards the camera and the arm in the
  // picture; what the options give instead.
  View camera(bool spiral) const {
    View view;
    if (spiral) {
      view.azimuth = 160;
      view.elevation = -12;
      view.distance = 1.7;
    }
    if (!std::isnan(o_.azimuth)) view.azimuth = o_.azimuth;
    if (!std::isnan(o_.elevation)) view.elevation = o_.elevation;
    if (!std::isnan(o_.distance)) view.distance = o_.distance;
    return view;
  }

  int check() {
    const std::string config = robot_config();
    if (config.empty()) {
      std::cerr << "concord_render: --check needs --config FILE (or a LOG with a launch.log)\n";
      return 2;
    }
    const config::Config cfg = config::load(config);
    SceneRenderer renderer(cfg.robot.mjcf, rbd::build_model(cfg.robot.urdf).joint_names(), o_.width,
                           o_.height);
    say_("OpenGL context and a " + std::to_string(o_.width) + " x " + std::to_string(o_.height) +
         " offscreen buffer for " + cfg.robot.mjcf + ": ok");
    return 0;
  }

  Image draw(SceneRenderer& renderer, const View& view, const SpiralPaths& spirals,
             const concord::robot_state_t& s) {
    renderer.pose(s);
    const std::vector<Polyline> lines = o_.paths ? spirals.at(s.sim_time) : std::vector<Polyline>{};
    return renderer.render(view, lines, "t = " + fixed(s.sim_time, 2) + " s");
  }

  int video(SceneRenderer& renderer, const View& view, const SpiralPaths& spirals,
            const Timeline& timeline, const fs::path& path) {
    const double step = o_.speed / o_.fps;
    const int frames =
        1 + static_cast<int>(std::floor((timeline.last() - timeline.first()) / step));
    // Even sizes for yuv420p (the format every player takes).
    const std::string command =
        "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
        std::to_string(renderer.width()) + "x" + std::to_string(renderer.height()) + " -r " +
        fixed(o_.fps, 3) + " -i - -an -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 " +
        "-pix_fmt yuv420p -movflags +faststart " + shell_quote(path.string());
    std::signal(SIGPIPE, SIG_IGN);  // ffmpeg failing: an error from fwrite, not a killed process
    FILE* pipe = ::popen(command.c_str(), "w");
    if (!pipe) {
      std::cerr << "concord_render: cannot start ffmpeg: " << command << "\n";
      return 1;
    }
    say_("video: " + std::to_string(frames) + " frames at " + fixed(o_.fps, 0) + " fps, " +
         fixed(o_.speed, 2) + "x real time");
    bool written = true;
    for (int f = 0; f < frames && written; ++f) {
      const Image image =
          draw(renderer, view, spirals, timeline.nearest(timeline.first() + f * step));
      written = std::fwrite(image.rgb.data(), 1, image.rgb.size(), pipe) == image.rgb.size();
      if ((f + 1) % std::max(1, frames / 10) == 0 || f + 1 == frames)
        say_("video: frame " + std::to_string(f + 1) + "/" + std::to_string(frames));
    }
    const int status = ::pclose(pipe);
    if (!written || status != 0) {
      std::cerr << "concord_render: ffmpeg failed (exit status " << status << "): " << command
                << "\n";
      return 1;
    }
    say_("video: " + path.string());
    return 0;
  }

  const RenderOptions& o_;
  const std::function<void(const std::string&)>& say_;
};

void check_or_throw(RenderOptions& o, const std::string* times_text, bool count_given,
                    bool distance_given) {
  if (o.log.empty() && !o.check) throw std::invalid_argument("no LOG given");
  if (times_text) o.times = parse_times(*times_text);
  if (times_text && count_given) throw std::invalid_argument("give --count or --times, not both");
  if (o.count < 1 || o.count > 100) throw std::invalid_argument("--count: 1 .. 100");
  if (o.width < 16 || o.width > 8192 || o.height < 16 || o.height > 8192)
    throw std::invalid_argument("--width, --height: 16 .. 8192 pixels");
  if (!(o.fps > 0 && o.fps <= 240)) throw std::invalid_argument("--fps: 0 < fps <= 240");
  if (!(o.speed > 0)) throw std::invalid_argument("--speed: must be > 0");
  if (distance_given && !(o.distance > 0)) throw std::invalid_argument("--distance: must be > 0");
}

}  // namespace

bool check_options(RenderOptions& o, const std::string* times_text, bool count_given,
                   bool distance_given, std::ostream& err) {
  try {
    check_or_throw(o, times_text, count_given, distance_given);
  } catch (const std::invalid_argument& e) {
    err << "concord_render: " << e.what() << " (see --help)\n";
    return false;
  }
  return true;
}

int render_run(const RenderOptions& options, const std::function<void(const std::string&)>& say) {
  try {
    return RenderJob(options, say).run();
  } catch (const NoGlContext& e) {
    std::cerr << "concord_render: no OpenGL context: " << e.what() << "\n";
    return kExitNoGl;
  } catch (const std::exception& e) {
    std::cerr << "concord_render: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace concord::render

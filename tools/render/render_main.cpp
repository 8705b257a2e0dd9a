// concord_render: a run's pictures from its lcm-logger log (docs/running.md, "Pictures"; see
// --help). Thin main: the rendering and the option checks are in render_run.
#include <iostream>
#include <string>

#include "common/cli/cli.hpp"
#include "tools/render/render_run.hpp"

int main(int argc, char** argv) {
  concord::render::RenderOptions o;
  std::string times;
  bool no_video = false, no_paths = false;
  concord::cli::Parser cli(
      "concord_render",
      "LOG [--config FILE] [--out DIR] [--count N | --times T,...] [options] | --check --config "
      "FILE",
      "Renders a run from its lcm-logger log with MuJoCo's offscreen renderer: the robot's MJCF\n"
      "scene posed at the logged robot states (of the log's own run id), seen by a camera that\n"
      "follows the robot. Writes into DIR: snapshot_<k>_t<time>.png, strip.png (the snapshots\n"
      "side by side, the paper's Fig. 1) and, where ffmpeg is on PATH, video.mp4. With a\n"
      "triangular spiral, its reference (blue) and the end effector's path (green) are drawn.\n"
      "Needs an X display for its (hidden) OpenGL window: without one, tools/render.sh starts\n"
      "an Xvfb for it (or run it under xvfb-run -a).");
  cli.positional("LOG", o.log, "the lcm-logger log of the run (RUN_DIR/lcm.log)", false)
      .option("--config", o.config, "FILE",
              "the run's robot config (e.g. config/aliengo_z1.yaml): its MJCF scene and joints\n"
              "(default: the simulator's --config in launch.log beside the log)")
      .option("--out", o.out_dir, "DIR", "where to write (default: the log's directory)")
      .option("--count", o.count, "N",
              "snapshots, spread evenly from the first to the last robot state (default 6)")
      .option("--times", times, "T,...", "the snapshots' sim times in s instead (e.g. 1,2.5,4)")
      .option("--width", o.width, "PX", "image width (default 640)")
      .option("--height", o.height, "PX", "image height (default 480)")
      .option("--azimuth", o.azimuth, "DEG",
              "camera azimuth (default 90, the side view, +x to the right; 160 with a\n"
              "triangular spiral, so that its y-z plane faces the camera)")
      .option("--elevation", o.elevation, "DEG",
              "camera elevation (default -15, from above; -12 with a spiral)")
      .option("--distance", o.distance, "M",
              "camera distance to the robot's centre of mass (default 1.5; 1.7 with a spiral)")
      .option("--fps", o.fps, "HZ", "video frames per second (default 30)")
      .option("--speed", o.speed, "X", "video speed, sim seconds per second (default 1)")
      .flag("--no-video", no_video, "no video.mp4")
      .flag("--no-paths", no_paths, "no spiral reference and path")
      .flag("--check", o.check,
            "only make the OpenGL context and offscreen buffer for the model of --config\n"
            "(exit 0, or 3 when there is none); no LOG needed")
      .epilog(
          "Exit status: 0 written, 1 the log, the model or an output failed, 2 bad usage,\n"
          "3 no OpenGL context (no display, GLFW failing).");
  if (int code = 0; !concord::cli::parse_or_exit(cli, argc, argv, code)) return code;
  if (!concord::render::check_options(o, cli.given("--times") ? &times : nullptr,
                                      cli.given("--count"), cli.given("--distance"), std::cerr))
    return 2;
  o.video = !no_video;
  o.paths = !no_paths;
  return concord::render::render_run(o, concord::cli::line_printer(stdout, "concord_render"));
}

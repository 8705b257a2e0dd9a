// concord_model_info: prints what concord::rbd builds from a URDF (body tree with joints, axes and
// limits; sizes; total mass; frames and the bodies they are attached to).
//
//   concord_model_info [--help] [--joints a,b,c] [--base-share s] URDF
//
// Exit status: 0 on success, 2 on a usage error or a model that cannot be built (the message goes
// to stderr as "concord_model_info: <message>"; a usage error adds " (see --help)").

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/cli/cli.hpp"
#include "common/rbd/model.hpp"

namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) throw std::invalid_argument("--joints: empty joint name in '" + text + "'");
    parts.push_back(item);
  }
  if (parts.empty()) throw std::invalid_argument("--joints: no joint names given");
  return parts;
}

std::string vec3(const concord::rbd::Vector3& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

std::string limit(double value, const char* unit) {
  if (!std::isfinite(value)) return "none";
  std::ostringstream s;
  s << value << " " << unit;
  return s.str();
}

int depth_of(const concord::rbd::Model& model, int body) {
  int depth = 0;
  for (int b = model.bodies[body].parent; b >= 0; b = model.bodies[b].parent) ++depth;
  return depth;
}

void print_model(const concord::rbd::Model& model, std::ostream& out) {
  out << "model " << model.name << " (" << model.source << ")\n";
  out << "nq " << model.nq << ", nv " << model.nv << " (" << model.num_joints()
      << " joints), total mass " << std::setprecision(10) << model.total_mass() << " kg\n"
      << std::setprecision(6);
  out << "bodies (" << model.bodies.size() << "): name [joint, q/v index, axis, limits], mass\n";
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const concord::rbd::Body& b = model.bodies[i];
    out << std::string(2 + 2 * depth_of(model, static_cast<int>(i)), ' ') << b.name << " [";
    if (b.parent < 0) {
      out << b.joint_name << ", q 0..6, v 0..5";
    } else {
      out << b.joint_name << ", q " << b.idx_q << ", v " << b.idx_v << ", axis " << vec3(b.axis)
          << ", range ";
      if (std::isfinite(b.lower) || std::isfinite(b.upper)) {
        out << "[" << b.lower << ", " << b.upper << "] rad";
      } else {
        out << "none";
      }
      out << ", effort " << limit(b.effort, "N m") << ", velocity " << limit(b.velocity, "rad/s");
    }
    out << "], mass " << b.mass << " kg\n";
  }
  out << "frames (" << model.frames.size() << "): name -> body\n";
  for (const concord::rbd::Frame& f : model.frames) {
    out << "  " << f.name << " -> " << model.bodies[f.body].name;
    if (!f.p.isZero(0)) out << " at " << vec3(f.p);
    if (!f.R.isIdentity(1e-12)) out << " (rotated)";
    out << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf, joints;
  concord::rbd::ModelOptions options;
  concord::cli::Parser cli("concord_model_info", "[--joints a,b,c] [--base-share s] URDF",
                           "Prints the floating-base model concord builds from URDF: the body tree "
                           "(fixed joints merged,\nchildren in joint-name order) with each body's "
                           "joint, axis, limits and mass; nq, nv\nand the total mass; and every "
                           "frame with the body it is attached to.");
  cli.positional("URDF", urdf, "the robot description")
      .option("--joints", joints, "a,b,c",
              "keep only these movable joints (and the base); default: all")
      .option("--base-share", options.base_inertia_share, "s",
              "share of the base's mass and inertia given to the model, in [0, 1];\ndefault 1")
      .epilog("Exit status: 0 on success, 2 on a usage error or a model that cannot be built.");
  int code = 0;
  if (!concord::cli::parse_or_exit(cli, argc, argv, code)) return code;
  try {
    if (cli.given("--joints")) options.joints = split_commas(joints);
    print_model(concord::rbd::build_model(urdf, options), std::cout);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "concord_model_info: " << e.what() << "\n";
    return 2;
  }
}

// concord_model_info: prints what concord::rbd builds from a URDF (body tree with joints, axes and
// limits; sizes; total mass; frames and the bodies they are attached to).
//
//   concord_model_info [--help] [--joints a,b,c] [--base-share s] URDF
//
// Exit status: 0 on success, 2 on a usage error or a model that cannot be built (the message goes
// to stderr as "concord_model_info: <message>").

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/rbd/model.hpp"

namespace {

constexpr const char* kProgram = "concord_model_info";

constexpr const char* kUsage =
    R"(usage: concord_model_info [--help] [--joints a,b,c] [--base-share s] URDF

Prints the floating-base model concord builds from URDF: the body tree (fixed joints merged, children
in joint-name order) with each body's joint, axis, limits and mass; nq, nv and the total mass; and
every frame with the body it is attached to.

options:
  --help            print this help and exit
  --joints a,b,c    keep only these movable joints (and the base); default: all
  --base-share s    share of the base's mass and inertia given to the model, in [0, 1]; default 1
)";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  bool help = false;
  std::string urdf;
  concord::rbd::ModelOptions model;
};

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) throw UsageError("--joints: empty joint name in '" + text + "'");
    parts.push_back(item);
  }
  if (parts.empty()) throw UsageError("--joints: no joint names given");
  return parts;
}

double parse_share(const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw UsageError("--base-share: '" + text + "' is not a number");
  }
  return value;
}

Options parse(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const std::string& name) -> std::string {
      const std::string prefix = name + "=";
      if (arg.rfind(prefix, 0) == 0) return arg.substr(prefix.size());
      if (i + 1 >= argc) throw UsageError(name + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      opt.help = true;
    } else if (arg == "--joints" || arg.rfind("--joints=", 0) == 0) {
      opt.model.joints = split_commas(value("--joints"));
    } else if (arg == "--base-share" || arg.rfind("--base-share=", 0) == 0) {
      opt.model.base_inertia_share = parse_share(value("--base-share"));
    } else if (arg.size() > 1 && arg[0] == '-') {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    } else if (!opt.urdf.empty()) {
      throw UsageError("more than one URDF given ('" + opt.urdf + "' and '" + arg + "')");
    } else {
      opt.urdf = arg;
    }
  }
  if (!opt.help && opt.urdf.empty()) throw UsageError("no URDF given (see --help)");
  return opt;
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
  try {
    const Options opt = parse(argc, argv);
    if (opt.help) {
      std::cout << kUsage;
      return 0;
    }
    const concord::rbd::Model model = concord::rbd::build_model(opt.urdf, opt.model);
    print_model(model, std::cout);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << kProgram << ": " << e.what() << "\n";
    return 2;
  }
}

#pragma once
// The `include:` of a YAML config file, written once for the robot configs (config/*.yaml) and
// the scenarios (config/scenarios/): `include: FILE` or a list of files, each merged in order
// before the including file's own keys, which win (maps key by key, anything else replaced).

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

namespace concord::config {

/// A file with its includes merged in, and which file wrote each key.
struct Document {
  std::string path;  ///< the file read
  YAML::Node root;   ///< the merged map
  /// The file that wrote each key, by its dotted path ("admm.rho", "robot.nominal_joints.x";
  /// a list is one key: "commands"): the last one merged, whose value is in root.
  std::map<std::string, std::string> origin;
  /// The file that wrote the key at `path`, or the nearest map or list holding it
  /// ("commands[2].t": the file that wrote commands); the file read when none did.
  const std::string& file_of(const std::string& key_path) const;
};

/// The file at path with its includes merged in. kind names the file in errors ("scenario
/// file"). path_keys: keys holding a path ("config", "robot.urdf"): each is made relative to
/// the file that writes it, so that an included file's paths stay its own. Throws
/// std::runtime_error naming the file: missing, malformed, not a map, or including itself.
Document load_with_includes(const std::string& path, const std::string& kind,
                            const std::vector<std::string>& path_keys);

}  // namespace concord::config

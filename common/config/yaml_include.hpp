#pragma once
// The `include:` of a YAML config file, written once for the robot configs (config/*.yaml) and
// the scenarios (config/scenarios/): `include: FILE` or a list of files, each merged in order
// before the including file's own keys, which win (maps key by key, anything else replaced).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace concord::config {

/// The file at path with its includes merged in. kind names the file in errors ("scenario
/// file"). path_keys: keys holding a path ("config", "robot.urdf"): each is made relative to
/// the file that writes it, so that an included file's paths stay its own. Throws
/// std::runtime_error naming the file: missing, malformed, not a map, or including itself.
YAML::Node load_with_includes(const std::string& path, const std::string& kind,
                              const std::vector<std::string>& path_keys);

}  // namespace concord::config

#pragma once
// Where a program finds concord's data, the folder that holds config/ and models/ (docs/install.md,
// "Where the programs find their data"): the scenarios that --scenario NAME means, and the robots.
// Nothing here is compiled in as an absolute path, so that an installed program never reads the
// source tree it was built from.

#include <string>

namespace concord::paths {

/// The data directory: $CONCORD_DATA_DIR when set and not empty; else, relative to this program's
/// executable (/proc/self/exe), the first that holds config/ of <its folder>/CONCORD_BIN_TO_DATA
/// (the installed layout: <prefix>/bin -> <prefix>/share/concord) and <its folder>/../share/concord
/// (the build tree: build/share/concord, whose config and models link to the source's). Throws
/// std::runtime_error naming where it looked.
std::string data_dir();

/// The data directory's config/, symbolic links resolved (in the build tree: the source's config/).
std::string config_dir();

/// The data directory's models/, symbolic links resolved.
std::string models_dir();

/// The scenario file a user means by `name_or_file` (--scenario): an existing file as it is, else
/// config_dir()/scenarios/<name>.yaml (config::scenario_file, which throws std::invalid_argument
/// naming what is missing). The data directory is looked up only for a name.
std::string scenario_file(const std::string& name_or_file);

}  // namespace concord::paths

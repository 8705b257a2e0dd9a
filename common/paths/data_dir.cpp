#include "common/paths/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "common/config/scenario.hpp"

namespace concord::paths {
namespace {

namespace fs = std::filesystem;

bool holds_config(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "config", ec);
}

/// `sub` of the data directory, symbolic links resolved; throws when it is not there.
std::string data_subdir(const char* sub) {
  const std::string data = data_dir();
  std::error_code ec;
  const fs::path resolved = fs::canonical(fs::path(data) / sub, ec);
  if (ec || !fs::is_directory(resolved))
    throw std::runtime_error("concord's data directory " + data + " has no " + sub + "/");
  return resolved.string();
}

}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("CONCORD_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!holds_config(env))
      throw std::runtime_error(std::string("CONCORD_DATA_DIR=") + env +
                               ": no config/ there (it names the folder of config/ and models/, "
                               "e.g. <prefix>/share/concord)");
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("cannot tell where this program is (/proc/self/exe: " + ec.message() +
                             "): set CONCORD_DATA_DIR to concord's data directory");
  const fs::path bin = exe.parent_path();
  const fs::path candidates[] = {bin / CONCORD_BIN_TO_DATA, bin / ".." / "share" / "concord"};
  for (const fs::path& dir : candidates) {
    if (holds_config(dir)) return dir.lexically_normal().string();
  }
  throw std::runtime_error("no concord data directory (config/ and models/) at " +
                           candidates[0].lexically_normal().string() + " or " +
                           candidates[1].lexically_normal().string() +
                           ": set CONCORD_DATA_DIR to it (e.g. <prefix>/share/concord)");
}

std::string config_dir() { return data_subdir("config"); }

std::string models_dir() { return data_subdir("models"); }

std::string scenario_file(const std::string& name_or_file) {
  if (fs::is_regular_file(name_or_file)) return name_or_file;
  return config::scenario_file(name_or_file, config_dir() + "/scenarios");
}

}  // namespace concord::paths

#include "common/config/yaml_include.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace concord::config {
namespace {

namespace fs = std::filesystem;

/// Merges `over` into `base`: maps key by key (recursively), anything else replaced.
void merge_into(YAML::Node base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& existing = static_cast<const YAML::Node&>(base)[key];
    if (existing && existing.IsMap() && kv.second.IsMap()) {
      merge_into(base[key], kv.second);
    } else {
      base[key] = YAML::Clone(kv.second);
    }
  }
}

/// The node's dotted key ("robot.urdf") made relative to dir, when it is there as a scalar; made
/// absolute, so that the file that includes this one does not resolve it again against its own
/// folder (a relative scenario path then named config/models/... for models/...).
void resolve_path(YAML::Node node, const std::string& dotted, const fs::path& dir) {
  const auto dot = dotted.find('.');
  const std::string key = dotted.substr(0, dot);
  if (!node.IsMap() || !node[key]) return;
  if (dot != std::string::npos) return resolve_path(node[key], dotted.substr(dot + 1), dir);
  if (!node[key].IsScalar()) return;
  const fs::path p(node[key].as<std::string>());
  node[key] = p.is_absolute() ? p.string() : fs::absolute(dir / p).lexically_normal().string();
}

/// Records `file` as the writer of every key of the map node, below `prefix`, maps recursively.
void record_origin(const YAML::Node& node, const std::string& prefix, const std::string& file,
                   std::map<std::string, std::string>& origin) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    origin[key] = file;
    if (kv.second.IsMap()) record_origin(kv.second, key, file, origin);
  }
}

Document load(const std::string& path, const std::string& kind,
              const std::vector<std::string>& path_keys, std::vector<std::string>& chain) {
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": " + kind + " not found");
  const std::string canonical = fs::weakly_canonical(path).string();
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end())
    throw std::runtime_error(path + ": includes itself (through " + chain.back() + ")");
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed YAML: " + e.what());
  }
  if (!node.IsMap()) throw std::runtime_error(path + ": expected a map of keys");
  const fs::path dir = fs::path(path).parent_path();
  for (const auto& k : path_keys) resolve_path(node, k, dir);
  Document doc;
  doc.path = path;
  doc.root = YAML::Node(YAML::NodeType::Map);
  if (const YAML::Node inc = node["include"]) {
    if (!inc.IsScalar() && !inc.IsSequence())
      throw std::runtime_error(path + ": include: expected a file or a list of files");
    std::vector<std::string> files;
    if (inc.IsScalar()) files.push_back(inc.as<std::string>());
    for (const auto& f : inc) {
      if (inc.IsSequence()) files.push_back(f.as<std::string>());
    }
    chain.push_back(canonical);
    for (const auto& f : files) {
      const fs::path file(f);
      const std::string p = file.is_absolute() ? f : (dir / file).lexically_normal().string();
      if (!fs::is_regular_file(p))
        throw std::runtime_error(path + ": include: " + f + ": no such file (" + p + ")");
      const Document included = load(p, kind, path_keys, chain);
      merge_into(doc.root, included.root);
      for (const auto& kv : included.origin) doc.origin[kv.first] = kv.second;
    }
    chain.pop_back();
    node.remove("include");
  }
  merge_into(doc.root, node);
  record_origin(node, "", path, doc.origin);
  return doc;
}

}  // namespace

const std::string& Document::file_of(const std::string& key_path) const {
  std::string p = key_path;
  while (!p.empty()) {
    const auto it = origin.find(p);
    if (it != origin.end()) return it->second;
    const auto cut = p.find_last_of(".[");
    p = cut == std::string::npos ? std::string() : p.substr(0, cut);
  }
  return path;
}

Document load_with_includes(const std::string& path, const std::string& kind,
                            const std::vector<std::string>& path_keys) {
  std::vector<std::string> chain;
  return load(path, kind, path_keys, chain);
}

}  // namespace concord::config

#include "common/config/reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace concord::config {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void Reader::fail(const std::string& path, const std::string& what) const {
  throw std::runtime_error(doc_.file_of(path) + ": " + (path.empty() ? "" : path + ": ") + what);
}

void Reader::keys(const YAML::Node& node, const std::string& path,
                  const std::vector<std::string>& known) const {
  if (!node.IsMap()) fail(path, "expected a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    fail(join(path, key), "unknown key (known " +
                              (path.empty() ? std::string("at the top level") : "in " + path) +
                              ": " + list + ")");
  }
}

YAML::Node Reader::child(const YAML::Node& node, const std::string& path,
                         const std::string& key) const {
  if (!node.IsMap()) fail(path, "expected a map");
  const YAML::Node c = node[key];
  if (!c) fail(join(path, key), "missing");
  return c;
}

double Reader::number(const YAML::Node& n, const std::string& path) const {
  double value = 0;
  try {
    value = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(path, "expected a number, got '" +
                   (n.IsScalar() ? n.Scalar() : std::string("non-scalar")) + "'");
  }
  if (!std::isfinite(value)) fail(path, "must be finite, got '" + n.Scalar() + "'");
  return value;
}

double Reader::number(const YAML::Node& node, const std::string& path,
                      const std::string& key) const {
  return number(child(node, path, key), join(path, key));
}

double Reader::number_or(const YAML::Node& node, const std::string& path, const std::string& key,
                         double fallback) const {
  return node[key] ? number(node, path, key) : fallback;
}

double Reader::non_negative(const YAML::Node& node, const std::string& path,
                            const std::string& key) const {
  const double v = number(node, path, key);
  if (v < 0) fail(join(path, key), "must be >= 0, got " + std::to_string(v));
  return v;
}

double Reader::positive(const YAML::Node& node, const std::string& path,
                        const std::string& key) const {
  const double v = number(node, path, key);
  if (!(v > 0)) fail(join(path, key), "must be > 0, got " + std::to_string(v));
  return v;
}

int Reader::integer_or(const YAML::Node& node, const std::string& path, const std::string& key,
                       int fallback) const {
  if (!node[key]) return fallback;
  const double v = number(node, path, key);
  if (v != std::floor(v) || std::abs(v) > 1e9)
    fail(join(path, key), "expected a whole number, got " + node[key].Scalar());
  return static_cast<int>(v);
}

std::vector<double> Reader::numbers(const YAML::Node& node, const std::string& path,
                                    const std::string& key, std::size_t size,
                                    const std::string& what) const {
  const YAML::Node c = child(node, path, key);
  const std::string at = join(path, key);
  if (!c.IsSequence() || c.size() != size) fail(at, "expected " + what);
  std::vector<double> out;
  for (std::size_t i = 0; i < size; ++i)
    out.push_back(number(c[i], at + "[" + std::to_string(i) + "]"));
  return out;
}

bool Reader::boolean_or(const YAML::Node& node, const std::string& path, const std::string& key,
                        bool fallback) const {
  if (!node[key]) return fallback;
  try {
    return node[key].as<bool>();
  } catch (const YAML::Exception&) {
    fail(join(path, key), "expected true or false, got '" +
                              (node[key].IsScalar() ? node[key].Scalar() : "non-scalar") + "'");
  }
}

std::string Reader::text(const YAML::Node& node, const std::string& path,
                         const std::string& key) const {
  const YAML::Node c = child(node, path, key);
  if (!c.IsScalar()) fail(join(path, key), "expected a string");
  return c.Scalar();
}

std::vector<std::string> Reader::list(const YAML::Node& node, const std::string& path,
                                      const std::string& key) const {
  const YAML::Node c = child(node, path, key);
  if (c.IsScalar() && c.Scalar() == "all") return {"all"};
  if (!c.IsSequence()) fail(join(path, key), "expected a list or 'all'");
  return strings(node, path, key);
}

std::vector<std::string> Reader::strings(const YAML::Node& node, const std::string& path,
                                         const std::string& key) const {
  const YAML::Node c = child(node, path, key);
  const std::string at = join(path, key);
  if (!c.IsSequence()) fail(at, "expected a list");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].IsScalar()) fail(at + "[" + std::to_string(i) + "]", "expected a string");
    out.push_back(c[i].Scalar());
  }
  return out;
}

std::string Reader::path_relative_to_file(const std::string& p, const std::string& path) const {
  const std::filesystem::path fp(p);
  if (fp.is_absolute()) return p;
  return (std::filesystem::path(doc_.file_of(path)).parent_path() / fp).lexically_normal().string();
}

}  // namespace concord::config

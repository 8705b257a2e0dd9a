#pragma once
// The one reader behind config::load and config::load_scenario (internal to concord_config): every
// value is read through it, so both files check a number, a name and a key the same way. Every
// error names the file that wrote the key (an included file's own), the key's dotted path
// ("admm.rho", "ocp.costs[2].weight") and what is wrong.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "common/config/yaml_include.hpp"
#include "common/control/name_table.hpp"

namespace concord::config {

/// "path.key", or "key" at the top level.
std::string join(const std::string& path, const std::string& key);

class Reader {
 public:
  explicit Reader(Document doc) : doc_(std::move(doc)) {}
  const YAML::Node& root() const { return doc_.root; }
  const std::string& file() const { return doc_.path; }

  /// Throws std::runtime_error "FILE: path: what" (FILE: the file that wrote path).
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;

  /// Refuses a `node` (at `path`, "" the top level) that is not a map, and any key of it not in
  /// `known`, naming the key's path and the known keys. Each section that is read calls it first,
  /// with the keys it reads.
  void keys(const YAML::Node& node, const std::string& path,
            const std::vector<std::string>& known) const;

  /// The value at node[key] (the map at `path`); missing: an error.
  YAML::Node child(const YAML::Node& node, const std::string& path, const std::string& key) const;

  /// The finite number held by n (at `path`).
  double number(const YAML::Node& n, const std::string& path) const;
  double number(const YAML::Node& node, const std::string& path, const std::string& key) const;
  /// node[key] as a number, or `fallback` without the key.
  double number_or(const YAML::Node& node, const std::string& path, const std::string& key,
                   double fallback) const;
  double non_negative(const YAML::Node& node, const std::string& path,
                      const std::string& key) const;
  double positive(const YAML::Node& node, const std::string& path, const std::string& key) const;
  /// node[key] as a whole number (1.5 is refused), or `fallback` without the key.
  int integer_or(const YAML::Node& node, const std::string& path, const std::string& key,
                 int fallback) const;
  /// Exactly `size` numbers ([x, y, z]); `what` says what they are, for the error.
  std::vector<double> numbers(const YAML::Node& node, const std::string& path,
                              const std::string& key, std::size_t size,
                              const std::string& what) const;
  /// node[key] as true or false, or `fallback` without the key.
  bool boolean_or(const YAML::Node& node, const std::string& path, const std::string& key,
                  bool fallback) const;

  /// The string held by node[key] (a scalar).
  std::string text(const YAML::Node& node, const std::string& path, const std::string& key) const;
  /// A list of strings, or the word all (returned as {"all"}).
  std::vector<std::string> list(const YAML::Node& node, const std::string& path,
                                const std::string& key) const;
  /// A list of strings.
  std::vector<std::string> strings(const YAML::Node& node, const std::string& path,
                                   const std::string& key) const;
  /// The value of an enumeration named by node[key], from its one table of names; an unknown
  /// name is an error listing the known ones.
  template <typename E, std::size_t N>
  E named(const YAML::Node& node, const std::string& path, const std::string& key,
          const control::NameTable<E, N>& table) const {
    const std::string name = text(node, path, key);
    const auto value = table.parse(name);
    if (!value) fail(join(path, key), table.unknown(name));
    return *value;
  }

  /// p made relative to the file that wrote the key at `path` (absolute stays as it is).
  std::string path_relative_to_file(const std::string& p, const std::string& path) const;

 private:
  Document doc_;
};

}  // namespace concord::config

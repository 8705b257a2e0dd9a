#pragma once
// One table of names per enumeration that a user writes as text (a gait in a scenario, a cost
// term's stages, an LCM message's field): the table is the only list of the names, so parsing,
// printing, --help and the errors that list the known names can never disagree.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace concord::control {

template <typename E>
struct Named {
  E value;
  const char* name;
};

/// The N values of the enumeration E and their names, each once, in the order they are listed.
template <typename E, std::size_t N>
struct NameTable {
  const char* what;  ///< what a value is, for errors: "gait"
  std::array<Named<E>, N> entries;

  /// The value called `name` (exact, case-sensitive), or none.
  constexpr std::optional<E> parse(std::string_view name) const {
    for (const auto& e : entries) {
      if (name == e.name) return e.value;
    }
    return std::nullopt;
  }
  /// The name of `value` ("?" for a value outside the enumeration).
  constexpr const char* name(E value) const {
    for (const auto& e : entries) {
      if (e.value == value) return e.name;
    }
    return "?";
  }
  /// The names in table order, for a command-line choice.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries) out.emplace_back(e.name);
    return out;
  }
  /// The names in table order, "a, b, c", for --help and errors.
  std::string list() const {
    std::string out;
    for (const auto& e : entries) out += (out.empty() ? "" : ", ") + std::string(e.name);
    return out;
  }
  /// "unknown gait 'gallop' (known: stand, trot, ...)".
  std::string unknown(std::string_view got) const {
    return "unknown " + std::string(what) + " '" + std::string(got) + "' (known: " + list() + ")";
  }
};

}  // namespace concord::control

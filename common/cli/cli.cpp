#include "common/cli/cli.hpp"

#include <algorithm>
#include <cctype>
#include <signal.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <utility>

namespace concord::cli {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");
extern "C" void on_stop_signal(int) { g_stop.store(true); }

// strtod and strtoll skip leading white space: a value that starts with it is malformed.
bool starts_with_space(const std::string& text) {
  return !text.empty() && std::isspace(static_cast<unsigned char>(text[0]));
}

double to_double(const std::string& option, const std::string& text) {
  if (starts_with_space(text)) throw std::invalid_argument(option + " " + text + ": not a number");
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    throw std::invalid_argument(option + " " + text + ": not a number");
  return value;
}

long long to_integer(const std::string& option, const std::string& text) {
  if (starts_with_space(text))
    throw std::invalid_argument(option + " " + text + ": not an integer");
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw std::invalid_argument(option + " " + text + ": not an integer");
  return value;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

}  // namespace

Parser::Parser(std::string program, std::string synopsis, std::string description)
    : program_(std::move(program)),
      synopsis_(std::move(synopsis)),
      description_(std::move(description)) {}

Parser::Option& Parser::add(const std::string& name, const std::string& metavar,
                            const std::string& help, std::function<void(const std::string&)> set) {
  if (find(name)) throw std::logic_error("cli: option " + name + " declared twice");
  options_.push_back({name, metavar, help, true, false, false, std::move(set)});
  return options_.back();
}

Parser& Parser::flag(const std::string& name, bool& target, const std::string& help) {
  add(name, "", help, [&target](const std::string&) { target = true; }).takes_value = false;
  return *this;
}

Parser& Parser::option(const std::string& name, std::string& target, const std::string& metavar,
                       const std::string& help) {
  add(name, metavar, help, [&target, name](const std::string& v) {
    if (v.empty()) throw std::invalid_argument(name + ": empty value");
    target = v;
  });
  return *this;
}

Parser& Parser::option(const std::string& name, double& target, const std::string& metavar,
                       const std::string& help) {
  add(name, metavar, help, [&target, name](const std::string& v) { target = to_double(name, v); });
  return *this;
}

Parser& Parser::option(const std::string& name, int& target, const std::string& metavar,
                       const std::string& help) {
  add(name, metavar, help, [&target, name](const std::string& v) {
    const long long value = to_integer(name, v);
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
      throw std::invalid_argument(name + " " + v + ": out of range");
    target = static_cast<int>(value);
  });
  return *this;
}

Parser& Parser::option(const std::string& name, std::int64_t& target, const std::string& metavar,
                       const std::string& help) {
  add(name, metavar, help, [&target, name](const std::string& v) { target = to_integer(name, v); });
  return *this;
}

Parser& Parser::choice(const std::string& name, std::string& target,
                       const std::vector<std::string>& choices, const std::string& help) {
  add(name, join(choices, "|"), help, [&target, name, choices](const std::string& v) {
    for (const auto& c : choices) {
      if (v == c) {
        target = v;
        return;
      }
    }
    throw std::invalid_argument(name + " " + v + ": must be " + join(choices, ", "));
  });
  return *this;
}

Parser& Parser::list(const std::string& name, std::vector<std::string>& target,
                     const std::string& metavar, const std::string& help, int values) {
  if (values < 1) throw std::logic_error("cli: list " + name + " takes at least one value");
  add(name, metavar, help, [&target](const std::string& v) { target.push_back(v); }).values =
      values;
  return *this;
}

Parser& Parser::positional(const std::string& metavar, std::string& target, const std::string& help,
                           bool required) {
  positionals_.push_back({metavar, help, &target, required});
  return *this;
}

Parser& Parser::require(const std::string& name) {
  Option* o = find(name);
  if (!o) throw std::logic_error("cli: require(" + name + "): no such option");
  o->required = true;
  return *this;
}

Parser& Parser::epilog(const std::string& text) {
  epilog_ = text;
  return *this;
}

Parser::Option* Parser::find(const std::string& name) {
  for (auto& o : options_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

const Parser::Option* Parser::find(const std::string& name) const {
  for (const auto& o : options_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

bool Parser::given(const std::string& name) const {
  const Option* o = find(name);
  return o && o->seen;
}

bool Parser::parse(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;  // what follows is positional
    if (a == "--help" || a == "-h") return false;
  }
  std::size_t next_positional = 0;
  bool options_done = false;
  for (int i = 1; i < argc; ++i) {
    std::string name = argv[i];
    if (options_done || name.size() < 2 || name[0] != '-') {
      if (next_positional >= positionals_.size())
        throw std::invalid_argument("unexpected argument '" + name + "'");
      *positionals_[next_positional++].target = name;
      continue;
    }
    if (name == "--") {
      options_done = true;
      continue;
    }
    std::string value;
    bool inline_value = false;
    if (const std::size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    Option* o = find(name);
    if (!o) throw std::invalid_argument("unknown option '" + name + "'");
    if (!o->takes_value) {
      if (inline_value) throw std::invalid_argument(name + " takes no value");
      o->set(value);
    } else {
      for (int k = 0; k < o->values; ++k) {
        if (k > 0 || !inline_value) {
          if (i + 1 >= argc) {
            throw std::invalid_argument(
                name + (o->values > 1 ? " needs " + o->metavar : std::string(" needs a value")));
          }
          value = argv[++i];
        }
        o->set(value);
      }
    }
    o->seen = true;
  }
  for (const auto& o : options_) {
    if (o.required && !o.seen) {
      throw std::invalid_argument(o.name + (o.metavar.empty() ? "" : " " + o.metavar) +
                                  " is required");
    }
  }
  for (std::size_t p = next_positional; p < positionals_.size(); ++p) {
    if (positionals_[p].required)
      throw std::invalid_argument(positionals_[p].metavar + " is required");
  }
  return true;
}

std::string Parser::usage() const {
  std::string text = "usage: " + program_ + " " + synopsis_ + "\n";
  if (!description_.empty()) text += "\n" + description_ + "\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& p : positionals_) rows.emplace_back(p.metavar, p.help);
  for (const auto& o : options_)
    rows.emplace_back(o.name + (o.metavar.empty() ? "" : " " + o.metavar), o.help);
  rows.emplace_back("--help", "this text");
  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  text += "\n";
  for (const auto& [left, help] : rows) {
    std::string line = "  " + left + std::string(width - left.size() + 2, ' ');
    // Continuation lines of a multi-line help are indented under the first.
    for (char c : help) {
      line += c;
      if (c == '\n') line += std::string(width + 4, ' ');
    }
    text += line + "\n";
  }
  if (!epilog_.empty()) text += "\n" + epilog_ + (epilog_.back() == '\n' ? "" : "\n");
  return text;
}

bool parse_or_exit(Parser& parser, int argc, const char* const* argv, int& exit_code) {
  try {
    if (!parser.parse(argc, argv)) {
      std::fputs(parser.usage().c_str(), stdout);
      exit_code = 0;
      return false;
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", parser.program().c_str(), e.what());
    exit_code = 2;
    return false;
  }
  return true;
}

const std::atomic<bool>& stop_on_signals() {
  struct sigaction action = {};
  action.sa_handler = &on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return g_stop;
}

std::function<void(const std::string&)> line_printer(std::FILE* f, const std::string& prefix) {
  return [f, prefix](const std::string& line) {
    std::fprintf(f, "%s: %s\n", prefix.c_str(), line.c_str());
    std::fflush(f);
  };
}

}  // namespace concord::cli

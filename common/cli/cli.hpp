#pragma once
// One command-line parser for every concord program: options declared once with their help, so
// that parsing and --help never disagree. Options take their value as the next argument or after
// '=' (--rate 200, --rate=200); numbers and choices are checked; --help/-h is always there.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace concord::cli {

class Parser {
 public:
  /// program: the executable's name; synopsis: what follows "usage: program" (the options in
  /// brackets, the positional arguments); description: the paragraph under it.
  Parser(std::string program, std::string synopsis, std::string description);

  /// --name without a value; sets target to true.
  Parser& flag(const std::string& name, bool& target, const std::string& help);
  /// --name VALUE into target (METAVAR shown in the help).
  Parser& option(const std::string& name, std::string& target, const std::string& metavar,
                 const std::string& help);
  Parser& option(const std::string& name, double& target, const std::string& metavar,
                 const std::string& help);
  Parser& option(const std::string& name, int& target, const std::string& metavar,
                 const std::string& help);
  Parser& option(const std::string& name, std::int64_t& target, const std::string& metavar,
                 const std::string& help);
  /// --name VALUE where VALUE is one of choices.
  Parser& choice(const std::string& name, std::string& target,
                 const std::vector<std::string>& choices, const std::string& help);
  /// --name VALUE..., repeatable: each use takes `values` arguments (the first may follow '=') and
  /// appends them to target in order (--ipopt NAME VALUE: values 2, metavar "NAME VALUE").
  Parser& list(const std::string& name, std::vector<std::string>& target,
               const std::string& metavar, const std::string& help, int values = 1);
  /// A positional argument (in declaration order); required ones must be given.
  Parser& positional(const std::string& metavar, std::string& target, const std::string& help,
                     bool required = true);
  /// Marks an option as required (it must appear on the command line).
  Parser& require(const std::string& name);
  /// Text printed after the options (exit codes, examples).
  Parser& epilog(const std::string& text);

  /// Parses argv[1..argc-1]. Returns false when --help was given (nothing else is checked).
  /// Throws std::invalid_argument naming the option and value (without the program name).
  bool parse(int argc, const char* const* argv);
  /// Whether the option was given on the command line.
  bool given(const std::string& name) const;
  std::string usage() const;
  const std::string& program() const { return program_; }

 private:
  struct Option {
    std::string name, metavar, help;
    bool takes_value = true, required = false, seen = false;
    std::function<void(const std::string&)> set;
    int values = 1;  ///< arguments taken per use (when takes_value)
  };
  Option& add(const std::string& name, const std::string& metavar, const std::string& help,
              std::function<void(const std::string&)> set);
  Option* find(const std::string& name);
  const Option* find(const std::string& name) const;

  std::string program_, synopsis_, description_, epilog_;
  std::vector<Option> options_;
  struct Positional {
    std::string metavar, help;
    std::string* target;
    bool required;
  };
  std::vector<Positional> positionals_;
};

/// The usual main() prologue: parses, prints the usage for --help (returns 0 in exit_code), prints
/// "program: message (see --help)" to stderr for a bad command line (exit_code 2). Returns true
/// when the program should run.
bool parse_or_exit(Parser& parser, int argc, const char* const* argv, int& exit_code);

/// Installs handlers for SIGINT and SIGTERM (without SA_RESTART: a blocking wait returns) that set
/// the returned flag; a process's loop runs until it is true.
const std::atomic<bool>& stop_on_signals();

/// A printer of "prefix: line\n" on f, flushed (the processes' output lines).
std::function<void(const std::string&)> line_printer(std::FILE* f, const std::string& prefix);

}  // namespace concord::cli

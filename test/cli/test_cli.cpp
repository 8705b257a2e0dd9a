// concord::cli::Parser: values after a space and after '=', flags, numbers, choices, repeated
// options, required options and positionals, unknown options, --help, and the usage text.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/cli/cli.hpp"

namespace concord::cli {
namespace {

/// A parser over every kind of option, with the targets it writes.
struct Fixture {
  std::string name = "default", mode = "fast", input, output = "out.txt";
  double rate = 100;
  int count = 3;
  std::int64_t big = 0;
  bool verbose = false;
  std::vector<std::string> pairs;
  Parser parser{"prog", "INPUT [OUTPUT] [options]", "Does things."};

  Fixture() {
    parser.positional("INPUT", input, "what to read")
        .positional("OUTPUT", output, "where to write", false)
        .option("--name", name, "NAME", "a name")
        .option("--rate", rate, "HZ", "a rate")
        .option("--count", count, "N", "a count")
        .option("--big", big, "N", "a 64-bit count")
        .choice("--mode", mode, {"fast", "slow"}, "how")
        .flag("--verbose", verbose, "say more")
        .list("--set", pairs, "KEY VALUE", "a pair, repeatable", 2)
        .epilog("Exit status: 0 done.");
  }

  /// Parses args (without the program name); true to run, false for --help.
  bool parse(std::vector<const char*> args) {
    args.insert(args.begin(), "prog");
    return parser.parse(static_cast<int>(args.size()), args.data());
  }

  /// The message of the std::invalid_argument that parsing args throws ("" if none).
  std::string error(std::vector<const char*> args) {
    try {
      parse(std::move(args));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  }
};

TEST(CliParser, DefaultsStayWhenNothingIsGiven) {
  Fixture f;
  ASSERT_TRUE(f.parse({"in.log"}));
  EXPECT_EQ(f.input, "in.log");
  EXPECT_EQ(f.output, "out.txt");
  EXPECT_EQ(f.name, "default");
  EXPECT_EQ(f.rate, 100);
  EXPECT_EQ(f.count, 3);
  EXPECT_EQ(f.mode, "fast");
  EXPECT_FALSE(f.verbose);
  EXPECT_TRUE(f.pairs.empty());
  EXPECT_FALSE(f.parser.given("--rate"));
}

TEST(CliParser, ValueAfterASpaceOrAfterEquals) {
  Fixture f;
  ASSERT_TRUE(f.parse({"--name", "a", "--rate=250.5", "in", "--count", "7", "--big=9000000000",
                       "--mode=slow", "out"}));
  EXPECT_EQ(f.name, "a");
  EXPECT_EQ(f.rate, 250.5);
  EXPECT_EQ(f.count, 7);
  EXPECT_EQ(f.big, 9000000000LL);
  EXPECT_EQ(f.mode, "slow");
  EXPECT_EQ(f.input, "in");
  EXPECT_EQ(f.output, "out");
  EXPECT_TRUE(f.parser.given("--rate"));
  EXPECT_FALSE(f.parser.given("--verbose"));

  Fixture g;  // a value that itself contains '=' or starts with '-'
  ASSERT_TRUE(g.parse({"in", "--name=a=b", "--rate", "-2"}));
  EXPECT_EQ(g.name, "a=b");
  EXPECT_EQ(g.rate, -2);
}

TEST(CliParser, AValueIsNeededAndMustNotBeEmpty) {
  Fixture f;
  EXPECT_EQ(f.error({"in", "--rate"}), "--rate needs a value");
  EXPECT_EQ(f.error({"in", "--name="}), "--name: empty value");
}

TEST(CliParser, FlagsTakeNoValue) {
  Fixture f;
  ASSERT_TRUE(f.parse({"in", "--verbose"}));
  EXPECT_TRUE(f.verbose);
  EXPECT_EQ(f.error({"in", "--verbose=yes"}), "--verbose takes no value");
  Fixture g;  // the next argument stays an argument
  ASSERT_TRUE(g.parse({"--verbose", "in"}));
  EXPECT_EQ(g.input, "in");
}

TEST(CliParser, MalformedNumbersAreRefused) {
  for (const char* bad : {"fast", "", "1.5x", " 1", "nan", "inf", "1e999"}) {
    Fixture f;
    const std::string arg = std::string("--rate=") + bad;
    EXPECT_EQ(f.error({"in", arg.c_str()}), "--rate " + std::string(bad) + ": not a number") << bad;
  }
  for (const char* bad : {"2.5", "x", "", "1e3", " 7", "99999999999999999999"}) {
    Fixture f;
    const std::string arg = std::string("--count=") + bad;
    EXPECT_NE(f.error({"in", arg.c_str()}).find("--count " + std::string(bad) + ": "),
              std::string::npos)
        << bad;
  }
  Fixture f;
  EXPECT_EQ(f.error({"in", "--count", "3000000000"}), "--count 3000000000: out of range");
  Fixture g;
  ASSERT_TRUE(g.parse({"in", "--rate", "1e-3", "--count", "-4"}));
  EXPECT_EQ(g.rate, 1e-3);
  EXPECT_EQ(g.count, -4);
}

TEST(CliParser, ChoicesAreChecked) {
  Fixture f;
  EXPECT_EQ(f.error({"in", "--mode", "medium"}), "--mode medium: must be fast, slow");
  EXPECT_EQ(f.mode, "fast");
}

TEST(CliParser, ListsAppendEveryUse) {
  Fixture f;
  ASSERT_TRUE(f.parse({"in", "--set", "a", "1", "--set=b", "2"}));
  EXPECT_EQ(f.pairs, (std::vector<std::string>{"a", "1", "b", "2"}));
  Fixture g;
  EXPECT_EQ(g.error({"in", "--set", "a"}), "--set needs KEY VALUE");
}

TEST(CliParser, RequiredOptionsAndPositionals) {
  Fixture f;
  EXPECT_EQ(f.error({}), "INPUT is required");
  Fixture g;
  g.parser.require("--name");
  EXPECT_EQ(g.error({"in"}), "--name NAME is required");
  Fixture h;
  h.parser.require("--name");
  EXPECT_EQ(h.error({"in", "--name", "x"}), "");
  Fixture i;
  EXPECT_EQ(i.error({"in", "out", "extra"}), "unexpected argument 'extra'");
  Fixture k;  // after "--" everything is positional
  ASSERT_TRUE(k.parse({"--", "--in", "-o"}));
  EXPECT_EQ(k.input, "--in");
  EXPECT_EQ(k.output, "-o");
  EXPECT_THROW(Fixture().parser.require("--nope"), std::logic_error);
}

TEST(CliParser, UnknownOptionsAreNamed) {
  Fixture f;
  EXPECT_EQ(f.error({"in", "--bogus"}), "unknown option '--bogus'");
  Fixture g;
  EXPECT_EQ(g.error({"in", "--bogus=1"}), "unknown option '--bogus'");
  Fixture h;
  EXPECT_EQ(h.error({"in", "-x"}), "unknown option '-x'");
}

TEST(CliParser, HelpShortCircuitsEverything) {
  for (const char* help : {"--help", "-h"}) {
    Fixture f;
    // No INPUT, an unknown option and a bad number: --help wins, nothing is checked or set.
    EXPECT_FALSE(f.parse({"--bogus", "--rate", "x", help})) << help;
    EXPECT_EQ(f.rate, 100);
  }
  Fixture g;  // after "--", --help is an argument
  ASSERT_TRUE(g.parse({"in", "--", "--help"}));
  EXPECT_EQ(g.output, "--help");
}

TEST(CliParser, UsageListsEveryOption) {
  Fixture f;
  const std::string usage = f.parser.usage();
  EXPECT_EQ(usage.rfind("usage: prog INPUT [OUTPUT] [options]\n", 0), 0u) << usage;
  for (const char* part : {"Does things.", "INPUT", "OUTPUT", "--name NAME", "a name", "--rate HZ",
                           "--count N", "--big N", "--mode fast|slow", "--verbose", "say more",
                           "--set KEY VALUE", "--help", "Exit status: 0 done."}) {
    EXPECT_NE(usage.find(part), std::string::npos) << part << " not in\n" << usage;
  }
  // One row per option, the helps aligned in one column.
  const std::size_t column = usage.find("a name") - usage.rfind('\n', usage.find("a name")) - 1;
  const std::size_t pos = usage.find("say more");
  EXPECT_EQ(pos - usage.rfind('\n', pos) - 1, column);
}

TEST(CliParser, ADeclarationTwiceIsAProgrammingError) {
  Fixture f;
  std::string other;
  EXPECT_THROW(f.parser.option("--name", other, "X", "again"), std::logic_error);
}

TEST(CliParseOrExit, HelpExitsZeroAndErrorsExitTwo) {
  {
    Fixture f;
    const char* argv[] = {"prog", "--help"};
    int code = -1;
    testing::internal::CaptureStdout();
    EXPECT_FALSE(parse_or_exit(f.parser, 2, argv, code));
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_EQ(code, 0);
    EXPECT_EQ(out, f.parser.usage());
  }
  {
    Fixture f;
    const char* argv[] = {"prog", "in", "--rate", "x"};
    int code = -1;
    testing::internal::CaptureStderr();
    EXPECT_FALSE(parse_or_exit(f.parser, 4, argv, code));
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 2);
    EXPECT_EQ(err, "prog: --rate x: not a number (see --help)\n");
  }
  {
    Fixture f;
    const char* argv[] = {"prog", "in"};
    int code = -1;
    EXPECT_TRUE(parse_or_exit(f.parser, 2, argv, code));
    EXPECT_EQ(f.input, "in");
  }
}

}  // namespace
}  // namespace concord::cli

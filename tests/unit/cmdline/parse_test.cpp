#include "ts/cmdline/parse.h"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ts/cmdline/values.h"

namespace ts::cmdline {
namespace {

// A small program: --db FILE (required), --n N (1 to 9), --quiet, and a sub-command `show NAME`.
struct Options {
  std::string db, name;
  int n = 0;
  bool quiet = false;
};

Declaration Program(Options& o) {
  return [&o](CLI::App& app) {
    app.name("prog");
    AddOption(app, "--db", "FILE", o.db, Text("a file name"), "the database")->required();
    AddOption(app, "--n", "N", o.n, Whole<int>("a number from 1 to 9", 1, 9), "how many");
    app.add_flag("--quiet", o.quiet, "say less");
  };
}

struct Outcome {
  Result<Parsed> result;
  Refusal refusal;
};

Outcome ParseLine(Options& o, std::vector<std::string_view> args) {
  Refusal refusal = Refusal::kUsage;
  auto result = Parse(Program(o), args, &refusal);
  return {std::move(result), refusal};
}

TEST(CmdlineParseTest, ValuesAreStoredBothWithASpaceAndAnEqualsSign) {
  Options o;
  auto r = ParseLine(o, {"--db=x.db", "--n", "3", "--quiet"});
  ASSERT_TRUE(r.result.ok()) << r.result.status().ToString();
  EXPECT_EQ(*r.result, Parsed::kOptions);
  EXPECT_EQ(o.db, "x.db");
  EXPECT_EQ(o.n, 3);
  EXPECT_TRUE(o.quiet);
}

TEST(CmdlineParseTest, TheLastOfARepeatedOptionWins) {
  Options o;
  ASSERT_TRUE(ParseLine(o, {"--db", "a", "--n", "2", "--db", "b", "--n", "7"}).result.ok());
  EXPECT_EQ(o.db, "b");
  EXPECT_EQ(o.n, 7);
}

TEST(CmdlineParseTest, ABadValueIsOneLineNamingTheOptionAndTheRange) {
  Options o;
  auto r = ParseLine(o, {"--db", "x", "--n", "10"});
  ASSERT_FALSE(r.result.ok());
  EXPECT_EQ(r.result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(r.result.status().message(), "--n: '10' is not a number from 1 to 9");
  EXPECT_EQ(r.refusal, Refusal::kValue);
}

TEST(CmdlineParseTest, TheFirstBadValueInCommandLineOrderIsReported) {
  Options o;
  auto r = ParseLine(o, {"--n", "x", "--db", ""});
  ASSERT_FALSE(r.result.ok());
  EXPECT_EQ(r.result.status().message(), "--n: 'x' is not a number from 1 to 9");
}

TEST(CmdlineParseTest, AnUnknownFlagIsAUsageError) {
  Options o;
  auto r = ParseLine(o, {"--db", "x", "--frobnicate", "--n", "bad"});
  ASSERT_FALSE(r.result.ok());
  EXPECT_EQ(r.result.status().message(), "unknown flag '--frobnicate'");
  EXPECT_EQ(r.refusal, Refusal::kUsage);
}

TEST(CmdlineParseTest, AMissingValueIsAUsageError) {
  Options o;
  auto r = ParseLine(o, {"--db", "x", "--n"});
  ASSERT_FALSE(r.result.ok());
  EXPECT_EQ(r.result.status().message(), "--n needs a value");
  EXPECT_EQ(r.refusal, Refusal::kUsage);
}

TEST(CmdlineParseTest, AValueLooksLikeAnOptionOnlyWhereNoValueIsDue) {
  Options o;
  ASSERT_TRUE(ParseLine(o, {"--db", "--quiet"}).result.ok());
  EXPECT_EQ(o.db, "--quiet");
  EXPECT_FALSE(o.quiet);
}

TEST(CmdlineParseTest, AFlagTakesNoValue) {
  Options o;
  for (const char* arg : {"--quiet=yes", "--quiet=true"}) {
    auto r = ParseLine(o, {"--db", "x", arg});
    ASSERT_FALSE(r.result.ok()) << arg;
    EXPECT_EQ(r.result.status().message(), "--quiet takes no value");
  }
}

TEST(CmdlineParseTest, AMissingRequiredOptionIsNamedWithItsMetavar) {
  Options o;
  auto r = ParseLine(o, {"--n", "2"});
  ASSERT_FALSE(r.result.ok());
  EXPECT_EQ(r.result.status().message(), "--db FILE is required");
  EXPECT_EQ(r.refusal, Refusal::kUsage);
}

TEST(CmdlineParseTest, HelpNeedsNoRequiredOption) {
  for (const char* help : {"--help", "-h"}) {
    Options o;
    auto r = ParseLine(o, {help});
    ASSERT_TRUE(r.result.ok()) << r.result.status().ToString();
    EXPECT_EQ(*r.result, Parsed::kHelp);
  }
}

TEST(CmdlineParseTest, TheProgramWordsUnknownArgumentsItsOwnWay) {
  Options o;
  Wording words;
  words.unknown = [](const CLI::App& where, const std::string& arg) { return where.get_name() + " knows no " + arg; };
  auto r = Parse(Program(o), std::vector<std::string_view>{"--db", "x", "stray"}, nullptr, words);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "prog knows no stray");
}

TEST(CmdlineParseTest, ADeclarationCli11RefusesIsAnInternalErrorNotAnException) {
  auto twice = [](CLI::App& app) {
    app.add_flag("--same");
    app.add_flag("--same");
  };
  auto r = Parse(twice, std::vector<std::string_view>{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInternal);
  EXPECT_NE(Help(twice).find("command-line declaration"), std::string::npos);
}

TEST(CmdlineParseTest, HelpListsEveryOptionWithItsMetavarAndDescription) {
  Options o;
  const std::string help = Help(Program(o));
  EXPECT_EQ(help.rfind("usage: prog", 0), 0u) << help;
  EXPECT_NE(help.find("--db FILE"), std::string::npos) << help;
  EXPECT_NE(help.find("how many"), std::string::npos) << help;
  EXPECT_NE(help.find("-h,--help"), std::string::npos) << help;
}

}  // namespace
}  // namespace ts::cmdline

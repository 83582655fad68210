// tunnelsight's command line parsed in-process (ParseArguments): what goes where, and the usage
// errors in the tool's own words.
#include "arguments.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ts::cli {
namespace {

struct Parse {
  Result<Arguments> args;
  cmdline::Refusal refusal = cmdline::Refusal::kUsage;
};

Parse ParseLine(std::vector<std::string> argv) {
  Parse p{Status::Internal("not parsed")};
  p.args = ParseArguments(argv, &p.refusal);
  return p;
}

std::string Error(std::vector<std::string> argv) {
  const Parse p = ParseLine(std::move(argv));
  return p.args.ok() ? "(parsed)" : p.args.status().message();
}

TEST(CliArgumentsTest, ACommandGetsItsOperandsFlagsAndOptions) {
  const Parse p = ParseLine({"--db", "t.db", "probe", "m", "--t", "600", "--at", "1,0,1.7;2,0,1.7", "--json"});
  ASSERT_TRUE(p.args.ok()) << p.args.status().ToString();
  EXPECT_EQ(*p.args->db, "t.db");
  EXPECT_EQ(p.args->command, "probe");
  EXPECT_EQ(p.args->positional, std::vector<std::string>{"m"});
  EXPECT_EQ(p.args->options.at("t"), "600");
  EXPECT_EQ(p.args->options.at("at"), "1,0,1.7;2,0,1.7");
  EXPECT_EQ(p.args->flags.count("json"), 1u);
}

TEST(CliArgumentsTest, TheTokenMayComeBeforeOrAfterTheCommand) {
  for (const auto& argv : std::vector<std::vector<std::string>>{
           {"--server", "h:1", "--token", "tok", "list"}, {"--server", "h:1", "list", "--token", "tok"}}) {
    const Parse p = ParseLine(argv);
    ASSERT_TRUE(p.args.ok()) << p.args.status().ToString();
    EXPECT_EQ(*p.args->token, "tok");
    EXPECT_EQ(p.args->server->port, 1);
  }
}

TEST(CliArgumentsTest, ANameLikeACommandIsAnOperand) {
  const Parse p = ParseLine({"--db", "t.db", "info", "list"});
  ASSERT_TRUE(p.args.ok()) << p.args.status().ToString();
  EXPECT_EQ(p.args->command, "info");
  EXPECT_EQ(p.args->positional, std::vector<std::string>{"list"});
}

TEST(CliArgumentsTest, NegativeNumbersAreValues) {
  const Parse p = ParseLine({"--db", "t.db", "visibility", "m", "--t", "1", "--from", "-1,0,1.7", "--dir", "-1,0,0"});
  ASSERT_TRUE(p.args.ok()) << p.args.status().ToString();
  EXPECT_EQ(p.args->options.at("dir"), "-1,0,0");
}

TEST(CliArgumentsTest, UsageErrorsAreWordedAsTheyAlwaysWere) {
  EXPECT_EQ(Error({"--db", "t.db"}), "no command given");
  EXPECT_EQ(Error({"--db", "t.db", "frobnicate"}), "unknown command 'frobnicate'");
  EXPECT_EQ(Error({"--json", "--db", "t.db", "list"}), "unknown option '--json'");
  EXPECT_EQ(Error({"--db", "t.db", "list", "--fds"}), "'list' has no option '--fds'");
  EXPECT_EQ(Error({"--db", "t.db", "info"}), "wrong number of arguments: info NAME [--json]");
  EXPECT_EQ(Error({"--db", "t.db", "info", "a", "b"}), "wrong number of arguments: info NAME [--json]");
  EXPECT_EQ(Error({"--db", "t.db", "probe", "m", "--t"}), "--t needs a value");
  EXPECT_EQ(Error({"--db", "t.db", "--server", "h:1", "list"}), "--db and --server exclude each other");
  EXPECT_EQ(Error({"--server", "h:1", "export", "m", "d"}), "'export' works on a database file only (--db FILE)");
  EXPECT_EQ(Error({"--db", "t.db", "--token", "x", "list"}), "--token works with --server only");
}

TEST(CliArgumentsTest, OnlyABadServerAddressIsABadValue) {
  const Parse bad = ParseLine({"--server", "no-port", "list"});
  ASSERT_FALSE(bad.args.ok());
  EXPECT_EQ(bad.refusal, cmdline::Refusal::kValue);
  EXPECT_EQ(ParseLine({"--db", "t.db"}).refusal, cmdline::Refusal::kUsage);
}

TEST(CliArgumentsTest, HelpIsForTheCommandWhenOneIsGiven) {
  const Parse p = ParseLine({"dose", "--help"});
  ASSERT_TRUE(p.args.ok()) << p.args.status().ToString();
  EXPECT_TRUE(p.args->help);
  EXPECT_EQ(p.args->command, "dose");
  EXPECT_NE(UsageText("dose").find("--no-band"), std::string::npos);
  EXPECT_EQ(UsageText("dose").find("--scale-factor"), std::string::npos);
}

TEST(CliArgumentsTest, NumberArgumentAllowsSpacesAroundAFiniteNumber) {
  EXPECT_EQ(*NumberArgument("t", " 600 "), 600);
  EXPECT_EQ(NumberArgument("t", "nan").status().message(), "--t: 'nan' is not a number");
}

}  // namespace
}  // namespace ts::cli

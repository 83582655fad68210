// tunnelsight-server's --listen flag, parsed by the shared HOST:PORT parser (ts/proto/host_port.h)
// but reported in the server's own words.
#include "ts/server/flags.h"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace ts::server {
namespace {

Result<Flags> Parse(std::vector<std::string_view> args) { return ParseFlags(args); }

TEST(ServerFlagsTest, ListenTakesHostAndPort) {
  auto flags = Parse({"--db", "x.db", "--listen", "0.0.0.0:7421"});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_EQ(flags->host, "0.0.0.0");
  EXPECT_EQ(flags->port, 7421);
}

TEST(ServerFlagsTest, ListenTakesBracketedIpv6AndPortZero) {
  auto flags = Parse({"--db=x.db", "--listen=[::1]:0"});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_EQ(flags->host, "::1");
  EXPECT_EQ(flags->port, 0);
}

TEST(ServerFlagsTest, ListenDefaultsToLoopback) {
  auto flags = Parse({"--db", "x.db"});
  ASSERT_TRUE(flags.ok());
  EXPECT_EQ(flags->host, "127.0.0.1");
  EXPECT_EQ(flags->port, 7420);
}

TEST(ServerFlagsTest, MalformedListenIsNamedInTheServersWords) {
  for (const char* bad : {"7420", "127.0.0.1:", ":7420", "127.0.0.1:65536", "127.0.0.1:x", "::1:80", "[::1]"}) {
    auto flags = Parse({"--db", "x.db", "--listen", bad});
    ASSERT_FALSE(flags.ok()) << bad;
    EXPECT_EQ(flags.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(flags.status().message(), std::string("--listen: '") + bad + "' is not HOST:PORT");
  }
}

TEST(ServerFlagsTest, ALimitOutsideItsRangeIsABadValueNamingTheRange) {
  cmdline::Refusal refusal = cmdline::Refusal::kUsage;
  const std::vector<std::string_view> args = {"--db", "x.db", "--max-string-bytes", "8"};
  auto flags = ParseFlags(args, &refusal);
  ASSERT_FALSE(flags.ok());
  EXPECT_EQ(flags.status().message(), "--max-string-bytes: '8' is not a number from 16 to 67108864");
  EXPECT_EQ(refusal, cmdline::Refusal::kValue);
}

TEST(ServerFlagsTest, AnUnknownFlagOrAMissingDatabaseIsAUsageError) {
  for (const std::vector<std::string_view>& args :
       {std::vector<std::string_view>{"--db", "x.db", "--frobnicate"}, std::vector<std::string_view>{"--threads", "2"}}) {
    cmdline::Refusal refusal = cmdline::Refusal::kValue;
    auto flags = ParseFlags(args, &refusal);
    ASSERT_FALSE(flags.ok());
    EXPECT_EQ(refusal, cmdline::Refusal::kUsage) << flags.status().message();
  }
  EXPECT_EQ(Parse({"--threads", "2"}).status().message(), "--db FILE is required");
}

TEST(ServerFlagsTest, HelpNeedsNoDatabase) {
  auto flags = Parse({"--help"});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_TRUE(flags->help);
}

}  // namespace
}  // namespace ts::server

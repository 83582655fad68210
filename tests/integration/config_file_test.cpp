// tunnelsight-server's --config FILE (ts/server/config_file.h): the file's keys are the options
// without their dashes, the command line overrides them, and a bad file is named to its line.
#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "test_support.h"
#include "ts/server/flags.h"

namespace ts::server {
namespace {

using testing::TempDir;

class ConfigFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const auto file = dir_.path() / "server.toml";
    testing::WriteAll(file, text);
    return file.string();
  }
  Result<Flags> Parse(std::vector<std::string_view> args) { return ParseFlags(args); }
  TempDir dir_{"config-file"};
};

TEST_F(ConfigFileTest, TheFilesSettingsAreTheFlagsOfTheSameName) {
  const auto file = Write(
      "db = \"/var/lib/tunnelsight/tunnelsight.db\"\nlisten = \"0.0.0.0:7421\"\nthreads = 3\n"
      "require-read-token = true\ntokens = \"/etc/tunnelsight/tokens\"\nmax-string-bytes = 4096\n"
      "metrics = \"127.0.0.1:9420\"\n");
  auto flags = Parse({"--config", file});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_EQ(flags->db_file, "/var/lib/tunnelsight/tunnelsight.db");
  EXPECT_EQ(flags->host, "0.0.0.0");
  EXPECT_EQ(flags->port, 7421);
  EXPECT_EQ(flags->worker_threads, 3);
  EXPECT_TRUE(flags->require_read_token);
  EXPECT_EQ(flags->max_string_bytes, 4096u);
  EXPECT_EQ(flags->metrics_port, std::optional<std::uint16_t>(9420));
}

TEST_F(ConfigFileTest, TheCommandLineOverridesTheFileWhereverItStands) {
  const auto file = Write("db = \"/srv/a.db\"\nthreads = 3\nlisten = \"0.0.0.0:7421\"\n");
  auto flags = Parse({"--threads", "5", "--config=" + file, "--listen", "127.0.0.1:0"});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_EQ(flags->worker_threads, 5);
  EXPECT_EQ(flags->port, 0);
  EXPECT_EQ(flags->db_file, "/srv/a.db");
}

TEST_F(ConfigFileTest, RelativePathsInTheFileAreBesideIt) {
  const auto file = Write("db = \"data/x.db\"\ntokens = \"tokens\"\n");
  auto flags = Parse({"--config", file});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_EQ(flags->db_file, dir_.path() / "data/x.db");
  EXPECT_EQ(flags->tokens_file, dir_.path() / "tokens");
}

TEST_F(ConfigFileTest, ABadValueNamesTheFileLineAndKeyInTheOptionsWords) {
  const auto file = Write("db = \"x.db\"\n\nthreads = 0\n");
  auto flags = Parse({"--config", file});
  ASSERT_FALSE(flags.ok());
  EXPECT_EQ(flags.status().message(), "--config: " + file + ":3: threads: '0' is not a number from 1 to 256");
}

TEST_F(ConfigFileTest, AKeyThatIsNoOptionIsRefusedByName) {
  const auto file = Write("db = \"x.db\"\nthreadz = 2\n");
  auto flags = Parse({"--config", file});
  ASSERT_FALSE(flags.ok());
  EXPECT_EQ(flags.status().message().rfind("--config: " + file + ":2: threadz: not a setting", 0), 0u)
      << flags.status().message();
}

TEST_F(ConfigFileTest, TablesArraysAndMalformedTomlAreRefusedWithTheirLine) {
  auto table = Parse({"--config", Write("db = \"x.db\"\n[limits]\nmax-connections = 5\n")});
  ASSERT_FALSE(table.ok());
  EXPECT_NE(table.status().message().find(":2: limits: tables are not settings"), std::string::npos)
      << table.status().message();
  auto array = Parse({"--config", Write("listen = [\"a\", \"b\"]\n")});
  ASSERT_FALSE(array.ok());
  EXPECT_NE(array.status().message().find(":1: listen: a value of type array is not"), std::string::npos)
      << array.status().message();
  auto broken = Parse({"--config", Write("db = \"x.db\"\nthreads = = 2\n")});
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message().find("server.toml:2: "), std::string::npos) << broken.status().message();
}

TEST_F(ConfigFileTest, AMissingFileIsNamed) {
  auto flags = Parse({"--config", (dir_.path() / "none.toml").string()});
  ASSERT_FALSE(flags.ok());
  EXPECT_NE(flags.status().message().find("none.toml"), std::string::npos) << flags.status().message();
}

TEST_F(ConfigFileTest, TheDatabaseIsRequiredFromTheFileOrTheCommandLine) {
  const auto file = Write("threads = 2\n");
  cmdline::Refusal refusal = cmdline::Refusal::kValue;
  const std::vector<std::string_view> args{"--config", file};
  auto flags = ParseFlags(args, &refusal);
  ASSERT_FALSE(flags.ok());
  EXPECT_EQ(refusal, cmdline::Refusal::kUsage);
  EXPECT_TRUE(Parse({"--config", file, "--db", "y.db"}).ok());
}

TEST_F(ConfigFileTest, FalseLeavesAFlagOff) {
  auto flags = Parse({"--config", Write("db = \"x.db\"\ncreate-db = false\n")});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_FALSE(flags->create_db);
}

}  // namespace
}  // namespace ts::server

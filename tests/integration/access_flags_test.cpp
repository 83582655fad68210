// tunnelsight-server's --tokens and --require-read-token flags, and the access policy they load.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string_view>
#include <vector>

#include "ts/server/flags.h"
#include "ts/testing/temp_dir.h"

namespace ts::server {
namespace {

Result<Flags> Parse(std::vector<std::string_view> args) { return ParseFlags(args); }

TEST(AccessFlagsTest, TokensAndRequireReadTokenAreParsed) {
  auto flags = Parse({"--db", "x.db", "--tokens", "/etc/ts/tokens", "--require-read-token"});
  ASSERT_TRUE(flags.ok()) << flags.status().ToString();
  EXPECT_EQ(flags->tokens_file, "/etc/ts/tokens");
  EXPECT_TRUE(flags->require_read_token);
  auto eq = Parse({"--db=x.db", "--tokens=t"});
  ASSERT_TRUE(eq.ok());
  EXPECT_EQ(eq->tokens_file, "t");
  EXPECT_FALSE(eq->require_read_token);
}

TEST(AccessFlagsTest, WithoutFlagsThereAreNoTokensAndReadsAreFree) {
  auto flags = Parse({"--db", "x.db"});
  ASSERT_TRUE(flags.ok());
  auto policy = LoadAccessPolicy(*flags);
  ASSERT_TRUE(policy.ok());
  EXPECT_FALSE(policy->tokens.has_value());
  EXPECT_EQ(policy->Authenticate("")->role, auth::Role::kRead);
}

TEST(AccessFlagsTest, RequireReadTokenNeedsTokens) {
  auto flags = Parse({"--db", "x.db", "--require-read-token"});
  ASSERT_FALSE(flags.ok());
  EXPECT_EQ(flags.status().message(), "--require-read-token needs --tokens FILE (else nobody could read)");
  EXPECT_FALSE(Parse({"--db", "x.db", "--tokens", "t", "--require-read-token=yes"}).ok());
  EXPECT_FALSE(Parse({"--db", "x.db", "--tokens"}).ok());
}

TEST(AccessFlagsTest, PolicyLoadsTheTokenFile) {
  ::ts::testing::TempDir dir("access-flags");
  const std::string file = (dir.path() / "tokens").string();
  ::ts::testing::WriteAll(file, "write-token-0123456789abcdef write\n");
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  auto flags = Parse({"--db", "x.db", "--tokens", file, "--require-read-token"});
  ASSERT_TRUE(flags.ok());
  auto policy = LoadAccessPolicy(*flags);
  ASSERT_TRUE(policy.ok()) << policy.status().ToString();
  EXPECT_EQ(policy->Authenticate("write-token-0123456789abcdef")->role, auth::Role::kWrite);
  EXPECT_EQ(policy->Authenticate("")->role, auth::Role::kNone);
}

TEST(AccessFlagsTest, PolicyErrorsNameTheFlagAndTheFile) {
  ::ts::testing::TempDir dir("access-flags");
  const std::string file = (dir.path() / "tokens").string();
  ::ts::testing::WriteAll(file, "write-token-0123456789abcdef writer\n");
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  auto policy = LoadAccessPolicy(*Parse({"--db", "x.db", "--tokens", file}));
  ASSERT_FALSE(policy.ok());
  EXPECT_EQ(policy.status().message(), "--tokens: " + file + ":1: role: 'writer' is not a role (read, write or admin)");
  ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
  policy = LoadAccessPolicy(*Parse({"--db", "x.db", "--tokens", file}));
  ASSERT_FALSE(policy.ok());
  EXPECT_EQ(policy.status().code(), StatusCode::kPermissionDenied);
}

}  // namespace
}  // namespace ts::server

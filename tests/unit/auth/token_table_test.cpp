#include "ts/auth/token_table.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "ts/testing/temp_dir.h"

namespace ts::auth {
namespace {

namespace fs = std::filesystem;

const std::string kReader = "r3ad-0123456789abcdef";
const std::string kWriter = "wr1te-0123456789abcdef";
const std::string kAdmin = "adm1n-0123456789abcdef";

Result<TokenTable> ParseText(const std::string& text) { return TokenTable::Parse(text, "tokens.txt"); }

void ExpectInvalid(const std::string& text, const std::string& message) {
  auto table = ParseText(text);
  ASSERT_FALSE(table.ok()) << text;
  EXPECT_EQ(table.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(table.status().message(), message);
}

class TokenFileTest : public ::testing::Test {
 protected:
  fs::path Write(const std::string& text, unsigned mode) {
    const fs::path file = dir_.path() / "tokens";
    ::ts::testing::WriteAll(file, text);
    EXPECT_EQ(::chmod(file.c_str(), mode), 0);
    return file;
  }
  ::ts::testing::TempDir dir_{"auth"};
};

TEST(TokenTableTest, ParsesTokensRolesCommentsAndBlankLines) {
  auto table = ParseText("# who may do what\n\n" + kReader + " read\n  \t\n" + kWriter + "\twrite\r\n  # ops\n" +
                         kAdmin + "   admin");
  ASSERT_TRUE(table.ok()) << table.status().ToString();
  EXPECT_EQ(table->size(), 3u);
  EXPECT_EQ(table->Find(kReader)->role, Role::kRead);
  EXPECT_EQ(table->Find(kWriter)->role, Role::kWrite);
  EXPECT_EQ(table->Find(kAdmin)->role, Role::kAdmin);
}

TEST(TokenTableTest, TokenIdIsTheLineAndRevealsNothingOfTheToken) {
  auto table = ParseText("# header\n" + kReader + " read\n\n" + kWriter + " write\n");
  ASSERT_TRUE(table.ok());
  EXPECT_EQ(table->Find(kReader)->token_id, "line2");
  EXPECT_EQ(table->Find(kWriter)->token_id, "line4");
}

TEST(TokenTableTest, UnknownWrongAndEmptyTokensMatchNothing) {
  auto table = ParseText(kWriter + " write\n");
  ASSERT_TRUE(table.ok());
  EXPECT_FALSE(table->Find("").has_value());
  EXPECT_FALSE(table->Find(kReader).has_value());
  EXPECT_FALSE(table->Find(kWriter.substr(0, kWriter.size() - 1)).has_value());
  EXPECT_FALSE(table->Find(kWriter + "x").has_value());
  std::string last_byte_wrong = kWriter;
  last_byte_wrong.back() = 'X';
  EXPECT_FALSE(table->Find(last_byte_wrong).has_value());
  EXPECT_FALSE(table->Find(std::string(100'000, 'a')).has_value());
}

TEST(TokenTableTest, UnknownRoleNamesLineAndField) {
  ExpectInvalid("# c\n" + kReader + " read\n" + kWriter + " writer\n",
                "tokens.txt:3: role: 'writer' is not a role (read, write or admin)");
  ExpectInvalid(kReader + " none\n", "tokens.txt:1: role: 'none' is not a role (read, write or admin)");
}

TEST(TokenTableTest, WrongFieldCountNamesTheLine) {
  ExpectInvalid("\n" + kReader + "\n", "tokens.txt:2: expected 'TOKEN ROLE', found 1 field");
  ExpectInvalid(kReader + " read # reader\n", "tokens.txt:1: expected 'TOKEN ROLE', found 4 fields");
}

TEST(TokenTableTest, BadTokensAreRefusedWithoutQuotingThem) {
  ExpectInvalid("short read\n", "tokens.txt:1: token: too short (5 characters; at least 16)");
  ExpectInvalid(std::string(257, 'a') + " read\n", "tokens.txt:1: token: too long (at most 256 characters)");
  ExpectInvalid("abcdefgh#ijklmnopq read\n",
                "tokens.txt:1: token: holds a character other than printable ASCII (or '#')");
}

TEST(TokenTableTest, DuplicatedTokenNamesBothLines) {
  ExpectInvalid(kWriter + " write\n" + kReader + " read\n" + kWriter + " admin\n",
                "tokens.txt:3: token: the same token as on line1");
}

TEST(TokenTableTest, FileWithoutTokensIsRefused) {
  ExpectInvalid("# nothing yet\n\n", "tokens.txt: holds no token ('TOKEN ROLE' lines)");
}

TEST(TokenTableTest, ConstantTimeEqualsComparesWholeStrings) {
  EXPECT_TRUE(ConstantTimeEquals("abcdef", "abcdef"));
  EXPECT_FALSE(ConstantTimeEquals("abcdeg", "abcdef"));
  EXPECT_FALSE(ConstantTimeEquals("bbcdef", "abcdef"));
  EXPECT_FALSE(ConstantTimeEquals("abc", "abcdef"));
  EXPECT_FALSE(ConstantTimeEquals("abcdefabc", "abcdef"));
  EXPECT_FALSE(ConstantTimeEquals("", "abcdef"));
}

TEST_F(TokenFileTest, PrivateFileLoads) {
  auto table = TokenTable::Load(Write(kAdmin + " admin\n", 0600));
  ASSERT_TRUE(table.ok()) << table.status().ToString();
  EXPECT_EQ(table->Find(kAdmin)->role, Role::kAdmin);
}

TEST_F(TokenFileTest, FileOthersCanReadIsRefused) {
  const fs::path file = Write(kAdmin + " admin\n", 0644);
  auto table = TokenTable::Load(file);
  ASSERT_FALSE(table.ok());
  EXPECT_EQ(table.status().code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(table.status().message(), "token file '" + file.string() +
                                          "' is open to group or others (mode 0644); make it private: chmod 600 " +
                                          file.string());
}

TEST_F(TokenFileTest, FileTheGroupCanWriteIsRefused) {
  auto table = TokenTable::Load(Write(kAdmin + " admin\n", 0620));
  ASSERT_FALSE(table.ok());
  EXPECT_EQ(table.status().code(), StatusCode::kPermissionDenied);
  EXPECT_NE(table.status().message().find("mode 0620"), std::string::npos);
}

TEST_F(TokenFileTest, ErrorsNameTheFile) {
  const fs::path file = Write(kAdmin + " root\n", 0600);
  auto table = TokenTable::Load(file);
  ASSERT_FALSE(table.ok());
  EXPECT_EQ(table.status().message(), file.string() + ":1: role: 'root' is not a role (read, write or admin)");
}

TEST_F(TokenFileTest, MissingFileIsNotFound) {
  auto table = TokenTable::Load(dir_.path() / "absent");
  ASSERT_FALSE(table.ok());
  EXPECT_EQ(table.status().code(), StatusCode::kNotFound);
  EXPECT_NE(table.status().message().find("absent' does not exist"), std::string::npos);
}

TEST_F(TokenFileTest, DirectoryIsRefused) {
  ASSERT_EQ(::chmod(dir_.path().c_str(), 0700), 0);
  auto table = TokenTable::Load(dir_.path());
  ASSERT_FALSE(table.ok());
  EXPECT_NE(table.status().message().find("is not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace ts::auth

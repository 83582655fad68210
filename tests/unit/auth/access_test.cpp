#include "ts/auth/access.h"

#include <gtest/gtest.h>

namespace ts::auth {
namespace {

const std::string kReader = "r3ad-0123456789abcdef";
const std::string kWriter = "wr1te-0123456789abcdef";

AccessPolicy WithTokens(bool require_read_token) {
  AccessPolicy policy;
  auto table = TokenTable::Parse(kReader + " read\n" + kWriter + " write\n", "tokens");
  EXPECT_TRUE(table.ok());
  policy.tokens = std::move(*table);
  policy.require_read_token = require_read_token;
  return policy;
}

TEST(RoleTest, RolesAreOrdered) {
  EXPECT_TRUE(Allows(Role::kAdmin, Role::kWrite));
  EXPECT_TRUE(Allows(Role::kWrite, Role::kWrite));
  EXPECT_TRUE(Allows(Role::kWrite, Role::kRead));
  EXPECT_FALSE(Allows(Role::kRead, Role::kWrite));
  EXPECT_FALSE(Allows(Role::kWrite, Role::kAdmin));
  EXPECT_FALSE(Allows(Role::kNone, Role::kRead));
}

TEST(RoleTest, NamesRoundTrip) {
  for (Role r : {Role::kRead, Role::kWrite, Role::kAdmin}) EXPECT_EQ(ParseRole(RoleName(r)), r);
  EXPECT_EQ(RoleName(Role::kNone), "none");
  EXPECT_FALSE(ParseRole("none").has_value());
  EXPECT_FALSE(ParseRole("Write").has_value());
}

TEST(AccessTest, EachActionNeedsItsRole) {
  EXPECT_EQ(NeededRole(Action::kRead), Role::kRead);
  EXPECT_EQ(NeededRole(Action::kUpload), Role::kWrite);
  EXPECT_EQ(NeededRole(Action::kImport), Role::kWrite);
  EXPECT_EQ(NeededRole(Action::kDelete), Role::kWrite);
  EXPECT_EQ(NeededRole(Action::kRecordLive), Role::kWrite);
  EXPECT_EQ(NeededRole(Action::kReplace), Role::kAdmin);
}

TEST(AccessTest, RefusalSaysWhatIsNeededAndWhatIsHeld) {
  EXPECT_EQ(Refusal(Action::kDelete, Role::kRead).message(),
            "deleting needs a token with role write or admin; this connection has role read");
  EXPECT_EQ(Refusal(Action::kReplace, Role::kWrite).message(),
            "replacing an experiment needs a token with role admin; this connection has role write");
  EXPECT_EQ(Refusal(Action::kRead, Role::kNone).message(),
            "reading needs a token with role read, write or admin; this connection has no token");
  EXPECT_EQ(Refusal(Action::kUpload, Role::kRead).code(), StatusCode::kPermissionDenied);
}

TEST(AccessTest, NoTokenReadsUnlessReadTokensAreRequired) {
  EXPECT_EQ(AccessPolicy{}.Authenticate("")->role, Role::kRead);
  EXPECT_EQ(WithTokens(false).Authenticate("")->role, Role::kRead);
  EXPECT_EQ(WithTokens(true).Authenticate("")->role, Role::kNone);
  EXPECT_EQ(WithTokens(true).Authenticate("")->token_id, "");
}

TEST(AccessTest, ValidTokenGetsItsRoleAndId) {
  auto grant = WithTokens(true).Authenticate(kWriter);
  ASSERT_TRUE(grant.ok());
  EXPECT_EQ(grant->role, Role::kWrite);
  EXPECT_EQ(grant->token_id, "line2");
}

TEST(AccessTest, WrongTokenIsRefusedWithoutRepeatingIt) {
  auto grant = WithTokens(false).Authenticate("not-a-token-0123456789");
  ASSERT_FALSE(grant.ok());
  EXPECT_EQ(grant.status().code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(grant.status().message(), "the token is not valid on this server");
}

TEST(AccessTest, AnyTokenIsRefusedByAServerWithoutTokens) {
  auto grant = AccessPolicy{}.Authenticate(kWriter);
  ASSERT_FALSE(grant.ok());
  EXPECT_EQ(grant.status().code(), StatusCode::kPermissionDenied);
  EXPECT_NE(grant.status().message().find("without --tokens"), std::string::npos);
}

}  // namespace
}  // namespace ts::auth

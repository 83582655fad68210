#include <gtest/gtest.h>

#include "ts/client/client.h"

namespace ts::client {
namespace {

TEST(ParseHostPortTest, SplitsHostAndPort) {
  auto r = ParseHostPort("127.0.0.1:7420");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->first, "127.0.0.1");
  EXPECT_EQ(r->second, 7420);
}

TEST(ParseHostPortTest, AcceptsBracketedIpv6AndNames) {
  EXPECT_EQ(ParseHostPort("[::1]:80")->first, "::1");
  EXPECT_EQ(ParseHostPort("localhost:65535")->second, 65535);
}

TEST(ParseHostPortTest, RejectsMalformedTextNamingIt) {
  for (const char* bad : {"", "7420", "host:", ":7420", "host:65536", "host:12a", "host:-1", "::1:80"}) {
    auto r = ParseHostPort(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find(std::string("'") + bad + "'"), std::string::npos);
  }
}

}  // namespace
}  // namespace ts::client

#include "ts/proto/host_port.h"

#include <gtest/gtest.h>

#include "ts/client/client.h"

namespace ts::proto {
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

TEST(ParseHostPortTest, AcceptsPortZero) { EXPECT_EQ(ParseHostPort("127.0.0.1:0")->second, 0); }

TEST(ParseHostPortTest, RejectsMalformedTextNamingIt) {
  for (const char* bad : {"", "7420", "host:", ":7420", "host:65536", "host:12a", "host:-1", "::1:80", "[::1]",
                          "[::1]80", "[]:80", "host:000080"}) {
    auto r = ParseHostPort(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find(std::string("'") + bad + "'"), std::string::npos);
  }
}

TEST(ParseHostPortTest, ClientLibraryParsesTheSameWay) {
  auto r = client::ParseHostPort("[fe80::1]:7420");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->first, "fe80::1");
  EXPECT_EQ(r->second, 7420);
  EXPECT_EQ(client::ParseHostPort("::1:80").status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ts::proto

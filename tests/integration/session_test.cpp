// The session's protocol rules, spoken by hand over a raw socket to the in-process server.
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <set>

#include "test_support.h"
#include "ts/proto/envelope.h"

namespace ts::testing {
namespace {

namespace v1 = ::tunnelsight::v1;
using namespace std::chrono_literals;

v1::Envelope ListRequest(std::uint64_t id) {
  v1::Envelope e;
  e.set_request_id(id);
  e.mutable_list_experiments_request();
  return e;
}

class SessionTest : public ::testing::Test {
 protected:
  void StartServer(const std::function<void(server::ServerConfig&)>& tweak = {}) {
    std::string error;
    server_ = TestServer::Start(&error, tweak);
    ASSERT_NE(server_, nullptr) << error;
  }
  void SetUp() override { StartServer(); }
  std::unique_ptr<TestServer> server_;
};

TEST_F(SessionTest, WrongProtocolVersionGetsAnErrorNamingBothVersionsThenClose) {
  RawConnection c(server_->port());
  auto reply = c.Greet(99);
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->request_id(), 1000u);
  EXPECT_EQ(reply->error().field(), "protocol_version");
  EXPECT_NE(reply->error().message().find("protocol version 99"), std::string::npos) << reply->error().message();
  EXPECT_NE(reply->error().message().find("version 1"), std::string::npos) << reply->error().message();
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(SessionTest, RequestBeforeHelloGetsAnErrorThenClose) {
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Send(ListRequest(5)));
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->request_id(), 5u);
  EXPECT_NE(reply->error().message().find("first message must be hello"), std::string::npos);
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(SessionTest, HelloThenRequestsAreAnswered) {
  RawConnection c(server_->port());
  auto hello = c.Greet();
  ASSERT_TRUE(hello && hello->has_hello_reply());
  EXPECT_EQ(hello->hello_reply().protocol_version(), proto::kProtocolVersion);
  ASSERT_TRUE(c.Send(ListRequest(6)));
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_list_experiments_reply());
  EXPECT_EQ(reply->request_id(), 6u);
}

TEST_F(SessionTest, ASecondHelloIsAnErrorButTheConnectionStays) {
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Greet());
  auto again = c.Greet();
  ASSERT_TRUE(again && again->has_error());
  EXPECT_EQ(again->error().field(), "hello");
  ASSERT_TRUE(c.Send(ListRequest(7)));
  auto reply = c.Receive();
  EXPECT_TRUE(reply && reply->has_list_experiments_reply());
}

TEST_F(SessionTest, ZeroLengthFrameGetsAnErrorThenClose) {
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Greet());
  ASSERT_TRUE(c.SendBytes(std::string(4, '\0')));
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->request_id(), 0u);
  EXPECT_NE(reply->error().message().find("zero-length"), std::string::npos);
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(SessionTest, OversizeFrameIsRefusedFromItsHeader) {
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Greet());
  ASSERT_TRUE(c.SendBytes(proto::EncodeLength(proto::kMaxMessageBytes + 1)));
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_RESOURCE_EXHAUSTED);
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(SessionTest, GarbagePayloadGetsAnErrorThenClose) {
  RawConnection c(server_->port());
  const std::string garbage(11, '\xff');
  ASSERT_TRUE(c.SendBytes(proto::EncodeLength(garbage.size()) + garbage));
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_INVALID_ARGUMENT);
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(SessionTest, PipelinedRequestsBeyondTheQueueLimitAreAllAnswered) {
  server_.reset();
  StartServer([](server::ServerConfig& c) { c.session.send_queue_limit = 4; });
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Greet());
  std::string burst;
  for (std::uint64_t id = 1; id <= 100; ++id) burst += proto::EncodeFrame(ListRequest(id)).value();
  ASSERT_TRUE(c.SendBytes(burst));
  std::set<std::uint64_t> ids;
  for (int i = 0; i < 100; ++i) {
    auto reply = c.Receive();
    ASSERT_TRUE(reply && reply->has_list_experiments_reply()) << "reply " << i;
    ids.insert(reply->request_id());
  }
  EXPECT_EQ(ids.size(), 100u);
  EXPECT_EQ(*ids.begin(), 1u);
  EXPECT_EQ(*ids.rbegin(), 100u);
}

TEST_F(SessionTest, HalfClosedClientStillGetsItsReplies) {
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Greet());
  ASSERT_TRUE(c.Send(ListRequest(8)));
  ASSERT_TRUE(c.Send(ListRequest(9)));
  ASSERT_TRUE(c.Shutdown());
  auto a = c.Receive();
  auto b = c.Receive();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->request_id() + b->request_id(), 17u);
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(SessionTest, SilentClientGetsAHandshakeTimeoutError) {
  server_.reset();
  StartServer([](server::ServerConfig& c) { c.session.handshake_timeout = 200ms; });
  RawConnection c(server_->port());
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_NE(reply->error().message().find("no hello within 200 ms"), std::string::npos) << reply->error().message();
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(SessionTest, IdleConnectionIsClosedWithAnError) {
  server_.reset();
  StartServer([](server::ServerConfig& c) { c.session.idle_timeout = 300ms; });
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Greet());
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_UNAVAILABLE);
  EXPECT_NE(reply->error().message().find("idle"), std::string::npos);
  EXPECT_TRUE(c.ClosedByPeer());
}

}  // namespace
}  // namespace ts::testing

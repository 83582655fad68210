// WebSocket sessions (issue 21): /ws on the --http listener is the TCP protocol with one binary
// message per Envelope: the same Hello, tokens, limits and requests, scenes streaming keyframes, and
// the same error replies (never a silent close) for what a client gets wrong.
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "../test_support.h"
#include "ts/testing/certificate.h"
#include "ts/transport/tls_context.h"
#include "web_client.h"

namespace ts::testing {
namespace {

constexpr const char* kExperiment = "memorial-615b";

// A server with --http on a free loopback port; `tweak` may adjust the config further.
std::unique_ptr<TestServer> WebServer(const std::function<void(server::ServerConfig&)>& tweak = {}) {
  std::string error;
  auto server = TestServer::Start(&error, [&](server::ServerConfig& c) {
    c.http = server::ServerConfig::Endpoint{"127.0.0.1", 0};
    if (tweak) tweak(c);
  });
  EXPECT_TRUE(server) << error;
  return server;
}

std::uint16_t HttpPort(TestServer& s) {
  const std::string address = s.server().http_address();
  return static_cast<std::uint16_t>(std::stoi(address.substr(address.rfind(':') + 1)));
}

v1::Envelope ListRequest(std::uint64_t id) {
  v1::Envelope e;
  e.set_request_id(id);
  e.mutable_list_experiments_request();
  return e;
}

TEST(WebSocketTest, HelloThenListExperiments) {
  auto server = WebServer();
  ASSERT_TRUE(server);
  WebSocketClient ws(HttpPort(*server));
  ASSERT_TRUE(ws.connected()) << ws.error();
  auto hello = ws.Greet();
  ASSERT_TRUE(hello && hello->has_hello_reply());
  EXPECT_EQ(hello->hello_reply().role(), "read");
  ASSERT_TRUE(ws.Send(ListRequest(2)));
  auto list = ws.Receive();
  ASSERT_TRUE(list && list->has_list_experiments_reply());
  EXPECT_EQ(list->request_id(), 2u);
  ASSERT_EQ(list->list_experiments_reply().experiments_size(), 1);
  EXPECT_EQ(list->list_experiments_reply().experiments(0).name(), kExperiment);
}

TEST(WebSocketTest, APageOfAnotherSiteIsRefusedItsOwnPageIsNot) {
  auto server = WebServer();
  ASSERT_TRUE(server);
  const std::uint16_t port = HttpPort(*server);
  EXPECT_FALSE(WebSocketClient(port, "", "/ws", "http://elsewhere.example").connected());
  WebSocketClient own(port, "", "/ws", "http://127.0.0.1:" + std::to_string(port));
  ASSERT_TRUE(own.connected()) << own.error();
  EXPECT_TRUE(own.Greet());
}

TEST(WebSocketTest, TokenRefusalIsTheSameErrorAsOverTcp) {
  auto server = WebServer([](server::ServerConfig& c) {
    c.session.authenticate = [](std::string_view token) -> Result<auth::Grant> {
      if (token.empty()) return Status::PermissionDenied("this server requires a token of role read");
      return auth::Grant{auth::Role::kRead, "line1"};
    };
  });
  ASSERT_TRUE(server);
  RawConnection tcp(server->port());
  auto over_tcp = tcp.Greet();
  WebSocketClient ws(HttpPort(*server));
  auto over_ws = ws.Greet();
  ASSERT_TRUE(over_tcp && over_tcp->has_error());
  ASSERT_TRUE(over_ws && over_ws->has_error());
  EXPECT_EQ(over_ws->error().code(), over_tcp->error().code());
  EXPECT_EQ(over_ws->error().message(), over_tcp->error().message());
  EXPECT_EQ(over_ws->error().field(), "token");
  EXPECT_TRUE(ws.Closed());
}

// The server's answer to what `send` sends after the Hello, and whether it then closed the WebSocket.
struct Answer {
  std::optional<v1::Envelope> reply;
  bool closed = false;
};
Answer AnswerTo(const std::function<bool(WebSocketClient&)>& send,
                const std::function<void(server::ServerConfig&)>& tweak = {}) {
  auto server = WebServer(tweak);
  if (!server) return {};
  WebSocketClient ws(HttpPort(*server));
  if (!ws.Greet() || !send(ws)) return {};
  Answer answer{ws.Receive()};
  answer.closed = ws.Closed();
  return answer;
}

TEST(WebSocketTest, GarbageMessageGetsAnErrorReplyThenTheClose) {
  const Answer a = AnswerTo([](WebSocketClient& ws) { return ws.SendBinary("\xff\xff\xff\xff not an envelope"); });
  ASSERT_TRUE(a.reply && a.reply->has_error());
  EXPECT_NE(a.reply->error().message().find("not a valid tunnelsight.v1.Envelope"), std::string::npos)
      << a.reply->error().message();
  EXPECT_TRUE(a.closed);
}

TEST(WebSocketTest, TextMessageGetsAnErrorReplyThenTheClose) {
  const Answer a = AnswerTo([](WebSocketClient& ws) { return ws.SendText("{\"list_experiments_request\": {}}"); });
  ASSERT_TRUE(a.reply && a.reply->has_error());
  EXPECT_EQ(a.reply->error().code(), v1::ERROR_CODE_INVALID_ARGUMENT);
  EXPECT_NE(a.reply->error().message().find("text message"), std::string::npos) << a.reply->error().message();
  EXPECT_TRUE(a.closed);
}

TEST(WebSocketTest, MessageOverTheLimitIsRefused) {
  const Answer a = AnswerTo([](WebSocketClient& ws) { return ws.SendBinary(std::string(10000, 'x')); },
                            [](server::ServerConfig& c) { c.session.max_message_bytes = 4096; });
  ASSERT_TRUE(a.reply && a.reply->has_error());
  EXPECT_EQ(a.reply->error().code(), v1::ERROR_CODE_RESOURCE_EXHAUSTED);
  EXPECT_NE(a.reply->error().message().find("limit of 4096 bytes"), std::string::npos) << a.reply->error().message();
}

TEST(WebSocketTest, ConnectionLimitCountsTcpAndWebSocketTogether) {
  auto server = WebServer([](server::ServerConfig& c) { c.session.max_connections = 1; });
  ASSERT_TRUE(server);
  RawConnection tcp(server->port());
  ASSERT_TRUE(tcp.Greet());
  WebSocketClient ws(HttpPort(*server));
  auto refused = ws.Receive();
  ASSERT_TRUE(refused && refused->has_error());
  EXPECT_NE(refused->error().message().find("--max-connections"), std::string::npos) << refused->error().message();
}

TEST(WebSocketTest, ShutdownClosesAnIdleWebSocket) {
  auto server = WebServer();
  ASSERT_TRUE(server);
  WebSocketClient ws(HttpPort(*server));
  ASSERT_TRUE(ws.Greet());
  std::thread stop([&] { server->server().Shutdown(); });
  EXPECT_TRUE(ws.Closed());  // a close frame while the session's read was pending
  stop.join();
}

TEST(WebSocketTest, SceneStreamsKeyframes) {
  auto server = WebServer();
  ASSERT_TRUE(server);
  WebSocketClient ws(HttpPort(*server));
  ASSERT_TRUE(ws.Greet());
  v1::Envelope open;
  open.set_request_id(2);
  auto* spec = open.mutable_open_scene_request()->mutable_spec();
  spec->set_experiment(kExperiment);
  spec->add_fields("temperature");
  spec->set_nx(8);
  spec->set_ny(2);
  spec->set_nz(2);
  open.mutable_open_scene_request()->set_time_s(600);
  ASSERT_TRUE(ws.Send(open));
  bool opened = false;
  int keyframes = 0;
  while (auto message = ws.Receive()) {
    if (message->has_error()) FAIL() << message->error().message();
    opened = opened || message->has_open_scene_reply();
    if (message->has_keyframe()) ++keyframes;
    if (opened && keyframes >= 2) break;
  }
  EXPECT_TRUE(opened);
  EXPECT_GE(keyframes, 2);
}

TEST(WebSocketTest, SecureWebSocketWhenTheServerHasACertificate) {
  TempDir dir("wss");
  auto cert = MakeCertificate(dir.path(), "server");
  ASSERT_TRUE(cert);
  auto context = transport::ServerTlsContext(cert->cert, cert->key);
  ASSERT_TRUE(context.ok()) << context.status().ToString();
  auto server = WebServer([&](server::ServerConfig& c) { c.session.tls = *context; });
  ASSERT_TRUE(server);
  WebSocketClient ws(HttpPort(*server), cert->cert.string());
  ASSERT_TRUE(ws.connected()) << ws.error();
  auto hello = ws.Greet();
  ASSERT_TRUE(hello && hello->has_hello_reply());
  ASSERT_TRUE(ws.Send(ListRequest(2)));
  auto list = ws.Receive();
  ASSERT_TRUE(list && list->has_list_experiments_reply());
  EXPECT_EQ(HttpRequest(HttpPort(*server), "GET", "/").status, 400);  // plain HTTP on the TLS port
}

}  // namespace
}  // namespace ts::testing

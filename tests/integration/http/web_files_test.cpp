// The page's files on --http (GET and HEAD, types by extension, index.html for "/", caching, nothing
// outside the root) and GET /metrics on --metrics, against the real server on loopback.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../test_support.h"
#include "ts/net/asio.h"
#include "ts/testing/child_process.h"
#include "web_client.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::uint16_t PortOf(const std::string& address) {
  return static_cast<std::uint16_t>(std::stoi(address.substr(address.rfind(':') + 1)));
}

class WebFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Write(root_ / "index.html", "<!doctype html><title>tunnelsight</title>");
    Write(root_ / "app.js", "console.log('hi');");
    Write(root_ / "style.css", "body{}");
    Write(root_ / "assets/viewer.3f9c2a1b.wasm", "\0asm");
    Write(dir_.path() / "secret.txt", "not for the web");
    fs::create_symlink(dir_.path() / "secret.txt", root_ / "leak.txt");
    std::string error;
    server_ = TestServer::Start(&error, [&](server::ServerConfig& c) {
      c.http = server::ServerConfig::Endpoint{"127.0.0.1", 0};
      c.web_root = root_;
      c.metrics = server::ServerConfig::Endpoint{"127.0.0.1", 0};
    });
    ASSERT_TRUE(server_) << error;
    port_ = PortOf(server_->server().http_address());
  }

  TempDir dir_{"web"};
  fs::path root_ = dir_.path() / "web";
  std::unique_ptr<TestServer> server_;
  std::uint16_t port_ = 0;
};

TEST_F(WebFilesTest, RootServesIndexHtmlUncached) {
  const HttpReply r = HttpRequest(port_, "GET", "/");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(r.cache_control, "no-cache");
  EXPECT_EQ(r.body, "<!doctype html><title>tunnelsight</title>");
}

TEST_F(WebFilesTest, TypesFollowTheExtension) {
  EXPECT_EQ(HttpRequest(port_, "GET", "/app.js").content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(HttpRequest(port_, "GET", "/style.css?v=2").content_type, "text/css; charset=utf-8");
  const HttpReply wasm = HttpRequest(port_, "GET", "/assets/viewer.3f9c2a1b.wasm");
  EXPECT_EQ(wasm.content_type, "application/wasm");
  EXPECT_EQ(wasm.cache_control, "public, max-age=31536000, immutable");
}

TEST_F(WebFilesTest, HeadSaysTheLengthWithoutTheBody) {
  const HttpReply r = HttpRequest(port_, "HEAD", "/app.js");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_length, "18");
  EXPECT_EQ(r.body, "");
}

TEST_F(WebFilesTest, MissingFileIs404AndOtherMethods405) {
  EXPECT_EQ(HttpRequest(port_, "GET", "/nothing.js").status, 404);
  EXPECT_EQ(HttpRequest(port_, "POST", "/index.html").status, 405);
}

TEST_F(WebFilesTest, NothingOutsideTheRootIsServed) {
  EXPECT_EQ(HttpRequest(port_, "GET", "/../secret.txt").status, 403);
  EXPECT_EQ(HttpRequest(port_, "GET", "/assets/%2e%2e/%2e%2e/secret.txt").status, 403);
  const HttpReply link = HttpRequest(port_, "GET", "/leak.txt");
  EXPECT_EQ(link.status, 403);
  EXPECT_EQ(link.body.find("not for the web"), std::string::npos);
}

TEST_F(WebFilesTest, MetricsListenerServesPrometheusText) {
  const HttpReply r = HttpRequest(PortOf(server_->server().metrics_address()), "GET", "/metrics");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type.rfind("text/plain; version=0.0.4", 0), 0u) << r.content_type;
  EXPECT_NE(r.body.find("tunnelsight_"), std::string::npos);
  EXPECT_EQ(HttpRequest(PortOf(server_->server().metrics_address()), "GET", "/").status, 404);
}

TEST(WebRootTest, MissingDefaultRootAnswers404WithAHint) {
  std::string error;
  auto server = TestServer::Start(&error, [](server::ServerConfig& c) {
    c.http = server::ServerConfig::Endpoint{"127.0.0.1", 0};
  });
  ASSERT_TRUE(server) << error;
  const HttpReply r = HttpRequest(PortOf(server->server().http_address()), "GET", "/");
  EXPECT_EQ(r.status, 404);
  EXPECT_NE(r.body.find("--web-root"), std::string::npos) << r.body;
}

// Idle page connections are bounded by --max-connections: the one beyond is told 503 and closed,
// and one is served again once another closed.
TEST(WebRootTest, ConnectionsBeyondTheLimitGet503AndTheRestAreServed) {
  std::string error;
  auto server = TestServer::Start(&error, [](server::ServerConfig& c) {
    c.http = server::ServerConfig::Endpoint{"127.0.0.1", 0};
    c.session.max_connections = 2;
  });
  ASSERT_TRUE(server) << error;
  const auto port = PortOf(server->server().http_address());
  boost::asio::io_context io;
  std::vector<boost::asio::ip::tcp::socket> idle;
  for (int i = 0; i < 2; ++i) {
    idle.emplace_back(io);
    idle.back().connect({boost::asio::ip::make_address("127.0.0.1"), port});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // both accepted
  const HttpReply refused = HttpRequest(port, "GET", "/");
  EXPECT_EQ(refused.status, 503);
  EXPECT_NE(refused.body.find("--max-connections"), std::string::npos) << refused.body;
  idle.front().close();
  HttpReply served;
  for (int i = 0; i < 50 && served.status != 404; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    served = HttpRequest(port, "GET", "/");
  }
  EXPECT_EQ(served.status, 404);  // no page in this test: the answer itself shows it was served
}

// The "tunnelsight-server --http 127.0.0.1:8080 serves the page": the real binary, run from
// its build folder (no install beside it), serves the page ts_web built into web/dist.
TEST(WebRootTest, TheBuiltServerServesTheBuiltPageWithoutAWebRoot) {
  if (!std::filesystem::exists(std::filesystem::path(TS_WEB_DIST) / "index.html"))
    GTEST_SKIP() << "no page built (ts_web needs node and npm): " << TS_WEB_DIST;
  TempDir dir("web-built-root");
  ASSERT_TRUE(MakeSampleDatabase(dir.path() / "x.db").ok());
  auto server = StartServer(TS_SERVER_BIN, {"--db", (dir.path() / "x.db").string(), "--http", "127.0.0.1:0"},
                            dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  std::string log;
  for (int i = 0; i < 100 && log.find("http on 127.0.0.1:") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    log = ReadAll(dir.path() / "stderr.txt");
  }
  const auto at = log.find("http on 127.0.0.1:");
  ASSERT_NE(at, std::string::npos) << log;
  const auto port = static_cast<std::uint16_t>(std::stoi(log.substr(at + 18)));
  const HttpReply page = HttpRequest(port, "GET", "/");
  EXPECT_EQ(page.status, 200) << page.body;
  EXPECT_NE(page.body.find("<html"), std::string::npos) << page.body.substr(0, 200);
}

TEST(WebRootTest, MissingWebRootGivenIsAStartError) {
  std::string error;
  auto server = TestServer::Start(&error, [](server::ServerConfig& c) {
    c.http = server::ServerConfig::Endpoint{"127.0.0.1", 0};
    c.web_root = "/nonexistent/tunnelsight-web";
  });
  EXPECT_FALSE(server);
  EXPECT_NE(error.find("--web-root"), std::string::npos) << error;
}

}  // namespace
}  // namespace ts::testing

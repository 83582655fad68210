// The reverse proxy of docs/web-serving.md, for real: nginx on loopback in front of --http, its
// `location /ws` passing the upgrade on (HTTP/1.1, Upgrade and Connection headers). Skipped when
// nginx is not installed (it is not among deploy/packages.txt).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../test_support.h"
#include "ts/net/asio.h"
#include "web_client.h"

extern char** environ;

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

std::string FindNginx() {
  for (const char* candidate : {"/usr/sbin/nginx", "/usr/bin/nginx", "/usr/local/sbin/nginx"}) {
    if (::access(candidate, X_OK) == 0) return candidate;
  }
  return "";
}

std::uint16_t FreePort() {
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor a(io, boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  return a.local_endpoint().port();
}

// The docs' nginx configuration, plain, on 127.0.0.1:`port`, in front of 127.0.0.1:`upstream`.
std::string Config(const fs::path& dir, std::uint16_t port, std::uint16_t upstream) {
  const std::string d = dir.string();
  const std::string to = "http://127.0.0.1:" + std::to_string(upstream);
  return "daemon off;\nmaster_process off;\npid " + d + "/nginx.pid;\nerror_log " + d + "/error.log;\n" +
         "events {}\nhttp {\n  access_log off;\n  client_body_temp_path " + d + "/body;\n  proxy_temp_path " + d +
         "/proxy;\n  fastcgi_temp_path " + d + "/fastcgi;\n  uwsgi_temp_path " + d + "/uwsgi;\n  scgi_temp_path " + d +
         "/scgi;\n  map $http_upgrade $connection_upgrade { default upgrade; '' close; }\n" +
         "  server {\n    listen 127.0.0.1:" + std::to_string(port) + ";\n" + "    location /ws {\n      proxy_pass " +
         to + ";\n      proxy_http_version 1.1;\n" +
         "      proxy_set_header Upgrade $http_upgrade;\n      proxy_set_header Connection $connection_upgrade;\n" +
         "      proxy_set_header Host $http_host;\n      proxy_read_timeout 600s;\n      proxy_send_timeout 600s;\n" +
         "      proxy_buffering off;\n    }\n" + "    location / {\n      proxy_pass " + to +
         ";\n      proxy_http_version 1.1;\n      proxy_set_header Host $http_host;\n    }\n  }\n}\n";
}

class NginxProxyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string nginx = FindNginx();
    if (nginx.empty()) GTEST_SKIP() << "nginx is not installed";
    std::ofstream(dir_.path() / "index.html") << "<!doctype html><title>tunnelsight</title>";
    std::string error;
    server_ = TestServer::Start(&error, [&](server::ServerConfig& c) {
      c.http = server::ServerConfig::Endpoint{"127.0.0.1", 0};
      c.web_root = dir_.path();
    });
    ASSERT_TRUE(server_) << error;
    const std::string http = server_->server().http_address();
    const auto upstream = static_cast<std::uint16_t>(std::stoi(http.substr(http.rfind(':') + 1)));
    port_ = FreePort();
    const fs::path conf = dir_.path() / "nginx.conf";
    std::ofstream(conf) << Config(dir_.path(), port_, upstream);
    std::vector<std::string> args{nginx,         "-p", dir_.path().string() + "/",          "-c",
                                  conf.string(), "-e", (dir_.path() / "error.log").string()};
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ASSERT_EQ(::posix_spawn(&pid_, nginx.c_str(), nullptr, nullptr, argv.data(), environ), 0);
    // Up once it answers (at most 5 s).
    for (int i = 0; i < 100 && HttpRequest(port_, "GET", "/").status == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  TempDir dir_{"nginx"};
  std::unique_ptr<TestServer> server_;
  std::uint16_t port_ = 0;
  pid_t pid_ = -1;
};

TEST_F(NginxProxyTest, PageAndWebSocketThroughTheProxy) {
  const HttpReply page = HttpRequest(port_, "GET", "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  WebSocketClient ws(port_, "", "/ws", "http://127.0.0.1:" + std::to_string(port_));  // as the page would
  ASSERT_TRUE(ws.connected()) << ws.error();
  auto hello = ws.Greet();
  ASSERT_TRUE(hello && hello->has_hello_reply());
  v1::Envelope list;
  list.set_request_id(2);
  list.mutable_list_experiments_request();
  ASSERT_TRUE(ws.Send(list));
  auto reply = ws.Receive();
  ASSERT_TRUE(reply && reply->has_list_experiments_reply());
  EXPECT_EQ(reply->list_experiments_reply().experiments_size(), 1);
}

}  // namespace
}  // namespace ts::testing

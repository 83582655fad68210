// `tunnelsight status` against the real tunnelsight-server after a known set of commands: the
// requests by kind and outcome it prints, as text and as --json.
#include <gtest/gtest.h>

#include <memory>

#include "cli_process.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

class StatusCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto server =
        StartServer(TS_SERVER_BIN, {"--db", (dir_.path() / "empty.db").string(), "--create-db", "--threads", "2"},
                    dir_.path() / "server-stderr");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::make_unique<ServerChild>(std::move(*server));
  }
  CliOutcome Remote(std::vector<std::string> args) {
    args.insert(args.begin(), {"--server", server_->Address()});
    return RunCli(args, dir_.path());
  }

  TempDir dir_{"status-cli"};
  std::unique_ptr<ServerChild> server_;
};

TEST_F(StatusCliTest, CountsTheCommandsAskedBeforeByKindAndOutcome) {
  for (int i = 0; i < 3; ++i) ASSERT_EQ(Remote({"list"}).exit_code, 0);
  const CliOutcome missing = Remote({"info", "no-such-experiment"});
  ASSERT_EQ(missing.exit_code, 1) << missing.out;

  const CliOutcome json = Remote({"status", "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(json.err, "");
  EXPECT_EQ(json.out.rfind("{\"server_version\":\"tunnelsight-server/", 0), 0u) << json.out;
  EXPECT_NE(json.out.find("\"connections\":1,\"sessions\":0,\"scenes\":0,\"experiments\":0,\"live_experiments\":0,"),
            std::string::npos)
      << json.out;
  EXPECT_NE(json.out.find("{\"kind\":\"list_experiments\",\"outcome\":\"ok\",\"count\":3,"), std::string::npos)
      << json.out;
  EXPECT_NE(json.out.find("{\"kind\":\"get_metadata\",\"outcome\":\"not_found\",\"count\":1,"), std::string::npos)
      << json.out;

  const CliOutcome text = Remote({"status"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("experiments  0 (0 live)\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nKIND "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nlist_experiments         ok                            3 "), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("\nserver_status            ok                            1 "), std::string::npos)
      << text.out;  // the --json run's
}

}  // namespace
}  // namespace ts::testing

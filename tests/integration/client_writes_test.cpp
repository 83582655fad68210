// The client library's writes against the real tunnelsight-server started with --tokens: the role
// each token gets in the handshake, a wrong token refused there, uploads with progress, an upload
// finished on another connection of the same token (and unknown to other tokens), and a deleted
// experiment no longer served from the server's caches.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "ts/client/client.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

const std::string kReadToken = "read-token-0123456789abcdef";
const std::string kWriteToken = "write-token-0123456789abcdef";
const std::string kOtherWriteToken = "other-write-token-0123456789";
const std::string kAdminToken = "admin-token-0123456789abcdef";

fs::path Sample() { return fs::path(TS_SAMPLES_DIR) / "memorial-615b"; }

class ClientWritesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path db = dir_.path() / "experiments.db";
    ASSERT_TRUE(store::ExperimentStore::Open(db).ok());
    const fs::path tokens = dir_.path() / "tokens";
    WriteAll(tokens, kReadToken + " read\n" + kWriteToken + " write\n" + kOtherWriteToken + " write\n" + kAdminToken +
                         " admin\n");
    ASSERT_EQ(::chmod(tokens.c_str(), 0600), 0);
    args_ = {"--db", db.string(), "--threads", "2", "--tokens", tokens.string()};
  }

  void Start(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = args_;
    args.insert(args.end(), extra.begin(), extra.end());
    auto server = StartServer(TS_SERVER_BIN, args, dir_.path() / "server-stderr");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::make_unique<ServerChild>(std::move(*server));
  }

  Result<std::unique_ptr<client::Client>> Connect(const std::string& token) {
    client::ConnectOptions options;
    options.token = token;
    options.client_name = "client-writes-test";
    return client::Client::Connect("127.0.0.1", server_->port, options);
  }
  std::unique_ptr<client::Client> MustConnect(const std::string& token) {
    auto c = Connect(token);
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    return c.ok() ? std::move(c).value() : nullptr;
  }

  TempDir dir_{"client-writes"};
  std::vector<std::string> args_;
  std::unique_ptr<ServerChild> server_;
};

TEST_F(ClientWritesTest, HandshakeReportsEachTokensRole) {
  Start();
  EXPECT_EQ(MustConnect("")->role(), "read");
  EXPECT_EQ(MustConnect(kReadToken)->role(), "read");
  EXPECT_EQ(MustConnect(kWriteToken)->role(), "write");
  EXPECT_EQ(MustConnect(kAdminToken)->role(), "admin");
}

TEST_F(ClientWritesTest, WrongTokenIsRefusedAtConnect) {
  Start();
  auto c = Connect("wrong-token-0123456789abcdef");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(c.status().message(), "the token is not valid on this server");
}

TEST_F(ClientWritesTest, RequiredReadTokenLeavesATokenlessConnectionNothing) {
  Start({"--require-read-token"});
  auto anonymous = MustConnect("");
  EXPECT_EQ(anonymous->role(), "none");
  auto list = anonymous->ListExperiments();
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.status().code(), StatusCode::kPermissionDenied);
  EXPECT_TRUE(MustConnect(kReadToken)->ListExperiments().ok());
}

TEST_F(ClientWritesTest, ImportBundleReportsProgressUpToTheTotal) {
  Start();
  std::uint64_t expected_total = 0;
  for (const auto& f : fs::directory_iterator(Sample())) expected_total += fs::file_size(f.path());
  std::vector<std::pair<std::uint64_t, std::uint64_t>> calls;
  auto c = MustConnect(kWriteToken);
  auto imported =
      c->ImportBundle(Sample(), false, [&](std::uint64_t sent, std::uint64_t total) { calls.emplace_back(sent, total); });
  ASSERT_TRUE(imported.ok()) << imported.status().ToString();
  EXPECT_EQ(imported->experiment.name, "memorial-615b");
  EXPECT_EQ(imported->experiment.sensor_count, 214);
  ASSERT_GE(calls.size(), 2u);
  EXPECT_EQ(calls.front().first, 0u);
  EXPECT_EQ(calls.back().first, expected_total);
  for (std::size_t i = 1; i < calls.size(); ++i) {
    EXPECT_GE(calls[i].first, calls[i - 1].first);
    EXPECT_EQ(calls[i].second, expected_total);
  }
  auto list = MustConnect("")->ListExperiments();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ(list->front().name, "memorial-615b");
}

TEST_F(ClientWritesTest, UploadIsFinishedOnAnotherConnectionOfTheSameTokenOnly) {
  Start();
  auto id = MustConnect(kWriteToken)->UploadBundle(Sample());
  ASSERT_TRUE(id.ok()) << id.status().ToString();
  auto stranger = MustConnect(kOtherWriteToken)->Import(*id, false);
  ASSERT_FALSE(stranger.ok());
  EXPECT_EQ(stranger.status().code(), StatusCode::kNotFound);
  auto imported = MustConnect(kWriteToken)->Import(*id, false);
  EXPECT_TRUE(imported.ok()) << imported.status().ToString();
}

TEST_F(ClientWritesTest, DeletedExperimentIsNoLongerServed) {
  Start();
  auto writer = MustConnect(kWriteToken);
  ASSERT_TRUE(writer->ImportBundle(Sample(), false).ok());
  auto reader = MustConnect("");
  ASSERT_TRUE(reader->GetMetadata("memorial-615b").ok());
  client::ProbeRequest probe;
  probe.experiment = "memorial-615b";
  probe.time_s = 1200;
  probe.points = {{620, 0, 6}};
  ASSERT_TRUE(reader->Probe(probe).ok());

  EXPECT_EQ(reader->Delete("memorial-615b").code(), StatusCode::kPermissionDenied);
  ASSERT_TRUE(writer->Delete("memorial-615b").ok());
  auto metadata = reader->GetMetadata("memorial-615b");
  ASSERT_FALSE(metadata.ok());
  EXPECT_EQ(metadata.status().code(), StatusCode::kNotFound);
  auto probed = reader->Probe(probe);
  ASSERT_FALSE(probed.ok());
  EXPECT_EQ(probed.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(writer->Delete("memorial-615b").code(), StatusCode::kNotFound);
}

TEST_F(ClientWritesTest, FolderWithoutFilesIsRefusedBeforeSending) {
  Start();
  fs::create_directory(dir_.path() / "empty");
  auto id = MustConnect(kWriteToken)->UploadBundle(dir_.path() / "empty");
  ASSERT_FALSE(id.ok());
  EXPECT_EQ(id.status().code(), StatusCode::kInvalidArgument);
  auto missing = MustConnect(kWriteToken)->UploadBundle(dir_.path() / "absent");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ts::testing

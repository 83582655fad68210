#include "ts/service/upload_store.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>

#include "ts/testing/temp_dir.h"

namespace ts::service {
namespace {

namespace fs = std::filesystem;
using Time = std::chrono::steady_clock::time_point;

TEST(UploadPathTest, AcceptsRelativeBundlePaths) {
  for (const char* p : {"sensors.csv", "experiment.toml", "data/readings.csv", "a/b/c/d.csv", "PROVENANCE.md"}) {
    EXPECT_TRUE(CheckUploadPath(p).ok()) << p;
  }
}

TEST(UploadPathTest, RefusesPathsThatLeaveTheBundle) {
  for (const char* p : {"", "/etc/passwd", "../x.csv", "a/../../b", "./a", "a//b", "a/", ".hidden", "a\\b.csv",
                        "a b.csv", "c:x", "a/b/c/d/e.csv"}) {
    const Status s = CheckUploadPath(p);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << p;
  }
  EXPECT_EQ(CheckUploadPath("../x").message(), "path '../x': '.' and '..' are not allowed");
  EXPECT_EQ(CheckUploadPath("/x").message(), "path '/x': absolute; paths are relative to the bundle");
  EXPECT_FALSE(CheckUploadPath(std::string(201, 'a')).ok());
  EXPECT_FALSE(CheckUploadPath(std::string(101, 'a')).ok());
  EXPECT_TRUE(CheckUploadPath(std::string(100, 'a')).ok());
}

class UploadStoreTest : public ::testing::Test {
 protected:
  void SetUp() override { Make(UploadLimits{}); }
  void Make(UploadLimits limits) {
    store_.reset();
    auto made = UploadStore::Create(dir_.path(), limits, [this] { return now_; });
    ASSERT_TRUE(made.ok()) << made.status().ToString();
    store_ = std::move(made).value();
  }
  std::string Begin(std::uint64_t total, const std::string& owner = "line1") {
    auto id = store_->Begin(owner, total);
    EXPECT_TRUE(id.ok());
    return id.ok() ? id.value() : "";
  }
  static void ExpectRefused(const auto& checked, StatusCode code, const std::string& field) {
    ASSERT_TRUE(!checked.ok());
    const Status e = checked.status();
    EXPECT_EQ(e.code(), code) << e.message();
    EXPECT_EQ(e.field(), field) << e.message();
  }

  ::ts::testing::TempDir dir_{"uploads"};
  Time now_ = std::chrono::steady_clock::now();
  std::unique_ptr<UploadStore> store_;
};

TEST_F(UploadStoreTest, ChunksAddUpAndTakeHandsOverTheFiles) {
  const std::string id = Begin(10);
  EXPECT_EQ(id.size(), 32u);
  EXPECT_EQ((store_->Append("line1", id, "a.csv", 0, "abcd")).value(), 4u);
  EXPECT_EQ((store_->Append("line1", id, "sub/b.csv", 0, "xy")).value(), 6u);
  EXPECT_EQ((store_->Append("line1", id, "a.csv", 4, "efgh")).value(), 10u);
  auto taken = store_->Take("line1", id);
  ASSERT_TRUE(taken.ok());
  fs::path dir;
  {
    const FinishedUpload upload = std::move(taken).value();
    dir = upload.dir();
    EXPECT_EQ(::ts::testing::ReadAll(dir / "a.csv"), "abcdefgh");
    EXPECT_EQ(::ts::testing::ReadAll(dir / "sub" / "b.csv"), "xy");
    EXPECT_EQ(store_->size(), 0u);
  }
  EXPECT_FALSE(fs::exists(dir));
  ExpectRefused(store_->Take("line1", id), StatusCode::kNotFound, "upload_id");
}

TEST_F(UploadStoreTest, DirectoryIsPrivateAndGoesWithTheStore) {
  const fs::path root = store_->root();
  EXPECT_EQ(root.parent_path(), dir_.path());
  struct stat st {};
  ASSERT_EQ(::stat(root.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777u, 0700u);
  const std::string id = Begin(3);
  ASSERT_TRUE((store_->Append("line1", id, "a", 0, "abc")).ok());
  store_.reset();
  EXPECT_FALSE(fs::exists(root));
}

TEST_F(UploadStoreTest, OffsetMustFollowWhatIsHeld) {
  const std::string id = Begin(10);
  ExpectRefused(store_->Append("line1", id, "a.csv", 3, "abc"), StatusCode::kInvalidArgument, "offset");
  ASSERT_TRUE((store_->Append("line1", id, "a.csv", 0, "abc")).ok());
  ExpectRefused(store_->Append("line1", id, "a.csv", 2, "abc"), StatusCode::kInvalidArgument, "offset");
  ExpectRefused(store_->Append("line1", id, "a.csv", 0, "abc"), StatusCode::kInvalidArgument, "offset");
  EXPECT_EQ((store_->Append("line1", id, "a.csv", 3, "d")).value(), 4u);
}

TEST_F(UploadStoreTest, SizesAreLimited) {
  UploadLimits limits;
  limits.max_upload_bytes = 100;
  limits.max_chunk_bytes = 8;
  Make(limits);
  ExpectRefused(store_->Begin("line1", 0), StatusCode::kInvalidArgument, "total_bytes");
  ExpectRefused(store_->Begin("line1", 101), StatusCode::kResourceExhausted, "total_bytes");
  const std::string id = Begin(10);
  ExpectRefused(store_->Append("line1", id, "a", 0, "123456789"), StatusCode::kResourceExhausted, "data");
  ASSERT_TRUE((store_->Append("line1", id, "a", 0, "12345678")).ok());
  ExpectRefused(store_->Append("line1", id, "a", 8, "123"), StatusCode::kResourceExhausted, "data");
  EXPECT_EQ((store_->Append("line1", id, "a", 8, "12")).value(), 10u);
}

TEST_F(UploadStoreTest, DefaultLimitsAreOneGibAndEightMib) {
  EXPECT_EQ(store_->limits().max_upload_bytes, 1024ull * 1024 * 1024);
  EXPECT_EQ(store_->limits().max_chunk_bytes, 8u * 1024 * 1024);
  EXPECT_EQ(store_->limits().idle_timeout, std::chrono::minutes(10));
  ExpectRefused(store_->Begin("line1", (1ull << 30) + 1), StatusCode::kResourceExhausted, "total_bytes");
  const std::string id = Begin(1ull << 30);
  ExpectRefused(store_->Append("line1", id, "a", 0, std::string((8u << 20) + 1, 'x')), StatusCode::kResourceExhausted,
                "data");
}

TEST_F(UploadStoreTest, FilesAreLimitedAndCannotNest) {
  UploadLimits limits;
  limits.max_files = 2;
  Make(limits);
  const std::string id = Begin(10);
  ASSERT_TRUE((store_->Append("line1", id, "a", 0, "1")).ok());
  ExpectRefused(store_->Append("line1", id, "a/b", 0, "1"), StatusCode::kInvalidArgument, "path");
  ASSERT_TRUE((store_->Append("line1", id, "b", 0, "1")).ok());
  ExpectRefused(store_->Append("line1", id, "c", 0, "1"), StatusCode::kResourceExhausted, "path");
  ExpectRefused(store_->Append("line1", id, "../c", 0, "1"), StatusCode::kInvalidArgument, "path");
}

TEST_F(UploadStoreTest, IncompleteUploadIsNotTakenAndCanBeFinished) {
  const std::string id = Begin(6);
  ASSERT_TRUE((store_->Append("line1", id, "a", 0, "abc")).ok());
  auto early = store_->Take("line1", id);
  ExpectRefused(early, StatusCode::kInvalidArgument, "upload_id");
  EXPECT_EQ(early.status().message(), "the upload is incomplete: 3 of 6 bytes received");
  ASSERT_TRUE((store_->Append("line1", id, "a", 3, "def")).ok());
  EXPECT_TRUE((store_->Take("line1", id)).ok());
}

TEST_F(UploadStoreTest, AnUploadBelongsToItsOwner) {
  const std::string id = Begin(6, "line1");
  ExpectRefused(store_->Append("line2", id, "a", 0, "abc"), StatusCode::kNotFound, "upload_id");
  ExpectRefused(store_->Take("line2", id), StatusCode::kNotFound, "upload_id");
  ExpectRefused(store_->Append("line1", "0123", "a", 0, "abc"), StatusCode::kNotFound, "upload_id");
  EXPECT_TRUE((store_->Append("line1", id, "a", 0, "abc")).ok());
}

TEST_F(UploadStoreTest, UploadsPerOwnerAndInAllAreLimited) {
  UploadLimits limits;
  limits.max_uploads_per_token = 2;
  limits.max_uploads = 3;
  Make(limits);
  Begin(1, "line1");
  Begin(1, "line1");
  ExpectRefused(store_->Begin("line1", 1), StatusCode::kResourceExhausted, "total_bytes");
  Begin(1, "line2");
  ExpectRefused(store_->Begin("line3", 1), StatusCode::kResourceExhausted, "total_bytes");
  EXPECT_EQ(store_->size(), 3u);
}

TEST_F(UploadStoreTest, IdleUploadsAreDroppedWithTheirFiles) {
  const std::string idle = Begin(6);
  const std::string busy = Begin(6);
  ASSERT_TRUE((store_->Append("line1", idle, "a", 0, "abc")).ok());
  now_ += std::chrono::minutes(6);
  ASSERT_TRUE((store_->Append("line1", busy, "a", 0, "abc")).ok());
  now_ += std::chrono::minutes(5);
  EXPECT_EQ(store_->size(), 1u);
  EXPECT_FALSE(fs::exists(store_->root() / idle));
  ExpectRefused(store_->Append("line1", idle, "a", 3, "def"), StatusCode::kNotFound, "upload_id");
  EXPECT_TRUE((store_->Append("line1", busy, "a", 3, "def")).ok());
}

TEST_F(UploadStoreTest, ParentThatCannotHoldUploadsIsAnError) {
  auto made = UploadStore::Create(dir_.path() / "missing" / "deeper", UploadLimits{});
  ASSERT_FALSE(made.ok());
  EXPECT_EQ(made.status().code(), StatusCode::kIoError);
}

}  // namespace
}  // namespace ts::service

namespace ts::service {
namespace {

// A store in a child process, killed (SIGKILL) mid-upload, leaves its folder; the next store made
// under the same parent (a server starting) removes it, and never a live store's folder.
TEST(UploadStaleTest, AKilledStoresFolderGoesAtTheNextStartAndALiveOnesStays) {
  ::ts::testing::TempDir parent("stale-uploads");
  auto live = UploadStore::Create(parent.path(), UploadLimits{});
  ASSERT_TRUE(live.ok()) << live.status().ToString();
  const auto live_id = (*live)->Begin("me", 10);
  ASSERT_TRUE(live_id.ok());
  ASSERT_TRUE(((*live)->Append("me", live_id.value(), "experiment.toml", 0, "12345")).ok());

  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(pipe_fds[0]);
    auto store = UploadStore::Create(parent.path(), UploadLimits{});
    if (!store.ok()) ::_exit(1);
    const auto id = (*store)->Begin("them", 100);
    if (!id.ok()) ::_exit(2);
    (void)(*store)->Append("them", id.value(), "readings.csv", 0, std::string(50, 'x'));
    const std::string root = (*store)->root().string() + "\n";
    (void)!::write(pipe_fds[1], root.data(), root.size());
    for (;;) ::pause();  // until killed
  }
  ::close(pipe_fds[1]);
  std::string root;
  char c = 0;
  while (::read(pipe_fds[0], &c, 1) == 1 && c != '\n') root += c;
  ::close(pipe_fds[0]);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  ASSERT_FALSE(root.empty());
  ASSERT_TRUE(fs::exists(root)) << "the killed store's folder should still be there";

  // Folders without the marker: an old one (an older tunnelsight's) and one just being made.
  const fs::path legacy = parent.path() / "tunnelsight-uploads-legacy";
  const fs::path fresh = parent.path() / "tunnelsight-uploads-fresh";
  const fs::path other = parent.path() / "someone-elses";
  for (const fs::path& d : {legacy, fresh, other}) fs::create_directory(d);
  fs::last_write_time(legacy, fs::file_time_type::clock::now() - std::chrono::hours(2));
  fs::last_write_time(other, fs::file_time_type::clock::now() - std::chrono::hours(2));

  // A server starting: its store removes what the dead ones left.
  auto next = UploadStore::Create(parent.path(), UploadLimits{});
  ASSERT_TRUE(next.ok()) << next.status().ToString();
  EXPECT_FALSE(fs::exists(root)) << root;
  EXPECT_FALSE(fs::exists(legacy));
  EXPECT_TRUE(fs::exists(fresh));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists((*live)->root() / live_id.value() / "experiment.toml"));
  EXPECT_TRUE(fs::exists((*next)->root()));
  // Nothing more to remove while both live.
  EXPECT_EQ(UploadStore::RemoveStale(parent.path()), 0u);
  const fs::path next_root = (*next)->root();
  next->reset();
  EXPECT_FALSE(fs::exists(next_root));
}

}  // namespace
}  // namespace ts::service

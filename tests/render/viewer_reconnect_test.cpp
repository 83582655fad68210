// The server going away under the viewer: the SceneStream the window draws from, against the real
// tunnelsight-server on a fixed loopback port. The server is killed (SIGKILL); the stream says so
// plainly, keeps its keyframes and its time; the server is started again on the same database and
// port; the stream comes back by itself to the same scene at the same time and playback.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "scene_stream.h"
#include "ts/client/client.h"
#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using client::PlaybackCommand;
using testing::ChildProcess;

// Polls `done` every 20 ms for at most `timeout`.
template <typename Fn>
bool Eventually(Fn done, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return done();
}

class ViewerReconnectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto experiment = import::ReadBundle(fs::path(TS_SAMPLES_DIR) / "memorial-615b");
    ASSERT_TRUE(experiment.ok()) << experiment.status().ToString();
    auto store = store::ExperimentStore::Open(db());
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    ASSERT_TRUE((*store)->Import(*experiment).ok());
    port_ = testing::UnusedPort();
    ASSERT_NE(port_, 0);
    StartServer();
  }

  fs::path db() const { return temp_.path() / "tunnelsight.db"; }
  void StartServer() {
    auto server = ChildProcess::Start({TS_SERVER_BIN, "--db", db().string(), "--listen",
                                       "127.0.0.1:" + std::to_string(port_)},
                                      {.env = std::nullopt, .stderr_file = temp_.path() / "server-stderr.txt"});
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    auto line = (*server)->WaitForLine("listening on", 20s);
    ASSERT_TRUE(line.ok()) << line.status().ToString();
    server_ = std::move(*server);
  }
  void KillServer() {
    ASSERT_EQ(::kill(server_->pid(), SIGKILL), 0);
    auto code = server_->Wait(10s);
    ASSERT_TRUE(code.ok());
    server_.reset();
  }

  testing::TempDir temp_{"viewer-reconnect"};
  std::uint16_t port_ = 0;
  std::unique_ptr<ChildProcess> server_;
};

TEST_F(ViewerReconnectTest, ALostServerIsSaidPlainlyAndTheSceneResumesAtTheSameTime) {
  auto c = client::Client::Connect("127.0.0.1", port_);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  auto metadata = (*c)->GetMetadata("memorial-615b");
  ASSERT_TRUE(metadata.ok());
  c->reset();
  std::ostringstream log;
  auto opened = SceneStream::Open("127.0.0.1", port_, {}, *metadata, client::Encoding::kQuant16, 900, std::nullopt,
                                  &log);
  ASSERT_TRUE(opened.ok()) << opened.status().ToString();
  SceneStream& stream = **opened;
  ASSERT_TRUE(stream.Control(PlaybackCommand::Speed(2)).ok());
  ASSERT_TRUE(stream.Control(PlaybackCommand::Loop(true)).ok());
  ASSERT_TRUE(stream.ShowField("co").ok());
  ASSERT_TRUE(stream.SeekAndWait(1234.5, 30s).ok());
  ASSERT_DOUBLE_EQ(stream.TimeNow(), 1234.5);

  KillServer();
  ASSERT_TRUE(Eventually([&] { return stream.lost(); }, 5s));
  const std::string where = "lost the server at 127.0.0.1:" + std::to_string(port_) + ": ";
  EXPECT_EQ(stream.lost_note().rfind(where, 0), 0u) << stream.lost_note();
  EXPECT_NE(stream.lost_note().find("; retrying"), std::string::npos);
  EXPECT_NE(log.str().find("tunnelsight-viewer: " + where), std::string::npos) << log.str();
  // The last frame stays: the time is held and its keyframes are still there to draw.
  EXPECT_DOUBLE_EQ(stream.TimeNow(), 1234.5);
  EXPECT_TRUE(stream.PairAt(1234.5).has_value());
  EXPECT_FALSE(stream.Control(PlaybackCommand::Play()).ok());
  std::this_thread::sleep_for(1500ms);  // a few failed attempts
  EXPECT_TRUE(stream.lost());

  StartServer();
  ASSERT_TRUE(Eventually([&] { return stream.reconnections() == 1; }, 10s)) << log.str();
  EXPECT_FALSE(stream.lost());
  EXPECT_NE(log.str().find("reconnected to 127.0.0.1:" + std::to_string(port_) + " at t = 1234.500 s"),
            std::string::npos)
      << log.str();
  const client::PlaybackState state = stream.playback();
  EXPECT_DOUBLE_EQ(stream.TimeNow(), 1234.5);
  EXPECT_FALSE(state.playing);
  EXPECT_DOUBLE_EQ(state.speed, 2);
  EXPECT_TRUE(state.loop);
  // The same scene: its keyframes come again, with the cross-section's field.
  ASSERT_TRUE(Eventually([&] { return stream.PairAt(1234.5).has_value(); }, 10s)) << log.str();
  auto pair = stream.PairAt(1234.5);
  ASSERT_TRUE(pair.has_value());
  EXPECT_TRUE(pair->before->grid.fields.count("co") > 0);
  // And it plays on from there at twice real time.
  ASSERT_TRUE(stream.Control(PlaybackCommand::Play()).ok());
  std::this_thread::sleep_for(300ms);
  EXPECT_GT(stream.TimeNow(), 1234.5 + 0.4);
}

}  // namespace
}  // namespace ts::viewer

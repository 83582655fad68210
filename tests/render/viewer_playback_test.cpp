// The viewer's playback on the server's clock: the SceneStream the window's timeline drives,
// against the real tunnelsight-server on 127.0.0.1:0 serving a database made from the Memorial
// Tunnel sample. Pause holds, 2x doubles, rewind goes back, seek and step land.
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "sample_server.h"
#include "scene_stream.h"
#include "ts/client/client.h"

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using client::PlaybackCommand;

class ViewerPlaybackTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto started = testing::StartSampleServer(TS_SERVER_BIN, "viewer-playback");
    ASSERT_TRUE(started.ok()) << started.status().ToString();
    sample_ = started->release();
    port_ = sample_->server.port;
  }
  static void TearDownTestSuite() {
    delete sample_;  // stops the server
    sample_ = nullptr;
  }

  void SetUp() override {
    ASSERT_NE(sample_, nullptr);
    auto c = client::Client::Connect("127.0.0.1", port_);
    ASSERT_TRUE(c.ok()) << c.status().ToString();
    auto m = (*c)->GetMetadata("memorial-615b");
    ASSERT_TRUE(m.ok()) << m.status().ToString();
    metadata_ = *m;
    auto s = SceneStream::Open("127.0.0.1", port_, {}, metadata_, client::Encoding::kQuant16, 600);
    ASSERT_TRUE(s.ok()) << s.status().ToString();
    stream_ = std::move(*s);
  }

  void Send(const PlaybackCommand& command) {
    Status s = stream_->Control(command);
    ASSERT_TRUE(s.ok()) << s.ToString();
  }
  // Experiment seconds per wall second over `wall`.
  double Rate(std::chrono::milliseconds wall) {
    const auto t0 = std::chrono::steady_clock::now();
    const double e0 = stream_->TimeNow();
    std::this_thread::sleep_for(wall);
    const double e1 = stream_->TimeNow();
    return (e1 - e0) / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  static inline testing::SampleServer* sample_ = nullptr;
  static inline std::uint16_t port_ = 0;
  client::ExperimentMetadata metadata_;
  std::unique_ptr<SceneStream> stream_;
};

TEST_F(ViewerPlaybackTest, OpensPausedAtTheAskedTime) {
  EXPECT_FALSE(stream_->playback().playing);
  EXPECT_DOUBLE_EQ(stream_->TimeNow(), 600);
}

TEST_F(ViewerPlaybackTest, PauseHoldsTheTime) {
  Send(PlaybackCommand::Play());
  std::this_thread::sleep_for(100ms);
  Send(PlaybackCommand::Pause());
  const double held = stream_->TimeNow();
  EXPECT_GT(held, 600);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(stream_->TimeNow(), held);
}

TEST_F(ViewerPlaybackTest, TwiceTheSpeedDoublesTheRate) {
  Send(PlaybackCommand::Play());
  const double one = Rate(400ms);
  Send(PlaybackCommand::Speed(2));
  const double two = Rate(400ms);
  EXPECT_NEAR(one, 1.0, 0.05);
  EXPECT_NEAR(two, 2.0, 0.1);
}

TEST_F(ViewerPlaybackTest, RewindGoesBack) {
  Send(PlaybackCommand::Speed(-4));
  Send(PlaybackCommand::Play());
  EXPECT_NEAR(Rate(300ms), -4.0, 0.2);
  EXPECT_LT(stream_->TimeNow(), 600);
}

TEST_F(ViewerPlaybackTest, SeekLandsAndItsKeyframesArrive) {
  Status s = stream_->SeekAndWait(1200, 30s);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_DOUBLE_EQ(stream_->TimeNow(), 1200);
  auto pair = stream_->PairAt(1200);
  ASSERT_TRUE(pair.has_value());
  EXPECT_LE(pair->before->grid.time_s, 1200);
  EXPECT_GE(pair->after->grid.time_s, 1200);
  EXPECT_NE(pair->before->grid.Field("optical_density"), nullptr);
}

TEST_F(ViewerPlaybackTest, StepMovesOneKeyframe) {
  const auto& times = stream_->keyframe_times_s();
  ASSERT_GT(times.size(), 41u);
  Send(PlaybackCommand::Seek(times[40]));
  Send(PlaybackCommand::Step(1));
  EXPECT_DOUBLE_EQ(stream_->TimeNow(), times[41]);
  EXPECT_FALSE(stream_->playback().playing);
  Send(PlaybackCommand::Step(-2));
  EXPECT_DOUBLE_EQ(stream_->TimeNow(), times[39]);
}

}  // namespace
}  // namespace ts::viewer

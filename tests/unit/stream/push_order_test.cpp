// The stream's bookkeeping under the callback orders net::PushChannel allows. A connection writes
// on two lanes, so the push after a finished one may start (on the other lane's thread) before the
// finished one's completion runs. The channel here is scripted: the test hands out each push's
// `started` and `done` in exactly that order, against a real StreamServer on the sample experiment
// in a real SQLite store, with its worker lanes drained by the test thread.
#include <gtest/gtest.h>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sample_experiment.h"
#include "ts/proto/framing.h"
#include "ts/service/service.h"
#include "ts/store/experiment_store.h"
#include "ts/stream/stream_server.h"
#include "ts/testing/temp_dir.h"
#include "ts/work/direct_lanes.h"

namespace ts::stream {
namespace {

// Tasks posted to the stream server's lanes, run by the test thread.
class TaskQueue {
 public:
  StreamServer::Post Post() {
    return [this](std::function<void()> task) {
      std::lock_guard lock(mu_);
      tasks_.push_back(std::move(task));
    };
  }
  void Drain() {
    for (;;) {
      std::function<void()> task;
      {
        std::lock_guard lock(mu_);
        if (tasks_.empty()) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

 private:
  std::mutex mu_;
  std::deque<std::function<void()>> tasks_;
};

// Holds every push; the test decides when each starts and finishes. An unsent push with the key
// of a newer one is replaced, as the real channel does (told later, never from inside PushParts).
class ScriptedChannel final : public net::PushChannel {
 public:
  struct Push {
    std::string key;
    std::uint32_t index = 0;
    net::PushStarted started;
    net::PushCallback done;
  };

  void PushParts(std::string key, std::string head, std::vector<net::SharedBytes> parts, net::PushLane,
                 net::PushStarted started, net::PushCallback done) override {
    proto::FrameDecoder decoder;
    (void)decoder.Feed(head);
    for (const auto& part : parts) (void)decoder.Feed(*part);
    auto message = decoder.Next();
    Push push{std::move(key), message ? message->keyframe().index() : ~0u, std::move(started), std::move(done)};
    std::lock_guard lock(mu_);
    for (Push& queued : unsent_) {
      if (queued.key == push.key) {
        replaced_.push_back(std::move(queued.done));
        queued = std::move(push);
        return;
      }
    }
    unsent_.push_back(std::move(push));
  }
  std::optional<Push> TakeNext() {
    std::lock_guard lock(mu_);
    if (unsent_.empty()) return std::nullopt;
    Push next = std::move(unsent_.front());
    unsent_.pop_front();
    return next;
  }
  void TellReplaced() {
    std::vector<net::PushCallback> replaced;
    {
      std::lock_guard lock(mu_);
      replaced.swap(replaced_);
    }
    for (auto& done : replaced) done(net::PushOutcome::kReplaced);
  }

 private:
  std::mutex mu_;
  std::deque<Push> unsent_;
  std::vector<net::PushCallback> replaced_;
};

class StreamPushOrderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto store = store::ExperimentStore::Open(dir_.path() / "tunnelsight.db");
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    store_ = std::move(store).value();
    ASSERT_TRUE(store_->Import(*testing::SampleExperiment()).ok());
    service_ = std::make_unique<service::Service>(*store_);
    streams_ = std::make_unique<StreamServer>(*service_, service_->cache(), service_->models(),
                                              StreamServer::Lanes{work::DirectLanes(tasks_.Post()), tasks_.Post()},
                                              [] { return 100.0; });
    channel_ = std::make_shared<ScriptedChannel>();
    handler_ = streams_->MakeHandler(net::ConnectionContext{}, channel_);
  }
  void TearDown() override {
    if (handler_) handler_->Closed();
    tasks_.Drain();
    if (streams_) streams_->Shutdown();
  }

  // Opens a paused scene of the whole tunnel at `time_s`; its reply, once the lanes are drained.
  v1::Envelope OpenPaused(double time_s) {
    v1::Envelope request;
    request.set_request_id(1);
    auto* open = request.mutable_open_scene_request();
    open->set_time_s(time_s);
    open->mutable_spec()->set_experiment(testing::SampleExperiment()->info.name);
    open->mutable_spec()->add_fields("temperature");
    open->mutable_spec()->set_nx(8);
    open->mutable_spec()->set_ny(4);
    open->mutable_spec()->set_nz(4);
    v1::Envelope reply;
    handler_->Handle(request, [&reply](v1::Envelope r) { reply = std::move(r); });
    tasks_.Drain();
    return reply;
  }

  ts::testing::TempDir dir_{"push-order"};
  TaskQueue tasks_;
  std::unique_ptr<store::ExperimentStore> store_;
  std::unique_ptr<service::Service> service_;
  std::unique_ptr<StreamServer> streams_;
  std::shared_ptr<ScriptedChannel> channel_;
  std::shared_ptr<net::ConnectionHandler> handler_;
};

TEST_F(StreamPushOrderTest, AKeyframeStillBeingWrittenWhenTheNextStartsIsNotSentAgain) {
  const v1::Envelope reply = OpenPaused(600);
  ASSERT_TRUE(reply.has_open_scene_reply()) << reply.DebugString();
  // Every push starts before the one before it is reported written: the order two lanes give.
  std::vector<std::uint32_t> written;
  std::optional<ScriptedChannel::Push> in_flight;
  for (int guard = 0; guard < 50; ++guard) {
    channel_->TellReplaced();
    tasks_.Drain();
    auto next = channel_->TakeNext();
    if (next && next->started) next->started();
    tasks_.Drain();
    if (in_flight) {
      written.push_back(in_flight->index);
      in_flight->done(net::PushOutcome::kWritten);
      tasks_.Drain();
    }
    in_flight = std::move(next);
    if (!in_flight) break;
  }
  // Paused at 600 s, the scene wants its pair (keyframes 21 and 22) and one neighbour on each side.
  EXPECT_EQ(written, (std::vector<std::uint32_t>{21, 22, 23, 20}));
}

}  // namespace
}  // namespace ts::stream

// The session's bulk lane (SessionOptions::bulk_io): pushes written alone go out on the bulk
// io_context's threads, replies on the network threads, and a close ends a bulk write in flight.
// A real Listener and Session on 127.0.0.1:0 with a small handler of the test's own.
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include "test_support.h"
#include "ts/net/asio.h"
#include "ts/net/connection_registry.h"
#include "ts/net/listener.h"
#include "ts/proto/envelope.h"

namespace ts::testing {
namespace {

namespace asio = boost::asio;
namespace v1 = ::tunnelsight::v1;
using namespace std::chrono_literals;

// Answers every request with an empty experiment list; keeps its push channel for the test.
class ListHandler final : public net::ConnectionHandler {
 public:
  void Handle(v1::Envelope, net::ReplyCallback done) override {
    v1::Envelope reply;
    reply.mutable_list_experiments_reply();
    done(std::move(reply));
  }
  void Closed() override {}
};

std::string KeyframeFrame(std::uint32_t index, std::size_t value_bytes) {
  v1::Envelope e;
  e.mutable_keyframe()->set_index(index);
  e.mutable_keyframe()->add_fields()->set_values(std::string(value_bytes, static_cast<char>('a' + index % 26)));
  return proto::EncodeFrame(e).value();
}

// A keyframe as the stream server sends it ahead of need: on the bulk lane.
void PushBulk(net::PushChannel& channel, std::string key, std::string frame, net::PushCallback done) {
  channel.PushParts(std::move(key), std::move(frame), {}, net::PushLane::kBulk, nullptr, std::move(done));
}

class BulkLaneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto options = std::make_shared<net::SessionOptions>();
    options->bulk_io = [this] { return &bulk_; };
    net::HandlerFactory factory = [this](const net::ConnectionContext&, std::shared_ptr<net::PushChannel> channel) {
      std::lock_guard lock(mu_);
      channel_ = std::move(channel);
      return std::make_shared<ListHandler>();
    };
    auto listener = net::Listener::Open(io_, asio::ip::tcp::endpoint(asio::ip::address_v4::loopback(), 0), factory,
                                        options, registry_);
    ASSERT_TRUE(listener.ok()) << listener.status().ToString();
    listener_ = std::move(listener).value();
    listener_->Start();
    for (int i = 0; i < 2; ++i) io_threads_.emplace_back([this] { io_.run(); });
  }

  void TearDown() override {
    if (listener_) listener_->Close();
    registry_->StopAll();
    EXPECT_TRUE(registry_->WaitUntilEmpty(std::chrono::steady_clock::now() + 5s));
    StartBulk();  // so that an aborted bulk write can finish
    bulk_work_.reset();
    for (auto& t : bulk_threads_) t.join();
    io_work_.reset();
    for (auto& t : io_threads_) t.join();
  }

  void StartBulk() {
    if (bulk_threads_.empty()) bulk_threads_.emplace_back([this] { bulk_.run(); });
  }

  std::shared_ptr<net::PushChannel> channel() {
    std::lock_guard lock(mu_);
    return channel_;
  }

  asio::io_context bulk_;  // before io_: sessions hold descriptors on it
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> bulk_work_{bulk_.get_executor()};
  asio::io_context io_;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> io_work_{io_.get_executor()};
  std::shared_ptr<net::ConnectionRegistry> registry_ = std::make_shared<net::ConnectionRegistry>();
  std::shared_ptr<net::Listener> listener_;
  std::vector<std::thread> io_threads_, bulk_threads_;
  std::mutex mu_;
  std::shared_ptr<net::PushChannel> channel_;  // guarded by mu_
};

TEST_F(BulkLaneTest, APushWaitsForTheBulkThreadsWhileTheHandshakeDidNot) {
  RawConnection c(listener_->local_endpoint().port(), 300ms);
  ASSERT_TRUE(c.Greet());  // the network threads answered: the bulk lane is not running yet
  ASSERT_NE(channel(), nullptr);
  std::atomic<int> outcome{-1};
  PushBulk(*channel(), "scene 1", KeyframeFrame(7, 1 << 20), [&](net::PushOutcome o) { outcome = static_cast<int>(o); });
  EXPECT_FALSE(c.Receive()) << "the push went out without the bulk lane";
  StartBulk();
  auto pushed = c.Receive();
  ASSERT_TRUE(pushed && pushed->has_keyframe());
  EXPECT_EQ(pushed->keyframe().index(), 7u);
  EXPECT_EQ(pushed->keyframe().fields(0).values(), std::string(1 << 20, 'h'));
  for (int i = 0; i < 100 && outcome < 0; ++i) std::this_thread::sleep_for(10ms);
  EXPECT_EQ(outcome, static_cast<int>(net::PushOutcome::kWritten));
}

TEST_F(BulkLaneTest, APromptPushGoesOutWithoutTheBulkThreads) {
  RawConnection c(listener_->local_endpoint().port(), 2s);
  ASSERT_TRUE(c.Greet());
  channel()->PushParts("scene 1", KeyframeFrame(3, 1 << 20), {}, net::PushLane::kPrompt, nullptr, nullptr);
  auto pushed = c.Receive();
  ASSERT_TRUE(pushed && pushed->has_keyframe());
  EXPECT_EQ(pushed->keyframe().index(), 3u);
}

// As the stream server sends: each push, once its write began, queues the next under the same key.
// The completions and the next writes stay on the bulk lane, so a stream goes on while every network
// thread is busy (before each completion went through the network strand, and this stalled).
TEST_F(BulkLaneTest, AStreamOfPushesGoesOnWhileTheNetworkThreadsAreBusy) {
  StartBulk();
  RawConnection c(listener_->local_endpoint().port(), 2s);
  ASSERT_TRUE(c.Greet());
  // A first push through, so that the network lane's last write (the HelloReply) has completed.
  PushBulk(*channel(), "scene 1", KeyframeFrame(0, 1000), nullptr);
  ASSERT_TRUE(c.Receive());
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> blocked{0};
  for (std::size_t i = 0; i < io_threads_.size(); ++i) {
    asio::post(io_, [&blocked, released] {
      ++blocked;
      released.wait();
    });
  }
  while (blocked < static_cast<int>(io_threads_.size())) std::this_thread::sleep_for(1ms);
  constexpr std::uint32_t kPushes = 10;
  // Held here; the callbacks hold it weakly, so none outlives the test.
  auto push = std::make_shared<std::function<void(std::uint32_t)>>();
  *push = [this, weak = std::weak_ptr(push)](std::uint32_t i) {
    net::PushStarted next;
    if (i + 1 < kPushes) {
      next = [weak, i] {
        if (auto p = weak.lock()) (*p)(i + 1);
      };
    }
    channel()->PushParts("scene 1", KeyframeFrame(i, 200'000), {}, net::PushLane::kBulk, std::move(next), nullptr);
  };
  (*push)(0);
  std::uint32_t received = 0;
  while (received < kPushes) {
    auto message = c.Receive();
    if (!message || !message->has_keyframe() || message->keyframe().index() != received) break;
    ++received;
  }
  release.set_value();
  EXPECT_EQ(received, kPushes);
}

TEST_F(BulkLaneTest, PushesAndRepliesKeepTheirOrderAndBytesAcrossTheLanes) {
  StartBulk();
  RawConnection c(listener_->local_endpoint().port());
  ASSERT_TRUE(c.Greet());
  for (std::uint32_t i = 0; i < 20; ++i) {
    // A key each, so that none replaces another: every push must arrive, whole and in order.
    PushBulk(*channel(), "scene " + std::to_string(i), KeyframeFrame(i, 300'000 + i), nullptr);
    v1::Envelope request;
    request.set_request_id(100 + i);
    request.mutable_list_experiments_request();
    ASSERT_TRUE(c.Send(request));
  }
  std::uint32_t next_push = 0, replies = 0;
  for (int m = 0; m < 40; ++m) {
    auto message = c.Receive();
    ASSERT_TRUE(message) << "message " << m;
    if (message->has_keyframe()) {
      EXPECT_EQ(message->keyframe().index(), next_push);
      EXPECT_EQ(message->keyframe().fields(0).values().size(), 300'000u + next_push);
      ++next_push;
    } else {
      EXPECT_TRUE(message->has_list_experiments_reply());
      EXPECT_EQ(message->request_id(), 100 + replies);
      ++replies;
    }
  }
  EXPECT_EQ(next_push, 20u);
  EXPECT_EQ(replies, 20u);
}

TEST_F(BulkLaneTest, AClientThatLeavesDuringABulkWriteEndsItsSession) {
  StartBulk();
  {
    RawConnection c(listener_->local_endpoint().port());
    ASSERT_TRUE(c.Greet());
    // More than the socket buffers hold while nobody reads: the write stays in flight.
    for (std::uint32_t i = 0; i < 8; ++i) PushBulk(*channel(), "scene " + std::to_string(i), KeyframeFrame(i, 4 << 20), nullptr);
    std::this_thread::sleep_for(200ms);
    EXPECT_EQ(registry_->size(), 1u);
  }  // the client closes with megabytes unread
  EXPECT_TRUE(registry_->WaitUntilEmpty(std::chrono::steady_clock::now() + 5s));
}

}  // namespace
}  // namespace ts::testing

// Scenes and their playback against the in-process server: each client gets the frames of its own
// scene (the service's numbers), sections are cheaper than volumes, quantized frames keep their
// stated error, playback never stalls, seeks and spec changes take effect at once, and one frame
// wanted by many is computed once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>
#include <thread>

#include "stream_support.h"
#include "test_support.h"
#include "ts/client/client.h"
#include "ts/proto/envelope.h"

namespace ts::testing {
namespace {

namespace v1 = ::tunnelsight::v1;
using namespace std::chrono_literals;
using client::Encoding;
using client::PlaybackCommand;

// The indexes of the keyframes around `t`, as the scheduler's pair.
std::pair<std::uint32_t, std::uint32_t> PairAround(const std::vector<double>& times, double t) {
  const auto hi = static_cast<std::uint32_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  return {hi - 1, hi};
}

class SceneStreamTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    server_ = TestServer::Start(&error);
    ASSERT_NE(server_, nullptr) << error;
  }
  std::unique_ptr<client::SceneClient> Connect(client::SceneClientOptions options = {}) {
    std::string error;
    auto c = ConnectScenes(server_->port(), &error, std::move(options));
    EXPECT_NE(c, nullptr) << error;
    return c;
  }
  // ServerStatusReply over a raw connection (it carries the stream counters).
  v1::ServerStatusReply Status() {
    RawConnection raw(server_->port());
    EXPECT_TRUE(raw.Greet());
    v1::Envelope e;
    e.set_request_id(7);
    e.mutable_server_status_request();
    EXPECT_TRUE(raw.Send(e));
    auto reply = raw.Receive();
    EXPECT_TRUE(reply && reply->has_server_status_reply());
    return reply ? reply->server_status_reply() : v1::ServerStatusReply{};
  }
  std::unique_ptr<TestServer> server_;
};

// The service's probe of `field` at every grid point of `k`.
std::vector<double> ServiceProbe(std::uint16_t port, const client::Keyframe& k, const std::string& field) {
  auto c = client::Client::Connect("127.0.0.1", port);
  EXPECT_TRUE(c.ok());
  if (!c.ok()) return {};
  client::ProbeRequest r;
  r.experiment = kSample;
  r.time_s = k.time_s;
  r.fields = {field};
  for (int i = 0; i < k.grid.nx; ++i) {
    for (int j = 0; j < k.grid.ny; ++j) {
      for (int l = 0; l < k.grid.nz; ++l) {
        r.points.push_back({k.grid.origin_m[0] + i * k.grid.spacing_m[0], k.grid.origin_m[1] + j * k.grid.spacing_m[1],
                            k.grid.origin_m[2] + l * k.grid.spacing_m[2]});
      }
    }
  }
  auto probe = (*c)->Probe(r);
  EXPECT_TRUE(probe.ok()) << probe.status().ToString();
  return probe.ok() ? probe->fields.at(0).values : std::vector<double>{};
}

TEST_F(SceneStreamTest, SeveralClientsStreamingDifferentScenesEachGetTheirOwnFrames) {
  struct Case {
    client::SceneSpec spec;
    double time_s;
    client::SceneInfo info;
    std::vector<client::Keyframe> pair;
  };
  client::SceneSpec box = Volume({"temperature", "visibility"}, 20, 4, 4, Encoding::kQuant8);
  box.box = client::SceneSpec::Box{{500, -4, 0}, {700, 4, 7}};
  std::vector<Case> cases{{Volume({"temperature"}, 40, 4, 6), 600, {}, {}},
                          {Section({"temperature", "co"}, 616, 8, 8, Encoding::kQuant16), 1200, {}, {}},
                          {box, 300, {}, {}}};
  std::vector<std::thread> threads;
  std::vector<std::unique_ptr<client::SceneClient>> clients;
  for (std::size_t i = 0; i < cases.size(); ++i) clients.push_back(Connect());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    threads.emplace_back([&, i] {
      auto info = clients[i]->OpenScene(cases[i].spec, cases[i].time_s);
      ASSERT_TRUE(info.ok()) << info.status().ToString();
      cases[i].info = *info;
      cases[i].pair = KeyframesUntil(
          *clients[i], info->scene_id, [](const auto& ks) { return ks.size() >= 2; }, 20s);
    });
  }
  for (auto& t : threads) t.join();
  for (const Case& c : cases) {
    ASSERT_EQ(c.pair.size(), 2u);
    const auto [lo, hi] = PairAround(c.info.keyframe_times_s, c.time_s);
    EXPECT_EQ(c.pair[0].index, lo);
    EXPECT_EQ(c.pair[1].index, hi);
    for (const client::Keyframe& k : c.pair) {
      EXPECT_EQ(k.scene_id, c.info.scene_id);
      ASSERT_EQ(k.fields.size(), c.spec.fields.size());
      EXPECT_EQ(k.fields[0].name, "temperature");
      EXPECT_EQ(k.grid.size(), c.info.grid.size());
      // The service's temperature at the keyframe's points with the same (default) method: a probe
      // (GetFrame's temperature is the pile method's frame, whatever the default).
      const std::vector<double> expected = ServiceProbe(server_->port(), k, "temperature");
      ASSERT_EQ(expected.size(), k.fields[0].values.size());
      for (std::size_t p = 0; p < expected.size(); ++p) {
        ASSERT_NEAR(k.fields[0].values[p], expected[p], k.fields[0].max_abs_error + 1e-3) << "point " << p;
      }
      if (k.fields.size() > 1) {
        const std::vector<double> probed = ServiceProbe(server_->port(), k, k.fields[1].name);
        ASSERT_EQ(probed.size(), k.fields[1].values.size());
        for (std::size_t p = 0; p < probed.size(); ++p) {
          ASSERT_NEAR(k.fields[1].values[p], probed[p], k.fields[1].max_abs_error + 1e-3 * (1 + std::fabs(probed[p])))
              << k.fields[1].name << " point " << p;
        }
      }
    }
  }
}

TEST_F(SceneStreamTest, ACrossSectionCostsFewerBytesOnTheWireThanAVolume) {
  auto volume = Connect();
  auto section = Connect();
  const std::uint64_t volume_before = volume->bytes_received();
  const std::uint64_t section_before = section->bytes_received();
  auto v = volume->OpenScene(Volume({"temperature"}, 64, 16, 16), 600);
  auto s = section->OpenScene(Section({"temperature"}, 600, 16, 16), 600);
  ASSERT_TRUE(v.ok() && s.ok());
  const auto vk = KeyframesUntil(
      *volume, v->scene_id, [](const auto& ks) { return ks.size() >= 2; }, 20s);
  const auto sk = KeyframesUntil(
      *section, s->scene_id, [](const auto& ks) { return ks.size() >= 2; }, 20s);
  ASSERT_EQ(vk.size(), 2u);
  ASSERT_EQ(sk.size(), 2u);
  EXPECT_EQ(sk[0].grid.size(), 16u * 16u);
  EXPECT_LT(sk[0].wire_bytes * 10, vk[0].wire_bytes);
  // Counted on the socket too: the whole exchange, handshake and replies included.
  EXPECT_LT((section->bytes_received() - section_before) * 10, volume->bytes_received() - volume_before);
}

TEST_F(SceneStreamTest, QuantizedKeyframesAreWithinTheirStatedErrorOfFloat32) {
  auto c = Connect();
  const std::vector<std::string> fields{"temperature", "co", "visibility"};
  auto f32 = c->OpenScene(Volume(fields, 40, 8, 8, Encoding::kFloat32), 900);
  auto q16 = c->OpenScene(Volume(fields, 40, 8, 8, Encoding::kQuant16), 900);
  auto q8 = c->OpenScene(Volume(fields, 40, 8, 8, Encoding::kQuant8), 900);
  ASSERT_TRUE(f32.ok() && q16.ok() && q8.ok());
  const auto [lo, hi] = PairAround(f32->keyframe_times_s, 900);
  std::map<std::uint32_t, std::map<std::uint32_t, client::Keyframe>> by_scene;  // scene -> index -> keyframe
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  auto complete = [&] {
    for (std::uint32_t id : {f32->scene_id, q16->scene_id, q8->scene_id}) {
      if (by_scene[id].count(lo) == 0 || by_scene[id].count(hi) == 0) return false;
    }
    return true;
  };
  while (!complete() && std::chrono::steady_clock::now() < deadline) {
    if (auto k = c->NextKeyframe(1s)) by_scene[k->scene_id].emplace(k->index, std::move(*k));
  }
  ASSERT_TRUE(complete());
  std::size_t compared = 0;
  for (std::uint32_t index : {lo, hi}) {
    const client::Keyframe& exact = by_scene[f32->scene_id].at(index);
    for (std::uint32_t id : {q16->scene_id, q8->scene_id}) {
      const client::Keyframe& q = by_scene[id].at(index);
      ASSERT_EQ(q.fields.size(), fields.size());
      for (std::size_t f = 0; f < fields.size(); ++f) {
        EXPECT_EQ(exact.fields[f].max_abs_error, 0);
        const auto& want = exact.fields[f].values;
        const auto& got = q.fields[f].values;
        ASSERT_EQ(got.size(), want.size());
        for (std::size_t p = 0; p < want.size(); ++p) {
          if (std::isnan(want[p])) {
            EXPECT_TRUE(std::isnan(got[p]));
            continue;
          }
          ASSERT_LE(std::fabs(static_cast<double>(got[p]) - want[p]), q.fields[f].max_abs_error)
              << fields[f] << " point " << p;
          ++compared;
        }
      }
    }
    EXPECT_GT(by_scene[q8->scene_id].at(index).fields[0].max_abs_error,
              by_scene[q16->scene_id].at(index).fields[0].max_abs_error);
  }
  EXPECT_GT(compared, 10'000u);
}

// Playing at `speed` from `from_s` for `duration`: every sample of the playback time must find
// both keyframes around it already received (after the first pair).
void ExpectNoStall(SceneStreamTest* test, std::uint16_t port, double speed, double from_s,
                   std::chrono::milliseconds duration) {
  std::mutex mu;
  std::set<std::uint32_t> held;
  client::SceneClientOptions options;
  options.on_keyframe = [&](client::Keyframe k) {
    std::lock_guard lock(mu);
    held.insert(k.index);
  };
  std::string error;
  auto c = ConnectScenes(port, &error, options);
  ASSERT_NE(c, nullptr) << error;
  (void)test;
  auto info = c->OpenScene(Volume({"temperature", "co"}, 40, 4, 6), from_s);
  ASSERT_TRUE(info.ok());
  const auto first = PairAround(info->keyframe_times_s, from_s);
  const auto ready = std::chrono::steady_clock::now() + 10s;
  for (;;) {
    {
      std::lock_guard lock(mu);
      if (held.count(first.first) && held.count(first.second)) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), ready) << "the first pair did not come";
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(c->Playback(info->scene_id, PlaybackCommand::Speed(speed)).ok());
  auto state = c->Playback(info->scene_id, PlaybackCommand::Play());
  ASSERT_TRUE(state.ok());
  const auto end = std::chrono::steady_clock::now() + duration;
  int samples = 0, crossings = 0;
  std::uint32_t last_lo = first.first;
  while (std::chrono::steady_clock::now() < end) {
    const double t = c->ExperimentTimeNow(*state);
    const auto [lo, hi] = PairAround(info->keyframe_times_s, t);
    if (lo != last_lo) ++crossings;
    last_lo = lo;
    {
      std::lock_guard lock(mu);
      ASSERT_TRUE(held.count(lo) && held.count(hi))
          << "stalled at t = " << t << " (keyframes " << lo << ", " << hi << ")";
    }
    ++samples;
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_GT(samples, 50);
  EXPECT_GE(crossings, 1);
}

TEST_F(SceneStreamTest, PlaybackAtFourTimesNeverStalls) {
  // 612 s is 6.5 s of experiment before the keyframe at 618.5 s: crossed after 1.6 s of real time.
  ExpectNoStall(this, server_->port(), 4, 612, 3s);
}

TEST_F(SceneStreamTest, PlaybackAtSixteenTimesNeverStalls) { ExpectNoStall(this, server_->port(), 16, 600, 5s); }

TEST_F(SceneStreamTest, RewindingNeverStallsEither) { ExpectNoStall(this, server_->port(), -16, 1300, 4s); }

TEST_F(SceneStreamTest, ASeekSendsTheNewPairFirst) {
  auto c = Connect();
  auto info = c->OpenScene(Section({"temperature"}, 600, 16, 16), 600);
  ASSERT_TRUE(info.ok());
  // Paused, the scene wants its pair and one neighbour on each side: let all four arrive.
  const auto before = KeyframesUntil(
      *c, info->scene_id, [](const auto& ks) { return ks.size() >= 4; }, 20s);
  ASSERT_EQ(before.size(), 4u);
  ASSERT_TRUE(c->Playback(info->scene_id, PlaybackCommand::Seek(2000)).ok());
  const auto after = KeyframesUntil(
      *c, info->scene_id, [](const auto& ks) { return ks.size() >= 2; }, 20s);
  ASSERT_EQ(after.size(), 2u);
  const auto [lo, hi] = PairAround(info->keyframe_times_s, 2000);
  EXPECT_EQ(after[0].index, lo);
  EXPECT_EQ(after[1].index, hi);
  EXPECT_DOUBLE_EQ(after[0].playback.time_s, 2000);
}

TEST_F(SceneStreamTest, StepMovesOneKeyframeAndItArrives) {
  auto c = Connect();
  auto info = c->OpenScene(Section({"temperature"}, 600, 8, 8), 600);
  ASSERT_TRUE(info.ok());
  auto state = c->Playback(info->scene_id, PlaybackCommand::Step(3));
  ASSERT_TRUE(state.ok());
  const auto [lo, hi] = PairAround(info->keyframe_times_s, 600);
  EXPECT_DOUBLE_EQ(state->time_s, info->keyframe_times_s[hi + 2]);
  EXPECT_FALSE(state->playing);
  EXPECT_TRUE(WaitForKeyframe(*c, info->scene_id, hi + 2, 20s).has_value());
  (void)lo;
}

TEST_F(SceneStreamTest, AnUpdatedSpecTakesEffectOnTheNextKeyframe) {
  auto c = Connect();
  auto info = c->OpenScene(Volume({"temperature"}, 40, 4, 6), 600);
  ASSERT_TRUE(info.ok());
  ASSERT_EQ(KeyframesUntil(
                *c, info->scene_id, [](const auto& ks) { return ks.size() >= 2; }, 20s)
                .size(),
            2u);
  auto update = c->UpdateScene(info->scene_id, Section({"co"}, 300, 8, 8));
  ASSERT_TRUE(update.ok()) << update.status().ToString();
  EXPECT_EQ(update->spec_version, 2u);
  EXPECT_EQ(update->grid.nx, 1);
  const auto [lo, hi] = PairAround(info->keyframe_times_s, 600);
  auto k = WaitForKeyframe(*c, info->scene_id, lo, 20s, 2u);
  ASSERT_TRUE(k.has_value());
  ASSERT_EQ(k->fields.size(), 1u);
  EXPECT_EQ(k->fields[0].name, "co");
  EXPECT_EQ(k->grid.nx, 1);
  EXPECT_DOUBLE_EQ(k->grid.origin_m[0], 300);
  (void)hi;
}

TEST_F(SceneStreamTest, AFrameWantedByManyViewersIsComputedOnce) {
  constexpr std::size_t kViewers = 8;
  std::vector<std::unique_ptr<client::SceneClient>> viewers;
  for (std::size_t i = 0; i < kViewers; ++i) viewers.push_back(Connect());
  std::vector<std::thread> threads;
  std::vector<std::size_t> received(kViewers);
  for (std::size_t i = 0; i < kViewers; ++i) {
    threads.emplace_back([&, i] {
      auto info = viewers[i]->OpenScene(Volume({"temperature"}, 48, 8, 8), 1500);
      ASSERT_TRUE(info.ok());
      received[i] = KeyframesUntil(
                        *viewers[i], info->scene_id, [](const auto& ks) { return ks.size() >= 4; }, 20s)
                        .size();
    });
  }
  for (auto& t : threads) t.join();
  for (std::size_t r : received) EXPECT_EQ(r, 4u);
  // keyframes_sent counts a keyframe once its write has completed on the server, which can be
  // just after the client read it: the count is given a moment to catch up.
  v1::ServerStatusReply status = Status();
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (status.keyframes_sent() < 4u * kViewers && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
    status = Status();
  }
  EXPECT_EQ(status.frames_computed(), 4u);  // the pair and its two neighbours, once for all eight
  // Every other viewer's keyframes were found in the frame cache: looked up, not computed.
  EXPECT_GE(status.frame_cache_lookups(), 4u * kViewers);
  EXPECT_GT(status.frame_cache_bytes(), 0u);
  EXPECT_GE(status.keyframes_sent(), 4u * kViewers);
  EXPECT_EQ(status.scenes(), kViewers);
  EXPECT_EQ(status.connections(), static_cast<int>(kViewers + 1));
}

TEST_F(SceneStreamTest, ClosingASceneLowersTheCount) {
  auto c = Connect();
  auto info = c->OpenScene(Section({"temperature"}, 600, 8, 8), 600);
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(Status().scenes(), 1u);
  ASSERT_TRUE(c->CloseScene(info->scene_id).ok());
  EXPECT_EQ(Status().scenes(), 0u);
  EXPECT_FALSE(c->CloseScene(info->scene_id).ok());
}

TEST_F(SceneStreamTest, SceneRequestErrorsNameTheirFieldAndKeepTheConnection) {
  RawConnection raw(server_->port());
  ASSERT_TRUE(raw.Greet());
  auto ask = [&](v1::Envelope e) {
    e.set_request_id(11);
    EXPECT_TRUE(raw.Send(e));
    auto reply = raw.Receive();
    EXPECT_TRUE(reply.has_value());
    return reply.value_or(v1::Envelope{});
  };
  v1::Envelope open;
  auto* spec = open.mutable_open_scene_request()->mutable_spec();
  spec->set_experiment(kSample);
  spec->add_fields("temperature");
  spec->set_nx(0);
  spec->set_ny(4);
  spec->set_nz(4);
  EXPECT_EQ(ask(open).error().field(), "spec.nx");
  spec->set_nx(4);
  spec->set_experiment("no-such-experiment");
  EXPECT_EQ(ask(open).error().code(), v1::ERROR_CODE_NOT_FOUND);
  spec->set_experiment(kSample);
  spec->mutable_plane()->set_axis(v1::AXIS_X);
  spec->mutable_plane()->set_position_m(900);
  EXPECT_EQ(ask(open).error().field(), "spec.plane.position_m");
  spec->mutable_plane()->set_position_m(100);
  open.mutable_open_scene_request()->set_lookahead_s(99);
  EXPECT_EQ(ask(open).error().field(), "lookahead_s");
  v1::Envelope close;
  close.mutable_close_scene_request()->set_scene_id(42);
  EXPECT_EQ(ask(close).error().field(), "scene_id");
  v1::Envelope playback;
  playback.mutable_playback_request()->set_scene_id(42);
  EXPECT_EQ(ask(playback).error().field(), "action");
  open.mutable_open_scene_request()->set_lookahead_s(0);
  const v1::Envelope opened = ask(open);
  ASSERT_TRUE(opened.has_open_scene_reply()) << opened.error().message();
  EXPECT_EQ(opened.open_scene_reply().grid().nx(), 1);
}

TEST_F(SceneStreamTest, ClockSyncStampsTheServersMonotonicClock) {
  auto c = Connect();
  auto estimate = c->SyncClock(8);
  ASSERT_TRUE(estimate.ok());
  EXPECT_LT(estimate->round_trip_s, 0.05);
  auto info = c->OpenScene(Section({"temperature"}, 600, 4, 4), 600);
  ASSERT_TRUE(info.ok());
  // The scene's clock was made at the server's "now" while the request was served.
  EXPECT_LE(info->playback.server_time_s, c->ServerNow() + 0.005);
  EXPECT_GE(info->playback.server_time_s, c->ServerNow() - 2.0);
}

}  // namespace
}  // namespace ts::testing

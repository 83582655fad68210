// Following a live experiment's edge end to end (issue 19): the real tunnelsight-server with a write
// token on an empty database, a live experiment made from the Memorial Tunnel sample's
// experiment.toml and sensors.csv, its readings appended in batches as a logger would. The scene
// client sees each SceneExtended (also a late row's inserted time) and the new keyframes, rides the
// edge and leaves it; the viewer's SceneStream splices its times and keeps riding; the real viewer
// renders the live edge offscreen with the marker over it; a stream that rode the edge when the
// server was killed rides it again once the server is back.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "live_edge.h"
#include "png_image.h"
#include "scene_stream.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"
#include "viewer_run.h"

namespace ts {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using client::PlaybackCommand;

const std::string kWriteToken = "live-write-token-0123456789abcdef";

fs::path Sample() { return fs::path(TS_SAMPLES_DIR) / "memorial-615b"; }

// The sample's readings.csv: its sensor columns and its rows.
struct Readings {
  std::vector<std::string> columns;
  std::vector<double> times_s;
  std::vector<std::vector<float>> rows;
};

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

Readings ReadSampleReadings() {
  Readings r;
  std::stringstream in(testing::ReadAll(Sample() / "readings.csv"));
  std::string line;
  std::getline(in, line);
  auto header = SplitCsvLine(line);
  r.columns.assign(header.begin() + 1, header.end());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto cells = SplitCsvLine(line);
    r.times_s.push_back(std::stod(cells[0]));
    std::vector<float> values(r.columns.size(), std::nanf(""));
    for (std::size_t c = 1; c < cells.size() && c <= values.size(); ++c) {
      if (!cells[c].empty()) values[c - 1] = std::stof(cells[c]);
    }
    r.rows.push_back(std::move(values));
  }
  return r;
}

// Whether `done` holds within `timeout`, asked every 20 ms.
bool Eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return done();
}

class ViewerLiveTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    temp_ = new testing::TempDir("viewer-live");
    const fs::path db = temp_->path() / "tunnelsight.db";
    ASSERT_TRUE(store::ExperimentStore::Open(db).ok());
    const fs::path tokens = temp_->path() / "tokens";
    testing::WriteAll(tokens, kWriteToken + " write\n");
    ASSERT_EQ(::chmod(tokens.c_str(), 0600), 0);
    auto server = testing::StartServer(TS_SERVER_BIN, {"--db", db.string(), "--tokens", tokens.string()},
                                       temp_->path() / "server-stderr.txt", 20s);
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    port_ = server->port;
    server_ = server->process.release();
    readings_ = new Readings(ReadSampleReadings());
  }
  static void TearDownTestSuite() {
    if (server_ != nullptr) (void)server_->Terminate(10s);
    delete server_;
    server_ = nullptr;
    delete readings_;
    readings_ = nullptr;
    delete temp_;
    temp_ = nullptr;
  }

  void SetUp() override {
    ASSERT_NE(server_, nullptr) << "the server did not start";
    client::ConnectOptions options;
    options.token = kWriteToken;
    options.client_name = "viewer-live-test";
    auto c = client::Client::Connect("127.0.0.1", port_, options);
    ASSERT_TRUE(c.ok()) << c.status().ToString();
    writer_ = std::move(*c);
  }

  // A live experiment `name` from the sample's experiment.toml and sensors.csv, no readings yet.
  void CreateLive(const std::string& name) {
    std::string toml = testing::ReadAll(Sample() / "experiment.toml");
    const std::string sample_name = "name = \"memorial-615b\"";
    const auto at = toml.find(sample_name);
    ASSERT_NE(at, std::string::npos);
    toml.replace(at, sample_name.size(), "name = \"" + name + "\"");
    client::CreateLiveRequest request;
    request.experiment_toml = toml;
    request.sensors_csv = testing::ReadAll(Sample() / "sensors.csv");
    auto created = writer_->CreateLive(request);
    ASSERT_TRUE(created.ok()) << created.status().ToString();
    ASSERT_EQ(created->experiment, name);
  }

  // Appends the sample's reading rows `rows` (indices into the sample), acknowledged.
  void Append(const std::string& name, const std::vector<std::size_t>& rows) {
    client::AppendRowsRequest request;
    request.experiment = name;
    request.columns = readings_->columns;
    request.source = "readings.csv";
    request.first_line = static_cast<std::int64_t>(rows.front()) + 2;
    for (std::size_t r : rows) {
      request.times_s.push_back(readings_->times_s[r]);
      request.values.insert(request.values.end(), readings_->rows[r].begin(), readings_->rows[r].end());
    }
    auto appended = writer_->AppendRows(request);
    ASSERT_TRUE(appended.ok()) << appended.status().ToString();
    EXPECT_EQ(appended->appended, static_cast<int>(rows.size()));
  }
  void AppendRange(const std::string& name, std::size_t from, std::size_t to) {
    std::vector<std::size_t> rows;
    for (std::size_t r = from; r < to; ++r) rows.push_back(r);
    Append(name, rows);
  }
  // The sample's times of rows [from, to).
  static std::vector<double> Times(std::size_t from, std::size_t to) {
    return {readings_->times_s.begin() + static_cast<std::ptrdiff_t>(from),
            readings_->times_s.begin() + static_cast<std::ptrdiff_t>(to)};
  }

  std::unique_ptr<client::SceneClient> ConnectScenes() {
    auto c = client::SceneClient::Connect("127.0.0.1", port_);
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    return c.ok() ? std::move(*c) : nullptr;
  }
  // Extensions of `scene`, spliced into `times`, until one reports data up to `until_s` (or, with
  // `closed`, the closing one); the last one, or nullopt on timeout.
  static std::optional<client::SceneExtension> ExtendUntil(client::SceneClient& c, std::uint32_t scene,
                                                           std::vector<double>& times, double until_s,
                                                           bool closed = false) {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < deadline) {
      auto e = c.NextSceneExtension(500ms);
      if (!e || e->scene_id != scene) continue;
      Status spliced = client::SpliceKeyframeTimes(times, e->first_index, e->keyframe_times_s);
      EXPECT_TRUE(spliced.ok()) << spliced.ToString();
      if (closed ? !e->data.live : e->data.until_s >= until_s) return e;
    }
    return std::nullopt;
  }
  // The first keyframe of `scene` at `index` standing for `time_s`, within 30 s.
  static std::optional<client::Keyframe> KeyframeAt(client::SceneClient& c, std::uint32_t scene, std::uint32_t index,
                                                    double time_s) {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < deadline) {
      auto k = c.NextKeyframe(500ms);
      if (k && k->scene_id == scene && k->index == index && k->time_s == time_s) return k;
    }
    return std::nullopt;
  }

  static client::SceneSpec SmallVolume(const std::string& experiment) {
    client::SceneSpec spec;
    spec.experiment = experiment;
    spec.nx = 16;
    spec.ny = 4;
    spec.nz = 4;
    return spec;
  }

  static inline testing::TempDir* temp_ = nullptr;
  static inline testing::ChildProcess* server_ = nullptr;
  static inline std::uint16_t port_ = 0;
  static inline Readings* readings_ = nullptr;
  std::unique_ptr<client::Client> writer_;
};

TEST_F(ViewerLiveTest, TheMetadataAndTheListSayAnExperimentIsLive) {
  CreateLive("live-metadata");
  AppendRange("live-metadata", 0, 5);
  auto m = writer_->GetMetadata("live-metadata");
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  ASSERT_TRUE(m->live.has_value());
  EXPECT_DOUBLE_EQ(m->live->readings_until_s, readings_->times_s[4]);
  EXPECT_EQ(m->live->readings_rows, 5);
  auto list = writer_->ListExperiments();
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  auto entry = std::find_if(list->begin(), list->end(), [](const auto& e) { return e.name == "live-metadata"; });
  ASSERT_NE(entry, list->end());
  EXPECT_TRUE(entry->live);
}

TEST_F(ViewerLiveTest, ASceneGrowsWithTheDataAndRidesTheEdge) {
  const std::string name = "live-scene";
  CreateLive(name);
  AppendRange(name, 0, 10);
  auto c = ConnectScenes();
  ASSERT_NE(c, nullptr);
  auto info = c->OpenScene(SmallVolume(name), readings_->times_s[0]);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  std::vector<double> times = info->keyframe_times_s;
  EXPECT_EQ(times, Times(0, 10));
  EXPECT_DOUBLE_EQ(info->playback.end_s, readings_->times_s[9]);

  auto live = c->Playback(info->scene_id, PlaybackCommand::GoLive());
  ASSERT_TRUE(live.ok()) << live.status().ToString();
  EXPECT_TRUE(live->live);
  EXPECT_DOUBLE_EQ(c->ExperimentTimeNow(*live), readings_->times_s[9]);

  AppendRange(name, 10, 20);
  auto extension = ExtendUntil(*c, info->scene_id, times, readings_->times_s[19]);
  ASSERT_TRUE(extension.has_value());
  EXPECT_EQ(times, Times(0, 20));
  EXPECT_TRUE(extension->data.live);
  EXPECT_EQ(extension->data.rows, 20);
  EXPECT_DOUBLE_EQ(extension->playback.end_s, readings_->times_s[19]);
  EXPECT_TRUE(extension->playback.live);
  EXPECT_DOUBLE_EQ(c->ExperimentTimeNow(extension->playback), readings_->times_s[19]);
  // Acknowledged just now, on the server's clock.
  EXPECT_NEAR(extension->received_server_time_s, c->ServerNow(), 10.0);
  // The clock rides the edge: the edge's keyframe comes.
  EXPECT_TRUE(KeyframeAt(*c, info->scene_id, 19, readings_->times_s[19]).has_value());

  // Scrubbed back, the clock stays where it was put while the record's end grows.
  auto back = c->Playback(info->scene_id, PlaybackCommand::Seek(readings_->times_s[12]));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_FALSE(back->live);
  AppendRange(name, 20, 25);
  extension = ExtendUntil(*c, info->scene_id, times, readings_->times_s[24]);
  ASSERT_TRUE(extension.has_value());
  EXPECT_FALSE(extension->playback.live);
  EXPECT_DOUBLE_EQ(extension->playback.end_s, readings_->times_s[24]);
  EXPECT_DOUBLE_EQ(c->ExperimentTimeNow(extension->playback), readings_->times_s[12]);

  ASSERT_TRUE(writer_->CloseLive(name).ok());
  extension = ExtendUntil(*c, info->scene_id, times, 0, /*closed=*/true);
  ASSERT_TRUE(extension.has_value()) << "no closing extension";
  EXPECT_FALSE(extension->data.live);
  EXPECT_EQ(times, Times(0, 25));
}

TEST_F(ViewerLiveTest, ALateRowInsertsItsTimeAndItsKeyframeComes) {
  const std::string name = "live-late";
  CreateLive(name);
  AppendRange(name, 0, 10);
  auto c = ConnectScenes();
  ASSERT_NE(c, nullptr);
  auto info = c->OpenScene(SmallVolume(name), readings_->times_s[0]);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  ASSERT_TRUE(c->Playback(info->scene_id, PlaybackCommand::GoLive()).ok());
  std::vector<double> times = info->keyframe_times_s;
  Append(name, {11});  // row 10 is late, within the 60 s window (the sample's rows are ~30 s apart)
  ASSERT_TRUE(ExtendUntil(*c, info->scene_id, times, readings_->times_s[11]).has_value());
  ASSERT_EQ(times.size(), 11u);
  Append(name, {10});
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  std::optional<client::SceneExtension> inserted;
  while (!inserted && std::chrono::steady_clock::now() < deadline) {
    auto e = c->NextSceneExtension(500ms);
    if (!e || e->scene_id != info->scene_id) continue;
    ASSERT_TRUE(client::SpliceKeyframeTimes(times, e->first_index, e->keyframe_times_s).ok());
    if (e->data.rows == 12) inserted = e;
  }
  ASSERT_TRUE(inserted.has_value());
  EXPECT_LE(inserted->first_index, 10u);  // not an append: the late time went in before the newest
  EXPECT_EQ(times, Times(0, 12));
  EXPECT_DOUBLE_EQ(inserted->playback.end_s, readings_->times_s[11]);
  ASSERT_TRUE(writer_->CloseLive(name).ok());
}

TEST_F(ViewerLiveTest, TheViewerStreamSplicesItsTimesAndKeepsRiding) {
  const std::string name = "live-stream";
  CreateLive(name);
  AppendRange(name, 0, 10);
  auto m = writer_->GetMetadata(name);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  std::ostringstream log;
  auto opened = viewer::SceneStream::Open("127.0.0.1", port_, {}, *m, client::Encoding::kQuant16, readings_->times_s[0],
                                          std::nullopt, &log);
  ASSERT_TRUE(opened.ok()) << opened.status().ToString();
  viewer::SceneStream& stream = **opened;
  ASSERT_TRUE(stream.live_edge().has_value());
  EXPECT_TRUE(stream.live_edge()->recording);
  EXPECT_FALSE(stream.live_edge()->received_server_s.has_value());  // no extension yet

  ASSERT_TRUE(stream.Control(PlaybackCommand::GoLive()).ok());
  EXPECT_TRUE(stream.playback().live);
  EXPECT_DOUBLE_EQ(stream.TimeNow(), readings_->times_s[9]);
  auto edge = stream.WaitForLiveEdge(30s);
  ASSERT_TRUE(edge.ok()) << edge.status().ToString();
  EXPECT_DOUBLE_EQ(*edge, readings_->times_s[9]);

  AppendRange(name, 10, 20);
  ASSERT_TRUE(Eventually([&] { return stream.keyframe_times_s().size() == 20; }, 30s));
  EXPECT_EQ(stream.keyframe_times_s(), Times(0, 20));
  EXPECT_DOUBLE_EQ(stream.TimeNow(), readings_->times_s[19]);
  ASSERT_TRUE(Eventually([&] { return stream.PairAt(readings_->times_s[19]).has_value(); }, 30s));
  ASSERT_TRUE(stream.live_edge()->received_server_s.has_value());
  auto marker = viewer::MarkLiveEdge(stream.live_edge(), stream.playback().live, stream.TimeNow(), stream.ServerNow());
  ASSERT_TRUE(marker.has_value());
  EXPECT_TRUE(marker->riding);
  EXPECT_EQ(marker->text.rfind("LIVE · data to t = ", 0), 0u) << marker->text;

  // Back in the record, then back to the edge.
  ASSERT_TRUE(stream.Control(PlaybackCommand::Seek(readings_->times_s[5])).ok());
  EXPECT_FALSE(stream.playback().live);
  marker = viewer::MarkLiveEdge(stream.live_edge(), false, stream.TimeNow(), stream.ServerNow());
  ASSERT_TRUE(marker.has_value());
  EXPECT_NE(marker->text.find("behind the newest data"), std::string::npos) << marker->text;
  ASSERT_TRUE(stream.Control(PlaybackCommand::GoLive()).ok());
  EXPECT_DOUBLE_EQ(stream.TimeNow(), readings_->times_s[19]);

  ASSERT_TRUE(writer_->CloseLive(name).ok());
  ASSERT_TRUE(Eventually([&] { return !stream.live_edge()->recording; }, 30s));
  EXPECT_TRUE(stream.last_error().empty()) << stream.last_error();
}

TEST_F(ViewerLiveTest, ASharedSessionRidesTheEdgeForEveryMember) {
  const std::string name = "live-session";
  CreateLive(name);
  AppendRange(name, 0, 10);
  auto m = writer_->GetMetadata(name);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  std::ostringstream log;
  auto open = [&](bool lead) {
    return viewer::SceneStream::Open("127.0.0.1", port_, {}, *m, client::Encoding::kQuant16, 0,
                                     viewer::StreamSession{"live-watch", lead, client::Follow::kClock}, &log);
  };
  auto lead = open(true);
  ASSERT_TRUE(lead.ok()) << lead.status().ToString();
  auto member = open(false);
  ASSERT_TRUE(member.ok()) << member.status().ToString();
  ASSERT_TRUE((*lead)->Control(PlaybackCommand::GoLive()).ok());
  ASSERT_TRUE(Eventually([&] { return (*member)->playback().live; }, 10s));
  EXPECT_DOUBLE_EQ((*member)->TimeNow(), readings_->times_s[9]);

  AppendRange(name, 10, 15);
  for (auto* stream : {lead->get(), member->get()}) {
    ASSERT_TRUE(Eventually([&] { return stream->TimeNow() == readings_->times_s[14]; }, 30s))
        << stream->TimeNow() << " " << log.str();
    // A member's clock reaches the edge through the session's state, which may come before its own
    // scene's SceneExtended with the new keyframe times (seen once under a full -j2 CI run).
    EXPECT_TRUE(Eventually([&] { return stream->keyframe_times_s() == Times(0, 15); }, 30s));
    EXPECT_EQ(stream->keyframe_times_s(), Times(0, 15));
    EXPECT_TRUE(Eventually([&] { return stream->PairAt(readings_->times_s[14]).has_value(); }, 30s));
  }
  // The lead scrubs back: the member's clock leaves the edge with it.
  ASSERT_TRUE((*lead)->Control(PlaybackCommand::Seek(readings_->times_s[3])).ok());
  ASSERT_TRUE(Eventually([&] { return !(*member)->playback().live; }, 10s));
  EXPECT_DOUBLE_EQ((*member)->TimeNow(), readings_->times_s[3]);
  ASSERT_TRUE(writer_->CloseLive(name).ok());
}

TEST_F(ViewerLiveTest, TheViewerRendersTheLiveEdgeWithItsMarker) {
  const std::string name = "live-frame";
  CreateLive(name);
  AppendRange(name, 0, 45);  // into the hot phase (~1300 s)
  const fs::path out = temp_->path() / "live-frame.png";
  auto run = viewer::testing::RunViewerBinary({TS_VIEWER_BIN, "--server", "127.0.0.1:" + std::to_string(port_),
                                               "--experiment", name, "--offscreen", "--live", "--panels", "--size",
                                               "1280x720", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto png = viewer::testing::ReadPng(out);
  ASSERT_TRUE(png.ok()) << png.status().ToString();
  // The badge across the top middle: LIVE's red (176, 18, 18) behind white text.
  int red = 0;
  for (int y = 6; y < 30; ++y) {
    for (int x = png->width / 2 - 150; x < png->width / 2 + 150; ++x) {
      const unsigned char* p = &png->rgb[(static_cast<std::size_t>(y) * png->width + x) * 3];
      if (p[0] > 150 && p[1] < 60 && p[2] < 60) ++red;
    }
  }
  EXPECT_GT(red, 500) << "no live badge at the top of " << out;
  std::error_code ignored;
  fs::copy_file(out, fs::temp_directory_path() / "ts-viewer-live-frame.png", fs::copy_options::overwrite_existing,
                ignored);
  ASSERT_TRUE(writer_->CloseLive(name).ok());
}

// The server killed (SIGKILL) under a stream riding the edge and started again on its database and
// port: the live experiment is still live, and the stream, back by itself, rides its edge again.
TEST(ViewerLiveReconnectTest, AStreamThatRodeTheEdgeRidesItAgainAfterTheServerCameBack) {
  testing::TempDir temp("viewer-live-reconnect");
  const fs::path db = temp.path() / "tunnelsight.db";
  ASSERT_TRUE(store::ExperimentStore::Open(db).ok());
  const fs::path tokens = temp.path() / "tokens";
  testing::WriteAll(tokens, kWriteToken + " write\n");
  ASSERT_EQ(::chmod(tokens.c_str(), 0600), 0);
  const std::uint16_t port = testing::UnusedPort();
  ASSERT_NE(port, 0);
  auto start = [&]() -> std::unique_ptr<testing::ChildProcess> {
    auto server = testing::ChildProcess::Start({TS_SERVER_BIN, "--db", db.string(), "--tokens", tokens.string(),
                                                "--listen", "127.0.0.1:" + std::to_string(port)},
                                               {.env = std::nullopt, .stderr_file = temp.path() / "server-stderr.txt"});
    EXPECT_TRUE(server.ok()) << server.status().ToString();
    if (!server.ok()) return nullptr;
    auto line = (*server)->WaitForLine("listening on", 20s);
    EXPECT_TRUE(line.ok()) << line.status().ToString();
    return line.ok() ? std::move(*server) : nullptr;
  };
  auto writer_for = [&]() -> std::unique_ptr<client::Client> {
    client::ConnectOptions options;
    options.token = kWriteToken;
    auto c = client::Client::Connect("127.0.0.1", port, options);
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    return c.ok() ? std::move(*c) : nullptr;
  };
  const Readings readings = ReadSampleReadings();
  auto append = [&](client::Client& writer, std::size_t from, std::size_t to) {
    client::AppendRowsRequest request;
    request.experiment = "live-reconnect";
    request.columns = readings.columns;
    for (std::size_t r = from; r < to; ++r) {
      request.times_s.push_back(readings.times_s[r]);
      request.values.insert(request.values.end(), readings.rows[r].begin(), readings.rows[r].end());
    }
    auto appended = writer.AppendRows(request);
    ASSERT_TRUE(appended.ok()) << appended.status().ToString();
  };

  auto server = start();
  ASSERT_NE(server, nullptr);
  auto writer = writer_for();
  ASSERT_NE(writer, nullptr);
  std::string toml = testing::ReadAll(Sample() / "experiment.toml");
  toml.replace(toml.find("name = \"memorial-615b\""), std::string("name = \"memorial-615b\"").size(),
               "name = \"live-reconnect\"");
  auto created = writer->CreateLive({toml, testing::ReadAll(Sample() / "sensors.csv"), {}, 0});
  ASSERT_TRUE(created.ok()) << created.status().ToString();
  append(*writer, 0, 10);
  auto m = writer->GetMetadata("live-reconnect");
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  writer.reset();

  std::ostringstream log;
  auto opened = viewer::SceneStream::Open("127.0.0.1", port, {}, *m, client::Encoding::kQuant16, 0, std::nullopt, &log);
  ASSERT_TRUE(opened.ok()) << opened.status().ToString();
  viewer::SceneStream& stream = **opened;
  ASSERT_TRUE(stream.Control(PlaybackCommand::GoLive()).ok());
  ASSERT_TRUE(stream.WaitForLiveEdge(30s).ok());

  ASSERT_EQ(::kill(server->pid(), SIGKILL), 0);
  ASSERT_TRUE(server->Wait(10s).ok());
  server.reset();
  ASSERT_TRUE(Eventually([&] { return stream.lost(); }, 10s));
  EXPECT_DOUBLE_EQ(stream.TimeNow(), readings.times_s[9]);  // frozen where it was shown
  EXPECT_FALSE(stream.playback().live);

  server = start();
  ASSERT_NE(server, nullptr);
  ASSERT_TRUE(Eventually([&] { return !stream.lost(); }, 20s)) << log.str();
  ASSERT_TRUE(Eventually([&] { return stream.playback().live; }, 10s)) << log.str();
  writer = writer_for();
  ASSERT_NE(writer, nullptr);
  append(*writer, 10, 15);
  ASSERT_TRUE(Eventually([&] { return stream.TimeNow() == readings.times_s[14]; }, 30s)) << stream.TimeNow() << "\n"
                                                                                         << log.str();
  EXPECT_EQ(stream.keyframe_times_s().size(), 15u);
  EXPECT_TRUE(Eventually([&] { return stream.PairAt(readings.times_s[14]).has_value(); }, 30s));
  ASSERT_TRUE(writer->CloseLive("live-reconnect").ok());
}

}  // namespace
}  // namespace ts

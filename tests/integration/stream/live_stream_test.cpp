// A live experiment against the real server on 127.0.0.1:0, through raw connections: created by a
// writer, grown by appends while a reader's scene follows (SceneExtended, then keyframes at the new
// times), ridden at its live edge, probed on the data so far, refused to a reader and on bad values
// without a change, and closed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stream_support.h"
#include "test_support.h"
#include "ts/testing/temp_dir.h"
#include "tunnelsight.pb.h"

namespace ts::testing {
namespace {

namespace v1 = ::tunnelsight::v1;
using namespace std::chrono_literals;

constexpr const char* kWriteToken = "write-token-0123456789";
constexpr int kSensors = 9;  // tests/data/linear-tunnel: T = 20 + 0.5 x + 10 z + 0.1 t

Result<auth::Grant> Tokens(std::string_view token) {
  if (token.empty()) return auth::Grant{auth::Role::kRead, ""};
  if (token == kWriteToken) return auth::Grant{auth::Role::kWrite, "feeder"};
  return Status::PermissionDenied("the token is not valid");
}

std::string LinearFile(const std::string& name) {
  return ReadAll(std::filesystem::path(TS_TEST_DATA_DIR) / "linear-tunnel" / name);
}

// The sensors' positions, from the bundle's sensors.csv (id,kind,quantity,unit,x,y,z).
std::vector<std::array<double, 3>> Positions() {
  std::vector<std::array<double, 3>> out;
  std::istringstream in(LinearFile("sensors.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() == 7) out.push_back({std::stod(cells[4]), std::stod(cells[5]), std::stod(cells[6])});
  }
  return out;
}

class LiveStreamTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    server_ = TestServer::Start(&error, [](server::ServerConfig& c) { c.session.authenticate = Tokens; });
    ASSERT_NE(server_, nullptr) << error;
    writer_ = std::make_unique<RawConnection>(server_->port());
    v1::Envelope hello;
    hello.set_request_id(1);
    hello.mutable_hello()->set_protocol_version(1);
    hello.mutable_hello()->set_token(kWriteToken);
    ASSERT_TRUE(writer_->Send(hello));
    auto greeted = writer_->Receive();
    ASSERT_TRUE(greeted && greeted->has_hello_reply());
    reader_ = std::make_unique<RawConnection>(server_->port());
    ASSERT_TRUE(reader_->Greet());

    v1::Envelope create;
    create.set_request_id(2);
    std::string toml = LinearFile("experiment.toml");
    toml.replace(toml.find("name = \"linear-tunnel\""), 22, "name = \"live-linear\"");
    create.mutable_create_live_request()->set_experiment_toml(toml);
    create.mutable_create_live_request()->set_sensors_csv(LinearFile("sensors.csv"));
    auto created = Ask(*writer_, create);
    ASSERT_TRUE(created.has_create_live_reply()) << created.DebugString();
    EXPECT_EQ(created.create_live_reply().sensor_count(), kSensors);
    EXPECT_EQ(created.create_live_reply().late_window_s(), 60);
  }

  // The reply to `request` (pushes before it are kept in pushes_).
  v1::Envelope Ask(RawConnection& c, const v1::Envelope& request) {
    EXPECT_TRUE(c.Send(request));
    for (;;) {
      auto got = c.Receive();
      if (!got) return v1::Envelope();
      if (got->request_id() == request.request_id()) return *got;
      pushes_.push_back(*got);
    }
  }

  // Rows at `times` of the linear field, every sensor.
  v1::Envelope Rows(std::uint64_t id, const std::vector<double>& times) {
    v1::Envelope e;
    e.set_request_id(id);
    auto* rows = e.mutable_append_rows_request();
    rows->set_experiment("live-linear");
    rows->set_source("readings.csv");
    const auto positions = Positions();
    const std::string header = LinearFile("readings.csv").substr(0, LinearFile("readings.csv").find('\n'));
    std::istringstream columns(header);
    std::string column;
    std::getline(columns, column, ',');  // time_s
    while (std::getline(columns, column, ',')) rows->add_columns(column);
    for (double t : times) {
      rows->add_times_s(t);
      for (const auto& p : positions) rows->add_values(static_cast<float>(20 + 0.5 * p[0] + 10 * p[2] + 0.1 * t));
    }
    return e;
  }

  // Pushes on the reader until `want` holds for one, or 10 s.
  std::optional<v1::Envelope> PushUntil(const std::function<bool(const v1::Envelope&)>& want) {
    for (auto it = pushes_.begin(); it != pushes_.end(); ++it) {
      if (want(*it)) {
        v1::Envelope found = *it;
        pushes_.erase(pushes_.begin(), it + 1);
        return found;
      }
    }
    pushes_.clear();
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < deadline) {
      auto got = reader_->Receive();
      if (got && want(*got)) return got;
    }
    return std::nullopt;
  }

  v1::Envelope OpenScene() {
    v1::Envelope open;
    open.set_request_id(10);
    auto* spec = open.mutable_open_scene_request()->mutable_spec();
    spec->set_experiment("live-linear");
    spec->add_fields("temperature");
    spec->set_method("pile");
    spec->set_nx(8);
    spec->set_ny(2);
    spec->set_nz(2);
    return Ask(*reader_, open);
  }

  std::unique_ptr<TestServer> server_;
  std::unique_ptr<RawConnection> writer_, reader_;
  std::vector<v1::Envelope> pushes_;
};

TEST_F(LiveStreamTest, ASceneGrowsWithTheAppendsAndKeyframesFollowAtTheNewTimes) {
  ASSERT_TRUE(Ask(*writer_, Rows(20, {0, 10})).has_append_rows_reply());
  const v1::Envelope opened = OpenScene();
  ASSERT_TRUE(opened.has_open_scene_reply()) << opened.DebugString();
  EXPECT_EQ(opened.open_scene_reply().keyframe_times_s_size(), 2);
  const v1::Envelope appended = Ask(*writer_, Rows(21, {20, 30}));
  ASSERT_TRUE(appended.has_append_rows_reply()) << appended.DebugString();
  EXPECT_EQ(appended.append_rows_reply().appended(), 2);
  EXPECT_EQ(appended.append_rows_reply().rows(), 4);
  EXPECT_EQ(appended.append_rows_reply().until_s(), 30);
  auto extended = PushUntil([](const v1::Envelope& e) { return e.has_scene_extended(); });
  ASSERT_TRUE(extended.has_value());
  EXPECT_EQ(extended->scene_extended().first_index(), 2u);
  ASSERT_EQ(extended->scene_extended().keyframe_times_s_size(), 2);
  EXPECT_EQ(extended->scene_extended().keyframe_times_s(1), 30);
  EXPECT_EQ(extended->scene_extended().playback().end_s(), 30);
  EXPECT_TRUE(extended->scene_extended().data().live());
  EXPECT_EQ(extended->scene_extended().data().rows(), 4);

  // Riding the edge: the newest keyframe comes, and the next append's too.
  v1::Envelope live;
  live.set_request_id(30);
  live.mutable_playback_request()->set_scene_id(opened.open_scene_reply().scene_id());
  live.mutable_playback_request()->set_go_live(true);
  const v1::Envelope riding = Ask(*reader_, live);
  ASSERT_TRUE(riding.has_playback_reply()) << riding.DebugString();
  EXPECT_TRUE(riding.playback_reply().playback().live());
  ASSERT_TRUE(Ask(*writer_, Rows(22, {40})).has_append_rows_reply());
  auto newest = PushUntil([](const v1::Envelope& e) { return e.has_keyframe() && e.keyframe().time_s() == 40; });
  ASSERT_TRUE(newest.has_value());
  EXPECT_EQ(newest->keyframe().index(), 4u);
  EXPECT_TRUE(newest->keyframe().playback().live());
}

TEST_F(LiveStreamTest, AProbeAnswersOnTheDataSoFarAndSaysUpToWhen) {
  ASSERT_TRUE(Ask(*writer_, Rows(20, {0, 10, 20})).has_append_rows_reply());
  v1::Envelope probe;
  probe.set_request_id(40);
  probe.mutable_probe_request()->set_experiment("live-linear");
  probe.mutable_probe_request()->set_time_s(20);
  probe.mutable_probe_request()->set_method("pile");
  probe.mutable_probe_request()->add_fields("temperature");
  auto* p = probe.mutable_probe_request()->add_points();
  p->set_x(40);
  p->set_y(0);
  p->set_z(3);
  const v1::Envelope answer = Ask(*reader_, probe);
  ASSERT_TRUE(answer.has_probe_reply()) << answer.DebugString();
  EXPECT_NEAR(answer.probe_reply().fields(0).values(0), 20 + 0.5 * 40 + 10 * 3 + 0.1 * 20, 1e-4);
  EXPECT_TRUE(answer.probe_reply().data().live());
  EXPECT_EQ(answer.probe_reply().data().until_s(), 20);
  EXPECT_EQ(answer.probe_reply().data().rows(), 3);
  EXPECT_EQ(answer.probe_reply().data().reaches_s(), 20);
  // Past the data: the answer holds the last readings and says how far the question reached.
  probe.mutable_probe_request()->set_time_s(50);
  const v1::Envelope past = Ask(*reader_, probe);
  ASSERT_TRUE(past.has_probe_reply()) << past.DebugString();
  EXPECT_EQ(past.probe_reply().data().until_s(), 20);
  EXPECT_EQ(past.probe_reply().data().reaches_s(), 50);
}

TEST_F(LiveStreamTest, AReaderMayNotAppendAndABadValueIsRefusedNamingItsLineAndColumn) {
  ASSERT_TRUE(Ask(*writer_, Rows(20, {0})).has_append_rows_reply());
  const v1::Envelope refused = Ask(*reader_, Rows(21, {10}));
  ASSERT_TRUE(refused.has_error());
  EXPECT_EQ(refused.error().code(), v1::ERROR_CODE_PERMISSION_DENIED);
  EXPECT_EQ(refused.error().field(), "token");
  v1::Envelope bad = Rows(22, {10, 20});
  bad.mutable_append_rows_request()->set_first_line(7);
  bad.mutable_append_rows_request()->set_values(kSensors + 2, std::numeric_limits<float>::infinity());
  const v1::Envelope invalid = Ask(*writer_, bad);
  ASSERT_TRUE(invalid.has_error());
  EXPECT_EQ(invalid.error().field(), "values");
  EXPECT_NE(invalid.error().message().find("readings.csv:8: column TC_10_5"), std::string::npos)
      << invalid.error().message();
  v1::Envelope meta;
  meta.set_request_id(23);
  meta.mutable_get_metadata_request()->set_experiment("live-linear");
  const v1::Envelope info = Ask(*reader_, meta);
  ASSERT_TRUE(info.has_get_metadata_reply()) << info.DebugString();
  EXPECT_TRUE(info.get_metadata_reply().live().live());
  EXPECT_EQ(info.get_metadata_reply().live().readings_rows(), 1);  // neither batch got in
}

TEST_F(LiveStreamTest, ClosingTellsTheScenesAndLeavesAnOrdinaryExperiment) {
  ASSERT_TRUE(Ask(*writer_, Rows(20, {0, 10})).has_append_rows_reply());
  ASSERT_TRUE(OpenScene().has_open_scene_reply());
  v1::Envelope close;
  close.set_request_id(50);
  close.mutable_close_live_request()->set_experiment("live-linear");
  const v1::Envelope closed = Ask(*writer_, close);
  ASSERT_TRUE(closed.has_close_live_reply()) << closed.DebugString();
  EXPECT_EQ(closed.close_live_reply().reading_rows(), 2);
  auto last =
      PushUntil([](const v1::Envelope& e) { return e.has_scene_extended() && !e.scene_extended().data().live(); });
  ASSERT_TRUE(last.has_value());
  EXPECT_FALSE(last->scene_extended().playback().live());
  v1::Envelope list;
  list.set_request_id(51);
  list.mutable_list_experiments_request();
  const v1::Envelope listed = Ask(*reader_, list);
  bool found = false;
  for (const auto& e : listed.list_experiments_reply().experiments()) {
    if (e.name() == "live-linear") {
      found = true;
      EXPECT_FALSE(e.live());
      EXPECT_EQ(e.end_time_s(), 10);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(Ask(*writer_, Rows(52, {20})).has_error());
}

}  // namespace
}  // namespace ts::testing

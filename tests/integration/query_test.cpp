// The queries end to end: the client library against the in-process server on 127.0.0.1:0, each
// answer compared with the core's answer computed here from the same database.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"
#include "ts/client/client.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"
#include "ts/store/experiment_store.h"

namespace ts::testing {
namespace {

constexpr const char* kSample = "memorial-615b";

core::Vec3 Vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

class QueryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto db = dir_.path() / "experiments.db";
    ASSERT_TRUE(MakeSampleDatabase(db).ok());
    auto store = store::ExperimentStore::Open(db);
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    auto experiment = (*store)->Load(kSample);
    ASSERT_TRUE(experiment.ok()) << experiment.status().ToString();
    experiment_ = std::make_unique<core::Experiment>(std::move(experiment).value());
    std::string error;
    server_ = TestServer::Start(&error, [&](server::ServerConfig& config) { config.db_file = db; });
    ASSERT_NE(server_, nullptr) << error;
    auto c = client::Client::Connect("127.0.0.1", server_->port());
    ASSERT_TRUE(c.ok()) << c.status().ToString();
    client_ = std::move(c).value();
  }
  core::FieldModel Model(core::InterpolationMethod method = core::InterpolationMethod::kPile) const {
    core::FieldModelOptions options;
    options.method = method;
    return core::FieldModel::Create(*experiment_, options).value();
  }
  static client::DoseRequest Walk() {
    client::DoseRequest r;
    r.experiment = kSample;
    r.waypoints = {{{640, 0, 1.6}, {}}, {{720, 0, 1.6}, {}}};
    r.speed_m_s = 1.0;
    r.start_time_s = 600;
    return r;
  }
  static core::DoseQuery CoreWalk() {
    core::DoseQuery q;
    q.route = {{{640, 0, 1.6}, {}}, {{720, 0, 1.6}, {}}};
    q.speed_m_s = 1.0;
    q.start_time_s = 600;
    return q;
  }

  TempDir dir_{"query"};
  std::unique_ptr<core::Experiment> experiment_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<client::Client> client_;
};

TEST_F(QueryTest, ProbeAnswersAsTheCore) {
  client::ProbeRequest r;
  r.experiment = kSample;
  r.time_s = 1200;
  r.fields = {"temperature", "co", "visibility"};
  r.points = {{620, 0, 6}, {100, 0, 1.6}, {700, -2, 3}};
  r.method = "rbf";
  auto got = client_->Probe(r);
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  const core::Field fields[] = {core::Field::kTemperature, core::Field::kCo, core::Field::kVisibility};
  const core::Vec3 points[] = {{620, 0, 6}, {100, 0, 1.6}, {700, -2, 3}};
  const auto want = Model(core::InterpolationMethod::kRbf).At(1200, fields, points).value();
  ASSERT_EQ(got->fields.size(), 3u);
  for (std::size_t f = 0; f < 3; ++f) {
    EXPECT_EQ(got->fields[f].name, core::FieldName(fields[f]));
    EXPECT_EQ(got->fields[f].values, want[f]);
  }
  EXPECT_EQ(got->fields[1].unit, "ppm");
}

TEST_F(QueryTest, VisibilityAnswersAsTheCore) {
  client::VisibilityRequest r;
  r.experiment = kSample;
  r.time_s = 1200;
  r.from_m = {700, 0, 1.6};
  r.direction = {-1, 0, 0};
  auto got = client_->Visibility(r);
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  const auto want = core::QueryVisibility(Model(), 1200, {700, 0, 1.6}, {-1, 0, 0}).value();
  EXPECT_EQ(got->distance_m, want.ray.distance_m);
  EXPECT_EQ(got->reason, core::RayEndName(want.ray.reason));
  EXPECT_EQ(Vec(got->end_m), want.ray.end);
  EXPECT_EQ(got->optical_depth, want.ray.optical_depth);
  EXPECT_FALSE(got->full_scale);
}

TEST_F(QueryTest, DoseAnswersAsTheCoreWithEveryStep) {
  auto got = client_->Dose(Walk());
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  const auto want = core::QueryRouteDose(Model(), CoreWalk()).value();
  EXPECT_EQ(got->totals.fed, want.dose.total.fed());
  EXPECT_EQ(got->totals.governing, core::DoseFactorName(want.dose.total.governing()));
  EXPECT_EQ(got->fed_0_3.has_value(), want.dose.fed_0_3.has_value());
  ASSERT_EQ(got->steps.size(), want.dose.steps.size());
  for (std::size_t i = 0; i < want.dose.steps.size(); ++i) {
    ASSERT_EQ(got->steps[i].time_s, want.dose.steps[i].at.time_s) << i;
    ASSERT_EQ(got->steps[i].co_ppm, want.dose.steps[i].conditions.co_ppm) << i;
    ASSERT_EQ(got->steps[i].fed, want.dose.steps[i].dose.fed()) << i;
  }
}

TEST_F(QueryTest, SweepAnswersAsTheCore) {
  client::SweepRequest r;
  r.experiment = kSample;
  r.waypoints = Walk().waypoints;
  r.speed_m_s = 1.0;
  r.from_s = 0;
  r.to_s = 1200;
  r.every_s = 300;
  auto got = client_->Sweep(r);
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  const auto want = core::QuerySweep(Model(), CoreWalk(), 0, 1200, 300).value();
  ASSERT_EQ(got->departures.size(), 5u);
  for (std::size_t i = 0; i < want.departures.size(); ++i) {
    EXPECT_EQ(got->departures[i].start_s, want.departures[i].start_s);
    EXPECT_EQ(got->departures[i].t_fed_0_3_s, want.departures[i].t_fed_0_3_s);
    EXPECT_EQ(got->departures[i].t_fed_1_s, want.departures[i].t_fed_1_s);
  }
  EXPECT_EQ(got->latest_safe_start_s, want.latest_safe_start_s);
}

TEST_F(QueryTest, SensorSeriesIsTheStoredSeries) {
  const core::Sensor& want = experiment_->sensors.at(5);
  auto got = client_->GetSensorSeries(kSample, want.id);
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  EXPECT_EQ(got->id, want.id);
  EXPECT_EQ(got->quantity, core::QuantityName(want.quantity));
  EXPECT_EQ(Vec(got->position_m), want.position);
  EXPECT_EQ(got->times_s, want.series.times_s);
  ASSERT_EQ(got->values.size(), want.series.values.size());
  for (std::size_t i = 0; i < want.series.values.size(); ++i) {
    if (std::isnan(want.series.values[i])) {
      EXPECT_TRUE(std::isnan(got->values[i])) << i;
    } else {
      EXPECT_EQ(got->values[i], want.series.values[i]) << i;
    }
  }
}

TEST_F(QueryTest, ServerStatusReportsVersionExperimentsAndRequests) {
  ASSERT_TRUE(client_->ListExperiments().ok());
  auto status = client_->GetServerStatus();
  ASSERT_TRUE(status.ok()) << status.status().ToString();
  EXPECT_EQ(status->server_version, client_->server_version());
  EXPECT_EQ(status->experiments, 1);
  EXPECT_GE(status->uptime_s, 0.0);
  EXPECT_EQ(status->requests_served, 2u);  // the list and this one
}

TEST_F(QueryTest, AnErrorReplyKeepsTheConnectionUsable) {
  client::ProbeRequest bad;
  bad.experiment = kSample;
  bad.time_s = 100;
  bad.fields = {"humidity"};
  bad.points = {{100, 0, 1}};
  auto refused = client_->Probe(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.status().message().find("'humidity'"), std::string::npos) << refused.status().message();

  auto outside = Walk();
  outside.waypoints.push_back({{900, 0, 1.6}, {}});
  EXPECT_NE(client_->Dose(outside).status().message().find("waypoint 3"), std::string::npos);
  EXPECT_EQ(client_->GetSensorSeries(kSample, "NOPE").status().code(), StatusCode::kNotFound);
  EXPECT_EQ(client_->GetSensorSeries("nope", "TC_214_A").status().code(), StatusCode::kNotFound);

  bad.fields = {"temperature"};
  auto fine = client_->Probe(bad);
  ASSERT_TRUE(fine.ok()) << fine.status().ToString();
  EXPECT_EQ(fine->fields.at(0).values.size(), 1u);
}

TEST_F(QueryTest, EachQueryIsLoggedWithItsKindAndExperiment) {
  ASSERT_TRUE(client_->Dose(Walk()).ok());
  ASSERT_FALSE(client_->GetSensorSeries(kSample, "NOPE").ok());
  const auto logs = server_->logs();
  ASSERT_EQ(logs.size(), 3u);  // hello, dose, sensor_series
  EXPECT_NE(logs[1].find(" kind=dose experiment=memorial-615b "), std::string::npos) << logs[1];
  EXPECT_NE(logs[1].find(" outcome=ok"), std::string::npos) << logs[1];
  EXPECT_NE(logs[2].find(" kind=sensor_series experiment=memorial-615b "), std::string::npos) << logs[2];
  EXPECT_NE(logs[2].find(" outcome=not_found"), std::string::npos) << logs[2];
}

}  // namespace
}  // namespace ts::testing

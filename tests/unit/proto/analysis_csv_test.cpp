// The analysis answers as CSV (ts/client/analysis_csv.h): headers with units and both clocks, empty
// cells for what is not there, several points told apart.
#include "ts/client/analysis_csv.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ts::client {
namespace {

std::string Header(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

FrontResult SmallFront() {
  FrontResult f;
  f.x_m = {0, 70};
  f.times_s = {5, 15};
  f.fronts = {{5, std::nullopt, 50}, {15, 48, 60}};
  f.arrivals = {{0, std::nullopt}, {70, 25}};
  return f;
}

TEST(AnalysisCsvTest, TheFrontHasBothClocksAndEmptyCellsWhereThereIsNone) {
  const std::string csv = FrontCsv(SmallFront(), 5);
  EXPECT_EQ(Header(csv), "time_s,since_ignition_s,upstream_x_m,downstream_x_m");
  EXPECT_NE(csv.find("\n5,0,,50\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n15,10,48,60\n"), std::string::npos) << csv;
}

TEST(AnalysisCsvTest, ArrivalsNeverReachedAreEmpty) {
  const std::string csv = ArrivalsCsv(SmallFront(), 5);
  EXPECT_EQ(Header(csv), "x_m,first_reached_s,since_ignition_s");
  EXPECT_NE(csv.find("\n0,,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n70,25,20\n"), std::string::npos) << csv;
}

HistoryResult TwoPoints() {
  HistoryResult h;
  h.times_s = {0, 60};
  h.fields = {{"temperature", "C", {20, 100, 30, NAN}},
              {"extinction", "1/m", {0, 0.5f, 0, 1}},
              {"o2", "%", {21, 20, 21, 19}},
              {"fed", "", {0, 0.1f, 0, 0.2f}}};
  return h;
}

TEST(AnalysisCsvTest, AHistorysColumnsCarryTheirUnitsAndPoints) {
  const std::string csv = HistoryCsv(TwoPoints(), 2, 0);
  EXPECT_EQ(Header(csv),
            "time_s,since_ignition_s,P1_temperature_C,P1_extinction_per_m,P1_o2_pct,P1_fed,P2_temperature_C,"
            "P2_extinction_per_m,P2_o2_pct,P2_fed");
  EXPECT_NE(csv.find("\n60,60,100,0.5,20,0.1,,1,19,0.2\n"), std::string::npos) << csv;
}

TEST(AnalysisCsvTest, OnePointsHistoryHasNoPrefix) {
  const std::string csv = HistoryCsvOfPoint(TwoPoints(), 1, 10);
  EXPECT_EQ(Header(csv), "time_s,since_ignition_s,temperature_C,extinction_per_m,o2_pct,fed");
  EXPECT_NE(csv.find("\n0,-10,30,0,21,0\n"), std::string::npos) << csv;
}

TEST(AnalysisCsvTest, ALineGivesTheDistanceAlongIt) {
  ProbeRequest line;
  line.points = {{0, 0, 1}, {3, 4, 1}};
  ProbeResult values;
  values.fields = {{"co", "ppm", {1.5, 2.25}, "measured"}};
  const std::string csv = LineCsv(line, values);
  EXPECT_EQ(Header(csv), "distance_m,x_m,y_m,z_m,co_ppm");
  EXPECT_NE(csv.find("\n5,3,4,1,2.25\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace ts::client

#include "ts/import/route.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_files.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;
using core::Waypoint;
using testing::ErrorMentions;

const fs::path kRoutes = fs::path(TS_TEST_DATA_DIR) / "import" / "routes";

std::vector<Waypoint> Parse(std::string_view text, std::string_view name = "route.csv") {
  Result<std::vector<Waypoint>> route = ParseRoute(text, name);
  EXPECT_TRUE(route.ok()) << route.status().ToString();
  return route.ok() ? *route : std::vector<Waypoint>{};
}

Status CsvError(std::string_view text) { return ParseRoute(text, "route.csv").status(); }
Status JsonError(std::string_view text) { return ParseRoute(text, "route.json").status(); }

// n waypoints along x, as CSV rows or JSON arrays.
std::string CsvRows(std::size_t n) {
  std::string text = "x_m,y_m,z_m\n";
  for (std::size_t i = 0; i < n; ++i) text += std::to_string(i) + ",0,1.6\n";
  return text;
}
std::string JsonArrays(std::size_t n) {
  std::string text = "[";
  for (std::size_t i = 0; i < n; ++i) text += (i > 0 ? ",[" : "[") + std::to_string(i) + ",0,1.6]";
  return text + "]";
}

// ---- CSV

TEST(RouteCsvTest, ReadsPositionsWithoutTimes) {
  const std::vector<Waypoint> route = Parse("x_m,y_m,z_m\n-300,0,1.6\n0,1.5e0,+2\n");
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[0].position, (core::Vec3{-300, 0, 1.6}));
  EXPECT_EQ(route[1].position, (core::Vec3{0, 1.5, 2}));
  EXPECT_FALSE(route[0].time_s.has_value());
  EXPECT_FALSE(route[1].time_s.has_value());
}

TEST(RouteCsvTest, ReadsTimesAndAllowsPauses) {
  const std::vector<Waypoint> route = Parse("x_m,y_m,z_m,t_s\n0,0,1,10\n5,0,1,12\n5,0,1,12\n");
  ASSERT_EQ(route.size(), 3u);
  EXPECT_EQ(route[0].time_s, 10.0);
  EXPECT_EQ(route[2].time_s, 12.0);
}

TEST(RouteCsvTest, AcceptsBomCrlfBlanksAroundCellsAndBlankLines) {
  const std::vector<Waypoint> route = Parse("\xEF\xBB\xBF x_m , y_m,z_m\t\r\n\r\n 1 , 2 ,3\r\n   \r\n4,5,6");
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[0].position, (core::Vec3{1, 2, 3}));
  EXPECT_EQ(route[1].position, (core::Vec3{4, 5, 6}));
}

TEST(RouteCsvTest, AcceptsQuotedCells) {
  const std::vector<Waypoint> route = Parse("\"x_m\",\"y_m\",\"z_m\"\n\"1\",\"2\",\"3\"\n");
  ASSERT_EQ(route.size(), 1u);
  EXPECT_EQ(route[0].position, (core::Vec3{1, 2, 3}));
}

TEST(RouteCsvTest, RejectsOtherHeaders) {
  for (const char* header : {"x,y,z", "x_m,y_m", "X_M,Y_M,Z_M", "x_m,y_m,z_m,t", "y_m,x_m,z_m", "x_m,y_m,z_m,t_s,v"})
    EXPECT_TRUE(ErrorMentions(CsvError(std::string(header) + "\n1,2,3\n"),
                              {"route.csv:1:", "header must be x_m,y_m,z_m or x_m,y_m,z_m,t_s", header}))
        << header;
}

TEST(RouteCsvTest, RejectsEmptyFileAndHeaderOnly) {
  EXPECT_TRUE(ErrorMentions(CsvError(""), {"route.csv: empty file"}));
  EXPECT_TRUE(ErrorMentions(CsvError(" \n\n"), {"route.csv: empty file"}));
  EXPECT_TRUE(ErrorMentions(CsvError("\nx_m,y_m,z_m\n\n"), {"route.csv:2: no waypoints"}));
}

TEST(RouteCsvTest, NamesLineAndFieldOfABadNumber) {
  const Status status = CsvError("x_m,y_m,z_m\n0,0,0\n1,1,1\n2,2,abc\n");
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(ErrorMentions(status, {"route.csv:4: field z_m: 'abc' is not a number"}));
  EXPECT_TRUE(ErrorMentions(CsvError("x_m,y_m,z_m\n1m,0,0\n"), {"route.csv:2: field x_m: '1m' is not a number"}));
}

TEST(RouteCsvTest, RejectsNonFiniteNumbers) {
  for (const char* bad : {"inf", "-inf", "nan", "NaN", "1e400"})
    EXPECT_TRUE(ErrorMentions(CsvError("x_m,y_m,z_m\n0," + std::string(bad) + ",0\n"),
                              {"route.csv:2: field y_m:", bad, "is not a number"}))
        << bad;
}

TEST(RouteCsvTest, RejectsEmptyCellsIncludingTimes) {
  EXPECT_TRUE(ErrorMentions(CsvError("x_m,y_m,z_m\n0,,0\n"), {"route.csv:2: field y_m: missing value"}));
  EXPECT_TRUE(ErrorMentions(CsvError("x_m,y_m,z_m,t_s\n0,0,0,1\n1,0,0,\n"), {"route.csv:3: field t_s: missing value"}));
}

TEST(RouteCsvTest, RejectsRowsWithTheWrongFieldCount) {
  EXPECT_TRUE(ErrorMentions(CsvError("x_m,y_m,z_m,t_s\n0,0,0,1\n1,0,0\n"), {"route.csv:3:", "expected 4 fields", "got 3"}));
  EXPECT_TRUE(ErrorMentions(CsvError("x_m,y_m,z_m\n0,0,0,1\n"), {"route.csv:2:", "expected 3 fields", "got 4"}));
}

TEST(RouteCsvTest, RejectsDecreasingTimes) {
  const Status status = CsvError("x_m,y_m,z_m,t_s\n0,0,0,5\n1,0,0,8\n2,0,0,12\n3,0,0,10\n");
  EXPECT_TRUE(ErrorMentions(status, {"route.csv:5: field t_s: time 10 is before the previous waypoint's 12"}));
}

TEST(RouteCsvTest, ReportsAnUnclosedQuote) {
  EXPECT_TRUE(ErrorMentions(CsvError("x_m,y_m,z_m\n1,\"2,3\n"), {"route.csv:2:", "never closed"}));
}

TEST(RouteCsvTest, AllowsExactlyTheWaypointLimit) {
  Result<std::vector<Waypoint>> route = ParseRoute(CsvRows(kMaxRouteWaypoints), "route.csv");
  ASSERT_TRUE(route.ok()) << route.status().ToString();
  EXPECT_EQ(route->size(), kMaxRouteWaypoints);
}

TEST(RouteCsvTest, RefusesMoreWaypointsThanTheLimit) {
  const Status status = CsvError(CsvRows(kMaxRouteWaypoints + 1));
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(ErrorMentions(status, {"route.csv:100002: more than 100000 waypoints"}));
}

// ---- JSON

TEST(RouteJsonTest, ReadsArrayOfObjectsWithAndWithoutTimes) {
  std::vector<Waypoint> route = Parse(R"([{"x_m": 1, "y_m": 2, "z_m": 3}, {"z_m": 6, "y_m": 5, "x_m": 4}])", "r.json");
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[1].position, (core::Vec3{4, 5, 6}));
  EXPECT_FALSE(route[1].time_s.has_value());
  route = Parse(R"([{"x_m": 1, "y_m": 2, "z_m": 3, "t_s": 0.5}, {"x_m": 4, "y_m": 5, "z_m": 6, "t_s": 1e3}])", "r.json");
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[0].time_s, 0.5);
  EXPECT_EQ(route[1].time_s, 1000.0);
}

TEST(RouteJsonTest, ReadsArrayOfArraysWithAndWithoutTimes) {
  std::vector<Waypoint> route = Parse("[[1, 2, 3], [-4, -5.5, 6]]", "r.json");
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[1].position, (core::Vec3{-4, -5.5, 6}));
  EXPECT_FALSE(route[0].time_s.has_value());
  route = Parse("[[1, 2, 3, 10], [4, 5, 6, 10]]", "r.json");
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[1].time_s, 10.0);
}

TEST(RouteJsonTest, ReadsWaypointsMemberAndIgnoresOtherKeys) {
  const std::vector<Waypoint> route =
      Parse(R"({"name": "escape", "notes": {"by": ["me"]}, "waypoints": [[0, 0, 1.6], [10, 0, 1.6]]})", "r.json");
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[1].position, (core::Vec3{10, 0, 1.6}));
}

TEST(RouteJsonTest, DetectsJsonAfterBomAndWhitespace) {
  const std::vector<Waypoint> route = Parse("\xEF\xBB\xBF \r\n\t[[1, 2, 3]]\r\n", "r.txt");
  ASSERT_EQ(route.size(), 1u);
  EXPECT_EQ(route[0].position, (core::Vec3{1, 2, 3}));
}

TEST(RouteJsonTest, NamesLineColumnAndWaypointOfAMissingKey) {
  const Status status = JsonError("[\n  {\"x_m\": 0, \"y_m\": 0, \"z_m\": 1},\n  {\"x_m\": 5, \"z_m\": 1}\n]");
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(ErrorMentions(status, {"route.json:3:3: waypoint 2: missing key y_m"}));
}

TEST(RouteJsonTest, RejectsValuesThatAreNotNumbers) {
  EXPECT_TRUE(ErrorMentions(JsonError(R"([{"x_m": 0, "y_m": "1", "z_m": 1}])"),
                            {"route.json:1:20: waypoint 1: field y_m: expected a number, got a string"}));
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0, 1], [0, 0, null]]"),
                            {"route.json:1:20: waypoint 2: field z_m: expected a number, got null"}));
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0, 1, true]]"), {"waypoint 1: field t_s: expected a number, got a boolean"}));
}

TEST(RouteJsonTest, RejectsUnknownKeysInAWaypoint) {
  EXPECT_TRUE(ErrorMentions(JsonError(R"([{"x_m": 0, "y_m": 0, "z_m": 1, "t": 4}])"),
                            {"route.json:1:33: waypoint 1: unknown key 't'"}));
}

TEST(RouteJsonTest, RejectsMixedForms) {
  EXPECT_TRUE(ErrorMentions(JsonError(R"([[0, 0, 1], {"x_m": 0, "y_m": 0, "z_m": 1}])"),
                            {"route.json:1:13: waypoint 2: expected an array like waypoint 1, got an object"}));
  EXPECT_TRUE(ErrorMentions(JsonError("[1, 2, 3]"), {"route.json:1:2: waypoint 1: expected an object or an array"}));
}

TEST(RouteJsonTest, RejectsArraysOfTheWrongLength) {
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0]]"), {"route.json:1:2: waypoint 1:", "got 2 elements"}));
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0, 0], [1, 1, 1, 1, 1]]"), {"waypoint 2:", "got 5 elements"}));
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0, 0], [1, 1, 1, 1]]"),
                            {"route.json:1:13: waypoint 2: expected 3 elements like waypoint 1, got 4"}));
}

TEST(RouteJsonTest, RequiresTimesOnAllWaypointsOrNone) {
  EXPECT_TRUE(ErrorMentions(JsonError(R"([{"x_m": 0, "y_m": 0, "z_m": 1, "t_s": 0}, {"x_m": 1, "y_m": 0, "z_m": 1}])"),
                            {"waypoint 2: missing key t_s"}));
  EXPECT_TRUE(ErrorMentions(JsonError(R"([{"x_m": 0, "y_m": 0, "z_m": 1}, {"x_m": 1, "y_m": 0, "z_m": 1, "t_s": 4}])"),
                            {"waypoint 2: field t_s: waypoint 1 has no time"}));
}

TEST(RouteJsonTest, RejectsDecreasingTimes) {
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0, 1, 5],\n [1, 0, 1, 12],\n [2, 0, 1, 10]]"),
                            {"route.json:3:12: waypoint 3: field t_s: time 10 is before the previous waypoint's 12"}));
}

TEST(RouteJsonTest, RejectsEmptyRoutesAndMissingWaypoints) {
  EXPECT_TRUE(ErrorMentions(JsonError("[]"), {"route.json:1:1: no waypoints"}));
  EXPECT_TRUE(ErrorMentions(JsonError(R"({"waypoints": []})"), {"route.json:1:15: no waypoints"}));
  EXPECT_TRUE(ErrorMentions(JsonError(R"({"name": "x"})"), {"route.json:1:1: missing key waypoints"}));
  EXPECT_TRUE(ErrorMentions(JsonError(R"({"waypoints": {"x_m": 1}})"),
                            {"route.json:1:15: key waypoints: expected an array, got an object"}));
}

TEST(RouteJsonTest, ReportsSyntaxErrorsWithTheFileName) {
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0, 1],\n [1, 0, 1],]"), {"route.json:2:12: trailing comma"}));
  EXPECT_TRUE(ErrorMentions(JsonError(R"([{"x_m": 0, "x_m": 1, "y_m": 0, "z_m": 1}])"), {"duplicate key 'x_m'"}));
  EXPECT_TRUE(ErrorMentions(JsonError("[[0, 0, 1e999]]"), {"route.json:1:9:", "out of the range"}));
}

TEST(RouteJsonTest, RefusesMoreWaypointsThanTheLimit) {
  EXPECT_TRUE(ParseRoute(JsonArrays(kMaxRouteWaypoints), "route.json").ok());
  const Status status = JsonError(JsonArrays(kMaxRouteWaypoints + 1));
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(ErrorMentions(status, {"route.json:1:", "more than 100000 waypoints"}));
}

TEST(RouteJsonTest, RefusesAHostileNumberOfValues) {
  std::string text = "[[0, 0, 1, 0]";
  for (int i = 0; i < 300'000; ++i) text += ",[0,0,1,0]";
  text += "]";
  EXPECT_EQ(JsonError(text).code(), StatusCode::kResourceExhausted);
}

// ---- files

TEST(RouteFileTest, CsvAndJsonFilesGiveTheSameRoute) {
  Result<std::vector<Waypoint>> csv = ReadRoute(kRoutes / "timed-walk.csv");
  Result<std::vector<Waypoint>> json = ReadRoute(kRoutes / "timed-walk.json");
  ASSERT_TRUE(csv.ok()) << csv.status().ToString();
  ASSERT_TRUE(json.ok()) << json.status().ToString();
  ASSERT_EQ(csv->size(), 4u);
  ASSERT_EQ(json->size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ((*csv)[i].position, (*json)[i].position) << i;
    EXPECT_EQ((*csv)[i].time_s, (*json)[i].time_s) << i;
  }
  EXPECT_EQ((*csv)[2].time_s, 730.0);
}

TEST(RouteFileTest, ErrorsNameTheFileAsGiven) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "walk.csv";
  testing::WriteAll(file, "x_m,y_m,z_m\n1,2,abc\n");
  EXPECT_TRUE(ErrorMentions(ReadRoute(file).status(), {file.string() + ":2: field z_m: 'abc' is not a number"}));
}

TEST(RouteFileTest, MissingFileIsNotFound) {
  testing::TempDir dir;
  EXPECT_EQ(ReadRoute(dir.path() / "absent.csv").status().code(), StatusCode::kNotFound);
}

TEST(RouteFileTest, RefusesAnOversizedFileBeforeReadingIt) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "huge.csv";
  testing::WriteAll(file, "x_m,y_m,z_m\n");
  fs::resize_file(file, kMaxRouteBytes + 1);
  const Status status = ReadRoute(file).status();
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(ErrorMentions(status, {file.string(), "at most"}));
  EXPECT_EQ(ParseRoute(std::string(kMaxRouteBytes + 1, ' '), "t.csv").status().code(), StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace ts::import

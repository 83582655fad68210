#include "store_test_support.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace ts::store::testing {
namespace {

struct Closer {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using RawDb = std::unique_ptr<sqlite3, Closer>;

RawDb OpenRaw(const std::filesystem::path& file) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
  RawDb owned(db);
  EXPECT_EQ(rc, SQLITE_OK) << "raw open of " << file << ": " << sqlite3_errstr(rc);
  return owned;
}

std::string CellText(sqlite3_stmt* stmt, int col) {
  switch (sqlite3_column_type(stmt, col)) {
    case SQLITE_NULL: return "NULL";
    case SQLITE_INTEGER: return std::to_string(sqlite3_column_int64(stmt, col));
    case SQLITE_FLOAT: return fmt::format("{:.17g}", sqlite3_column_double(stmt, col));
    case SQLITE_BLOB: {
      const auto* p = static_cast<const unsigned char*>(sqlite3_column_blob(stmt, col));
      return fmt::format("x'{:02x}'", fmt::join(p, p + sqlite3_column_bytes(stmt, col), ""));
    }
    default:
      return "'" + std::string(reinterpret_cast<const char*>(sqlite3_column_text(stmt, col))) + "'";
  }
}

// Every row of `sql`, cells separated by '|', rows by '\n'.
std::string Rows(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db);
    return {};
  }
  std::string out;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) out += (c ? "|" : "") + CellText(stmt, c);
    out += "\n";
  }
  sqlite3_finalize(stmt);
  return out;
}

}  // namespace

core::Experiment MakeExperiment(const std::string& name, std::size_t sensors, std::size_t samples) {
  core::Experiment e;
  core::ExperimentInfo& info = e.info;
  info.name = name;
  info.title = "Test " + name + " (1:10 model, 5 MW)";
  info.description = "Built in code for the store tests: 20 \xC2\xB0" "C ambient, 'quoted', \"double\".";
  info.source = "tests/unit/store";
  info.scale = "model";
  info.scale_factor = 10.0;
  info.tunnel = core::Tunnel{100.25, 8.5, 6.125, "rectangular"};
  info.fire = core::FireSource{{40.1, -0.3, 0.05}, {2.0, 1.5, 0.25}, 5000.5};
  info.ventilation = core::Ventilation{"longitudinal", -1.75, "-x"};
  info.thresholds = core::Thresholds{350.0, 8.0, 25.5};
  info.ranges = {{"temperature_c", {0.0, 800.0}}, {"co_ppm", {-1.0, 500.0}}};
  info.derivation = {{"ambient_temperature_c", 18.5}, {"soot_yield", 0.07}};

  std::vector<double> shared;
  for (std::size_t i = 0; i < samples; ++i) shared.push_back(0.1 * static_cast<double>(i) + 1.0 / 3.0);
  const core::SensorKind kinds[] = {core::SensorKind::kThermocouple, core::SensorKind::kGasAnalyser,
                                    core::SensorKind::kSmokeMeter, core::SensorKind::kVelocityProbe,
                                    core::SensorKind::kHeatFluxGauge, core::SensorKind::kPlateThermometer};
  const core::Quantity quantities[] = {core::Quantity::kTemperature, core::Quantity::kCo,
                                       core::Quantity::kExtinctionCoefficient, core::Quantity::kVelocity,
                                       core::Quantity::kHeatFlux, core::Quantity::kTemperature};
  for (std::size_t s = 0; s < sensors; ++s) {
    core::Sensor sensor;
    sensor.id = "S" + std::to_string(s);
    sensor.kind = kinds[s % 6];
    sensor.quantity = quantities[s % 6];
    sensor.position = {1.5 * static_cast<double>(s), 0.25 - 0.1 * static_cast<double>(s % 5), 5.9 - 0.01 * static_cast<double>(s)};
    sensor.series.times_s = shared;
    if (s == 0)  // a different time column: 0.5 s later
      for (double& t : sensor.series.times_s) t += 0.5;
    for (std::size_t i = 0; i < samples; ++i) {
      const bool dropout = (i + s) % 7 == 3;
      sensor.series.values.push_back(dropout ? std::numeric_limits<float>::quiet_NaN()
                                             : static_cast<float>(std::sin(0.37 * static_cast<double>(i * (s + 1))) * 100.0 + 1e-3));
    }
    e.sensors.push_back(std::move(sensor));
  }
  core::Signal hrr{"hrr_kw", {}};
  for (std::size_t i = 0; i < samples / 2 + 1; ++i) {
    hrr.series.times_s.push_back(2.0 * static_cast<double>(i));
    hrr.series.values.push_back(i == 1 ? std::numeric_limits<float>::quiet_NaN() : 1000.25f * static_cast<float>(i));
  }
  e.signals.push_back(std::move(hrr));
  return e;
}

std::string Dump(const std::filesystem::path& db_file) {
  RawDb db = OpenRaw(db_file);
  if (!db) return {};
  std::string out = Rows(db.get(), "SELECT type, name, sql FROM sqlite_master ORDER BY name");
  sqlite3_stmt* tables = nullptr;
  sqlite3_prepare_v2(db.get(), "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", -1, &tables,
                     nullptr);
  std::vector<std::string> names;
  while (sqlite3_step(tables) == SQLITE_ROW)
    names.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(tables, 0)));
  sqlite3_finalize(tables);
  for (const std::string& name : names)
    out += "== " + name + "\n" + Rows(db.get(), "SELECT * FROM \"" + name + "\" ORDER BY rowid");
  return out;
}

std::string QueryText(const std::filesystem::path& db_file, const std::string& sql) {
  RawDb db = OpenRaw(db_file);
  if (!db) return {};
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db.get());
    return {};
  }
  std::string out;
  if (sqlite3_step(stmt) == SQLITE_ROW && sqlite3_column_type(stmt, 0) != SQLITE_NULL)
    out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  sqlite3_finalize(stmt);
  return out;
}

void ExecRaw(const std::filesystem::path& db_file, const std::string& sql) {
  RawDb db = OpenRaw(db_file);
  if (!db) return;
  char* error = nullptr;
  const int rc = sqlite3_exec(db.get(), sql.c_str(), nullptr, nullptr, &error);
  EXPECT_EQ(rc, SQLITE_OK) << sql << ": " << (error != nullptr ? error : "");
  sqlite3_free(error);
}

void MakeForeignDatabase(const std::filesystem::path& db_file) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_file.c_str(), &db), SQLITE_OK) << db_file;
  EXPECT_EQ(sqlite3_exec(db, "CREATE TABLE notes (text TEXT)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
}

}  // namespace ts::store::testing

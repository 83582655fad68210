// The analysis answers as CSV text (issue 18), one format for the CLI's output and the viewer's saved
// files: a header whose columns say their units, then one row per time or point; both clocks
// (experiment time and time since ignition); an empty cell where there is no value (a front not in
// the tunnel, a level never reached, a missing sample); numbers written shortest-exact (fmt "{}").
// Pure, thread-safe.
#pragma once

#include <cstddef>
#include <string>

#include "ts/client/client.h"

namespace ts::client {

// "temperature_C", "extinction_per_m", "o2_pct", "fed": a field's column with its unit, in
// characters a spreadsheet takes as a name.
std::string CsvColumn(const std::string& name, const std::string& unit);

// "time_s,since_ignition_s,upstream_x_m,downstream_x_m", one row per time of the front.
std::string FrontCsv(const FrontResult& front, double ignition_s);
// "x_m,first_reached_s,since_ignition_s", one row per point: when the level is first reached there.
std::string ArrivalsCsv(const FrontResult& front, double ignition_s);
// "time_s,since_ignition_s,temperature_C,...", one row per time; with several points each column
// starts with its point ("P1_temperature_C", "P2_...").
std::string HistoryCsv(const HistoryResult& history, std::size_t points, double ignition_s);
// The same for one of the points, its columns without a prefix.
std::string HistoryCsvOfPoint(const HistoryResult& history, std::size_t point, double ignition_s);
// "distance_m,x_m,y_m,z_m,temperature_C,...": a probe of points along a line, one row per point.
std::string LineCsv(const ProbeRequest& line, const ProbeResult& values);

}  // namespace ts::client

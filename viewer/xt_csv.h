// The analysis panels' numbers as CSV text (issue 18), a header with units first, one row per
// line, an empty cell where there is no value (a front not in the tunnel, a level never reached, a
// missing sample); numbers written shortest-exact (fmt "{}"). Pure, thread-safe.
#pragma once

#include <string>

#include "ts/client/client.h"

namespace ts::viewer {

// "time_s,upstream_x_m,downstream_x_m", one row per time of the front.
std::string FrontCsv(const client::FrontResult& front);
// "x_m,arrival_time_s", one row per x: when the level is first reached there.
std::string ArrivalsCsv(const client::FrontResult& front);

// "temperature_C", "extinction_per_m", "o2_pct", "fed": a field's column with its unit, in
// characters a spreadsheet takes as a name.
std::string HistoryColumn(const client::HistoryField& field);
// "time_s,temperature_C,...": point `point`'s values of every field, one row per time.
std::string HistoryCsv(const client::HistoryResult& result, std::size_t point = 0);

}  // namespace ts::viewer

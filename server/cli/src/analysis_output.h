// The printers of the analysis commands (analysis_commands.h): CSV with a header of units (history,
// line, front --csv), readable tables (front, compare) and --json, from the client library's answers.
// Pure: they only write to `out`.
#pragma once

#include <ostream>
#include <string>

#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::cli {

void PrintHistory(const client::HistoryRequest& q, const client::HistoryResult& h, double ignition_s, bool json,
                  std::ostream& out);
void PrintLine(const client::ProbeRequest& q, const client::ProbeResult& p, double ignition_s, bool json,
               std::ostream& out);

enum class FrontFormat { kText, kCsv, kArrivalsCsv, kJson };
void PrintFront(const client::FrontRequest& q, const client::FrontResult& f, double ignition_s, FrontFormat format,
                std::ostream& out);

enum class CompareFormat { kText, kCsv, kJson };
void PrintCompare(const client::CompareRequest& q, const client::CompareResult& c, CompareFormat format,
                  std::ostream& out);

// The peaks' rise above the baseline, B (predicted) against A (measured), one panel per quantity,
// with the line of equality and the +-band_pct % lines, as a PNG at `path`. kIoError naming it.
Status WriteComparePlot(const client::CompareRequest& q, const client::CompareResult& c, double band_pct,
                        const std::string& path);

}  // namespace ts::cli

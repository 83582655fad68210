// Saving the analysis panels (issue 18): the x–t panel as PREFIX.png with the front as PREFIX.csv
// and the arrivals as PREFIX-arrivals.csv; a point's history as CSV (ts/client/analysis_csv.h: the CLI's format), with
// its plot as PNG beside it where one is given. Files are written whole (a temporary file, then renamed), their folders
// made when missing. Thread-safe (no state). Failure: kIoError naming the file.
#pragma once

#include <filesystem>
#include <string>

#include "ts/client/client.h"
#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::viewer {

// PREFIX with ".png" and so on appended (PREFIX "var/front" gives var/front.png).
std::filesystem::path WithSuffix(const std::filesystem::path& prefix, const std::string& suffix);

// `ignition_s`: the experiment's, for the CSVs' time since ignition (ts/client/analysis_csv.h).
Status SaveFront(const std::filesystem::path& prefix, const client::FrontResult& front, double ignition_s,
                 const render::Image& panel);
// The history's first point.
Status SaveHistoryCsv(const std::filesystem::path& path, const client::HistoryResult& history, double ignition_s);

// `folder`/`stem`-NNNN for the first NNNN (from 0001) with no `folder`/`stem`-NNNN`probe` file.
std::filesystem::path NextFreePrefix(const std::filesystem::path& folder, const std::string& stem,
                                     const std::string& probe);

}  // namespace ts::viewer

#include "xt_save.h"

#include <fmt/format.h>

#include "png_writer.h"
#include "tour_writer.h"
#include "ts/client/analysis_csv.h"

namespace ts::viewer {

std::filesystem::path WithSuffix(const std::filesystem::path& prefix, const std::string& suffix) {
  std::filesystem::path out = prefix;
  out += suffix;
  return out;
}

Status SaveFront(const std::filesystem::path& prefix, const client::FrontResult& front, double ignition_s,
                 const render::Image& panel) {
  TS_RETURN_IF_ERROR(WritePng(panel, WithSuffix(prefix, ".png")));
  TS_RETURN_IF_ERROR(WriteFileWhole(WithSuffix(prefix, ".csv"), client::FrontCsv(front, ignition_s)));
  return WriteFileWhole(WithSuffix(prefix, "-arrivals.csv"), client::ArrivalsCsv(front, ignition_s));
}

Status SaveHistoryCsv(const std::filesystem::path& path, const client::HistoryResult& history, double ignition_s) {
  return WriteFileWhole(path, client::HistoryCsvOfPoint(history, 0, ignition_s));
}

std::filesystem::path NextFreePrefix(const std::filesystem::path& folder, const std::string& stem,
                                     const std::string& probe) {
  for (int n = 1;; ++n) {
    std::filesystem::path prefix = folder / fmt::format("{}-{:04}", stem, n);
    std::error_code ec;
    if (!std::filesystem::exists(WithSuffix(prefix, probe), ec)) return prefix;
  }
}

}  // namespace ts::viewer

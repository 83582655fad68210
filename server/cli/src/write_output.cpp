#include "write_output.h"

#include "json_text.h"
#include "json_values.h"
#include "text_format.h"

namespace ts::cli {

void PrintImported(const store::ExperimentSummary& e, const std::vector<std::string>& notes, const std::string& where,
                   bool json, std::ostream& out) {
  if (json) {
    out << JsonText({{"imported", SummaryJson(e)}, {"notes", notes}}) << "\n";
    return;
  }
  for (const auto& n : notes) out << "note: " << n << "\n";
  out << "imported " << e.name << ": " << e.sensor_count << " sensors, t = " << Fixed(e.start_time_s, 1) << " .. "
      << Fixed(e.end_time_s, 1) << " s, " << where << "\n";
}

void PrintDeleted(const std::string& name, bool json, std::ostream& out) {
  if (json) {
    out << JsonText({{"deleted", name}}) << "\n";
    return;
  }
  out << "deleted " << name << "\n";
}

std::string ProgressLine::Text(const std::string& name, std::uint64_t sent, std::uint64_t total) {
  const bool mb = total >= 1'000'000;
  const double unit = mb ? 1e6 : 1e3;
  const int percent = total == 0 ? 100 : static_cast<int>(static_cast<double>(sent) * 100.0 / static_cast<double>(total));
  return "uploading " + name + ": " + Fixed(static_cast<double>(sent) / unit, 1) + " / " +
         Fixed(static_cast<double>(total) / unit, 1) + (mb ? " MB (" : " kB (") + std::to_string(percent) + " %)";
}

void ProgressLine::Update(std::uint64_t sent, std::uint64_t total) {
  if (terminal_) {
    // Trailing spaces wipe what a longer earlier line left.
    err_ << "\r" << Text(name_, sent, total) << "   " << std::flush;
    open_ = true;
    return;
  }
  const int tenths = total == 0 ? 10 : static_cast<int>(sent * 10 / total);
  if (tenths <= tenths_shown_) return;
  tenths_shown_ = tenths;
  err_ << Text(name_, sent, total) << "\n" << std::flush;
}

void ProgressLine::Finish() {
  if (open_) err_ << "\n" << std::flush;
  open_ = false;
}

}  // namespace ts::cli

#include "soak_report.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

namespace ts::soak {
namespace {

std::string F(double v, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << v;
  return out.str();
}

std::string Opt(const std::optional<double>& v) { return v ? F(*v, 1) : "n/a"; }

std::string Cell(std::string s) {
  for (char& c : s) {
    if (c == '|' || c == '\n') c = ' ';
  }
  return s;
}

}  // namespace

double Quantile(std::vector<double>& values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(i, values.size() - 1)];
}

std::string RowHeader() {
  return "| t (s) | RSS (MiB) | peak RSS (MiB) | connections | keyframes/s | MiB/s | probes/s | visibility/s | "
         "doses/s | query p50 (ms) | p99 (ms) | max (ms) | errors | frames computed/s | keyframes sent/s | "
         "server cores | soak cores | other cores |\n"
         "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
}

std::string FormatRow(const SampleRow& r) {
  std::ostringstream out;
  out << "| " << F(r.at_s, 0) << " | " << Opt(r.rss_mib) << " | " << Opt(r.hwm_mib) << " | "
      << (r.connections ? std::to_string(*r.connections) : "n/a") << " | " << F(r.keyframes_per_s, 1) << " | "
      << F(r.mib_per_s, 1);
  for (double q : r.queries_per_s) out << " | " << F(q, 1);
  out << " | " << F(r.p50_ms, 2) << " | " << F(r.p99_ms, 2) << " | " << F(r.max_ms, 1) << " | " << r.errors << " | "
      << Opt(r.frames_computed_per_s) << " | " << Opt(r.keyframes_sent_per_s) << " | " << Opt(r.server_cores) << " | "
      << F(r.soak_cores, 2) << " | " << F(r.other_cores, 2) << " |\n";
  return out.str();
}

std::string FormatReport(const SoakSummary& s, const std::vector<SampleRow>& rows,
                         const std::vector<ErrorRecord>& errors) {
  std::ostringstream out;
  out << "# Soak: " << s.setup << "\n\n## Over time\n\n" << RowHeader();
  for (const auto& r : rows) out << FormatRow(r);
  std::optional<double> rss_first, rss_min, rss_max, rss_last;
  for (const auto& r : rows) {
    if (!r.rss_mib) continue;
    if (!rss_first) rss_first = rss_min = rss_max = r.rss_mib;
    rss_min = std::min(*rss_min, *r.rss_mib);
    rss_max = std::max(*rss_max, *r.rss_mib);
    rss_last = r.rss_mib;
  }
  const double secs = std::max(s.seconds, 1e-9);
  out << "\n## Summary\n\n| what | value |\n|---|---:|\n";
  out << "| duration (s) | " << F(s.seconds, 1) << " |\n";
  out << "| keyframes | " << s.keyframes << " (" << F(static_cast<double>(s.keyframes) / secs, 1) << "/s) |\n";
  out << "| keyframe bytes (MiB) | " << F(static_cast<double>(s.keyframe_bytes) / (1 << 20), 1) << " ("
      << F(static_cast<double>(s.keyframe_bytes) / (1 << 20) / secs, 1) << " MiB/s) |\n";
  for (int k = 0; k < kQueryKinds; ++k) {
    out << "| " << QueryName(k) << " queries | " << s.queries[k] << " ("
        << F(static_cast<double>(s.queries[k]) / secs, 1) << "/s) |\n";
  }
  out << "| query latency p50 / p99 / max (ms) | " << F(s.p50_ms, 2) << " / " << F(s.p99_ms, 2) << " / "
      << F(s.max_ms, 1) << " |\n";
  out << "| server RSS first / min / max / last (MiB) | " << Opt(rss_first) << " / " << Opt(rss_min) << " / "
      << Opt(rss_max) << " / " << Opt(rss_last) << " |\n";
  out << "| stalls (10 s without a keyframe) / recovered / clients | " << s.stalls << " / " << s.recoveries << " / "
      << s.stalled_clients << " |\n";
  out << "| longest gap between keyframes (s) | " << F(s.longest_gap_s, 1)
      << (s.longest_gap_client >= 0 ? " (client " + std::to_string(s.longest_gap_client) + ")" : "") << " |\n";
  out << "| clients without a keyframe in the last 10 s | " << s.silent_at_end << " |\n";
  out << "| reconnects | " << s.reconnects << " |\n| errors | " << errors.size() << " |\n";
  out << "\n## Errors\n\n";
  if (errors.empty()) {
    out << "None.\n";
    return out.str();
  }
  std::map<std::pair<std::string, std::string>, int> counts;
  for (const auto& e : errors) counts[{e.operation, e.message}]++;
  out << "| operation | message | count |\n|---|---|---:|\n";
  for (const auto& [key, n] : counts) out << "| " << key.first << " | " << Cell(key.second) << " | " << n << " |\n";
  out << "\n| t (s) | client | operation | message |\n|---:|---:|---|---|\n";
  for (const auto& e : errors) {
    out << "| " << F(e.at_s, 2) << " | " << e.client << " | " << e.operation << " | " << Cell(e.message) << " |\n";
  }
  return out.str();
}

}  // namespace ts::soak

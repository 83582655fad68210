#include "status_command.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

#include "json_text.h"
#include "text_format.h"
#include "ts/json.h"
#include "ts/text_pad.h"

namespace ts::cli {
namespace {

// The share of frame lookups the cache answered without computing; NaN before the first lookup.
double HitRate(const client::ServerStatus& s) {
  if (s.frame_cache_lookups == 0) return std::nan("");
  const auto hits = s.frame_cache_lookups - std::min(s.frame_cache_lookups, s.frames_computed);
  return static_cast<double>(hits) / static_cast<double>(s.frame_cache_lookups);
}

double MeanMs(const client::RequestCount& c) {
  return c.count == 0 ? std::nan("") : c.total_ms / static_cast<double>(c.count);
}

// "512 bytes", "1.5 KiB", "12.3 MiB", "2.25 GiB".
std::string Bytes(std::uint64_t n) {
  const double v = static_cast<double>(n);
  if (n < 1024) return fmt::format("{} bytes", n);
  if (n < (std::uint64_t{1} << 20)) return Fixed(v / 1024, 1) + " KiB";
  if (n < (std::uint64_t{1} << 30)) return Fixed(v / (1 << 20), 1) + " MiB";
  return Fixed(v / (1 << 30), 2) + " GiB";
}

// "12.3 s", "4 min 05 s", "1 h 02 min 05 s", "3 d 04 h 05 min".
std::string Duration(double s) {
  if (!std::isfinite(s) || s < 60) return Fixed(s, 1) + " s";
  const auto total = static_cast<std::uint64_t>(s);
  const std::uint64_t d = total / 86400, h = total / 3600 % 24, m = total / 60 % 60, sec = total % 60;
  if (d > 0) return fmt::format("{} d {:02} h {:02} min", d, h, m);
  if (h > 0) return fmt::format("{} h {:02} min {:02} s", h, m, sec);
  return fmt::format("{} min {:02} s", m, sec);
}

Json StatusJson(const client::ServerStatus& s) {
  Json requests = Json::array();
  for (const client::RequestCount& c : s.requests) {
    requests.push_back({{"kind", c.kind},
                        {"outcome", c.outcome},
                        {"count", c.count},
                        {"total_ms", c.total_ms},
                        {"mean_ms", MeanMs(c)}});
  }
  return {{"server_version", s.server_version},
          {"uptime_s", s.uptime_s},
          {"connections", s.connections ? Json(*s.connections) : Json(nullptr)},
          {"sessions", s.sessions},
          {"scenes", s.scenes},
          {"experiments", s.experiments},
          {"live_experiments", s.live_experiments},
          {"requests_served", s.requests_served},
          {"keyframes_sent", s.keyframes_sent},
          {"frames_computed", s.frames_computed},
          {"frame_cache_bytes", s.frame_cache_bytes},
          {"frame_cache_lookups", s.frame_cache_lookups},
          {"frame_cache_hit_rate", HitRate(s)},  // null before the first lookup
          {"resident_bytes", s.resident_bytes == 0 ? Json(nullptr) : Json(s.resident_bytes)},
          {"requests", std::move(requests)}};
}

void StatusText(const client::ServerStatus& s, const std::string& where, std::ostream& out) {
  const auto line = [&out](std::string_view name, const std::string& value) {
    out << PadRight(std::string(name), 13) << value << "\n";
  };
  line("server", s.server_version + " " + where);
  line("uptime", Duration(s.uptime_s));
  line("connections", s.connections ? std::to_string(*s.connections) : "- (not counted)");
  line("sessions", std::to_string(s.sessions));
  line("scenes", std::to_string(s.scenes));
  line("experiments", fmt::format("{} ({} live)", s.experiments, s.live_experiments));
  line("keyframes", fmt::format("{} sent", s.keyframes_sent));
  line("frames", fmt::format("{} computed of {} looked up", s.frames_computed, s.frame_cache_lookups));
  const double rate = HitRate(s);
  line("frame cache",
       Bytes(s.frame_cache_bytes) + ", hit rate " + (std::isnan(rate) ? "-" : Fixed(100 * rate, 1) + " %"));
  line("memory", s.resident_bytes == 0 ? "- (unknown)" : Bytes(s.resident_bytes) + " resident");
  out << "\n";
  if (s.requests.empty()) {
    out << "no requests answered yet\n";
    return;
  }
  out << fmt::format("{:<24} {:<20} {:>10} {:>10}\n", "KIND", "OUTCOME", "COUNT", "MEAN_MS");
  for (const client::RequestCount& c : s.requests) {
    out << fmt::format("{} {} {:>10} {:>10}\n", PadRight(c.kind, 24), PadRight(c.outcome, 20), c.count,
                       Fixed(MeanMs(c), 3));
  }
}

}  // namespace

bool IsStatusCommand(std::string_view command) { return command == "status"; }

Status RunStatusCommand(const Arguments& args, ClientSource& source, std::ostream& out) {
  auto client = source.Connection();
  if (!client.ok()) return client.status();  // already phrased for the user
  auto status = (*client)->GetServerStatus();
  if (!status.ok()) return source.Failure(status.status());
  PrintStatus(*status, source.Where(), args.flags.count("json") > 0, out);
  return Status::Ok();
}

void PrintStatus(const client::ServerStatus& status, const std::string& where, bool json, std::ostream& out) {
  if (json) {
    out << JsonText(StatusJson(status)) << "\n";
  } else {
    StatusText(status, where, out);
  }
}

}  // namespace ts::cli

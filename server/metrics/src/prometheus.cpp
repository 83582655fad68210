#include "ts/metrics/prometheus.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

namespace ts::metrics {
namespace {

// A sample value as Prometheus reads it: the shortest form that reads back to the same double.
std::string Number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  return fmt::format("{}", v);
}

class Text {
 public:
  void Family(std::string_view name, std::string_view type, std::string_view help) {
    fmt::format_to(std::back_inserter(out_), "# HELP {} {}\n# TYPE {} {}\n", name, help, name, type);
  }
  void Sample(std::string_view name, std::string_view labels, std::string_view value) {
    if (labels.empty()) {
      fmt::format_to(std::back_inserter(out_), "{} {}\n", name, value);
    } else {
      fmt::format_to(std::back_inserter(out_), "{}{{{}}} {}\n", name, labels, value);
    }
  }
  void Gauge(std::string_view name, std::string_view help, std::uint64_t value) {
    Family(name, "gauge", help);
    Sample(name, "", fmt::format("{}", value));
  }
  void Counter(std::string_view name, std::string_view help, std::uint64_t value) {
    Family(name, "counter", help);
    Sample(name, "", fmt::format("{}", value));
  }
  std::string Take() { return std::move(out_); }

 private:
  std::string out_;
};

std::string Label(std::string_view name, std::string_view value) {
  return fmt::format("{}={}", name, PrometheusLabelValue(value));
}

}  // namespace

std::string PrometheusLabelValue(std::string_view value) {
  std::string out = "\"";
  for (char c : value) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '"') {
      out += "\\\"";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  out += '"';
  return out;
}

std::string PrometheusText(const Snapshot& s) {
  Text t;
  t.Family("tunnelsight_build_info", "gauge", "The server's version, as a label; the value is always 1.");
  t.Sample("tunnelsight_build_info", Label("version", s.version), "1");
  t.Family("tunnelsight_uptime_seconds", "gauge", "Seconds since the server started.");
  t.Sample("tunnelsight_uptime_seconds", "", Number(s.uptime_s));
  if (s.connections) t.Gauge("tunnelsight_connections", "Client connections open now.", *s.connections);
  t.Gauge("tunnelsight_sessions", "Shared viewing sessions alive now.", s.stream.sessions);
  t.Gauge("tunnelsight_scenes", "Scenes open now.", s.stream.scenes);
  t.Gauge("tunnelsight_experiments", "Experiments stored.", s.experiments);
  t.Gauge("tunnelsight_live_experiments", "Stored experiments being recorded now.", s.live_experiments);
  t.Counter("tunnelsight_keyframes_sent_total", "Keyframes pushed to clients since start.", s.stream.keyframes_sent);
  t.Counter("tunnelsight_frames_computed_total", "Field frames computed since start (the frame cache's misses).",
            s.stream.frames_computed);
  t.Counter("tunnelsight_frame_cache_lookups_total",
            "Field frames asked of the frame cache since start; hits are lookups less frames computed.",
            s.stream.frame_cache_lookups);
  t.Gauge("tunnelsight_frame_cache_bytes", "Bytes the frame cache holds now (values and encodings).",
          s.stream.frame_cache_bytes);
  t.Gauge("tunnelsight_resident_memory_bytes", "The server process's resident memory.", s.resident_bytes);

  t.Family("tunnelsight_requests_total", "counter", "Requests answered since start, by kind and outcome.");
  for (const RequestCount& r : s.requests) {
    t.Sample("tunnelsight_requests_total", Label("kind", r.kind) + "," + Label("outcome", r.outcome),
             fmt::format("{}", r.count));
  }
  constexpr std::string_view kDuration = "tunnelsight_request_duration_seconds";
  t.Family(kDuration, "histogram", "Seconds from a request's arrival to its reply, by kind.");
  for (const LatencyHistogram& h : s.latencies) {
    const std::string kind = Label("kind", h.kind);
    std::uint64_t cumulative = 0;
    for (std::size_t i = 0; i < kLatencyBuckets; ++i) {
      cumulative += h.buckets[i];
      const std::string le = i < kLatencyBoundsMs.size() ? Number(kLatencyBoundsMs[i] / 1000) : "+Inf";
      t.Sample(fmt::format("{}_bucket", kDuration), kind + "," + Label("le", le), fmt::format("{}", cumulative));
    }
    t.Sample(fmt::format("{}_sum", kDuration), kind, Number(h.sum_ms / 1000));
    t.Sample(fmt::format("{}_count", kDuration), kind, fmt::format("{}", h.count));
  }
  return t.Take();
}

}  // namespace ts::metrics

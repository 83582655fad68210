// The Prometheus text exposition format (0.0.4) of a snapshot, byte for byte.
#include "ts/metrics/prometheus.h"

#include <gtest/gtest.h>

namespace ts::metrics {
namespace {

Snapshot Small() {
  Snapshot s;
  s.version = "tunnelsight-server/0.1.0";
  s.uptime_s = 12.5;
  s.connections = 3;
  s.experiments = 4;
  s.live_experiments = 1;
  s.resident_bytes = 1048576;
  s.stream = {2, 1, 40, 12, 65536, 48};
  s.requests = {{"dose", "not_found", 1, 0.75}, {"dose", "ok", 2, 3000}};
  LatencyHistogram h;
  h.kind = "dose";
  h.buckets[1] = 1;   // 0.75 ms: le 0.001
  h.buckets[11] = 2;  // 1500 ms each: le 2.5
  h.count = 3;
  h.sum_ms = 3000.75;
  s.latencies = {h};
  return s;
}

TEST(PrometheusTextTest, WritesEveryFamilyWithHelpTypeAndBaseUnits) {
  EXPECT_EQ(PrometheusText(Small()),
            "# HELP tunnelsight_build_info The server's version, as a label; the value is always 1.\n"
            "# TYPE tunnelsight_build_info gauge\n"
            "tunnelsight_build_info{version=\"tunnelsight-server/0.1.0\"} 1\n"
            "# HELP tunnelsight_uptime_seconds Seconds since the server started.\n"
            "# TYPE tunnelsight_uptime_seconds gauge\n"
            "tunnelsight_uptime_seconds 12.5\n"
            "# HELP tunnelsight_connections Client connections open now.\n"
            "# TYPE tunnelsight_connections gauge\n"
            "tunnelsight_connections 3\n"
            "# HELP tunnelsight_sessions Shared viewing sessions alive now.\n"
            "# TYPE tunnelsight_sessions gauge\n"
            "tunnelsight_sessions 1\n"
            "# HELP tunnelsight_scenes Scenes open now.\n"
            "# TYPE tunnelsight_scenes gauge\n"
            "tunnelsight_scenes 2\n"
            "# HELP tunnelsight_experiments Experiments stored.\n"
            "# TYPE tunnelsight_experiments gauge\n"
            "tunnelsight_experiments 4\n"
            "# HELP tunnelsight_live_experiments Stored experiments being recorded now.\n"
            "# TYPE tunnelsight_live_experiments gauge\n"
            "tunnelsight_live_experiments 1\n"
            "# HELP tunnelsight_keyframes_sent_total Keyframes pushed to clients since start.\n"
            "# TYPE tunnelsight_keyframes_sent_total counter\n"
            "tunnelsight_keyframes_sent_total 40\n"
            "# HELP tunnelsight_frames_computed_total Field frames computed since start (the frame cache's misses).\n"
            "# TYPE tunnelsight_frames_computed_total counter\n"
            "tunnelsight_frames_computed_total 12\n"
            "# HELP tunnelsight_frame_cache_lookups_total Field frames asked of the frame cache since start; hits "
            "are lookups less frames computed.\n"
            "# TYPE tunnelsight_frame_cache_lookups_total counter\n"
            "tunnelsight_frame_cache_lookups_total 48\n"
            "# HELP tunnelsight_frame_cache_bytes Bytes the frame cache holds now (values and encodings).\n"
            "# TYPE tunnelsight_frame_cache_bytes gauge\n"
            "tunnelsight_frame_cache_bytes 65536\n"
            "# HELP tunnelsight_resident_memory_bytes The server process's resident memory.\n"
            "# TYPE tunnelsight_resident_memory_bytes gauge\n"
            "tunnelsight_resident_memory_bytes 1048576\n"
            "# HELP tunnelsight_requests_total Requests answered since start, by kind and outcome.\n"
            "# TYPE tunnelsight_requests_total counter\n"
            "tunnelsight_requests_total{kind=\"dose\",outcome=\"not_found\"} 1\n"
            "tunnelsight_requests_total{kind=\"dose\",outcome=\"ok\"} 2\n"
            "# HELP tunnelsight_request_duration_seconds Seconds from a request's arrival to its reply, by kind.\n"
            "# TYPE tunnelsight_request_duration_seconds histogram\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.0005\"} 0\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.001\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.0025\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.005\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.01\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.025\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.05\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.1\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.25\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"0.5\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"1\"} 1\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"2.5\"} 3\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"5\"} 3\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"10\"} 3\n"
            "tunnelsight_request_duration_seconds_bucket{kind=\"dose\",le=\"+Inf\"} 3\n"
            "tunnelsight_request_duration_seconds_sum{kind=\"dose\"} 3.00075\n"
            "tunnelsight_request_duration_seconds_count{kind=\"dose\"} 3\n");
}

TEST(PrometheusTextTest, LeavesOutConnectionsWhenNobodyCountsThem) {
  Snapshot s = Small();
  s.connections.reset();
  EXPECT_EQ(PrometheusText(s).find("tunnelsight_connections"), std::string::npos);
}

TEST(PrometheusTextTest, EscapesLabelValues) {
  EXPECT_EQ(PrometheusLabelValue("a\\b\"c\nd"), "\"a\\\\b\\\"c\\nd\"");
  Snapshot s;
  s.version = "v\"1\"";
  EXPECT_NE(PrometheusText(s).find("tunnelsight_build_info{version=\"v\\\"1\\\"\"} 1\n"), std::string::npos);
}

TEST(PrometheusTextTest, AnEmptySnapshotStillDeclaresTheRequestFamilies) {
  const std::string text = PrometheusText(Snapshot{});
  EXPECT_NE(text.find("# TYPE tunnelsight_requests_total counter\n"), std::string::npos);
  EXPECT_NE(text.find("# TYPE tunnelsight_request_duration_seconds histogram\n"), std::string::npos);
  EXPECT_EQ(text.find("_bucket"), std::string::npos);
}

}  // namespace
}  // namespace ts::metrics

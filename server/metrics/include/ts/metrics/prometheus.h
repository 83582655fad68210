// A Snapshot in Prometheus' text exposition format, version 0.0.4 (served at GET /metrics with
// Content-Type "text/plain; version=0.0.4"): one `# HELP` and one `# TYPE` line per metric family,
// names tunnelsight_* in base units (seconds, bytes), counters ending in _total, the latency
// histogram's buckets cumulative with `le` in seconds and a last "+Inf" bucket, then _sum and
// _count; label values escaped (\\, \", \n). Families and series come in a fixed order (series by
// label), so equal snapshots give equal text. docs/metrics.md lists every metric. Pure function.
#pragma once

#include <string>
#include <string_view>

#include "ts/metrics/snapshot.h"

namespace ts::metrics {

// The Content-Type of PrometheusText's answer.
inline constexpr std::string_view kPrometheusContentType = "text/plain; version=0.0.4; charset=utf-8";

std::string PrometheusText(const Snapshot& snapshot);

// `value` as a label value between double quotes: backslash, double quote and newline escaped.
std::string PrometheusLabelValue(std::string_view value);

}  // namespace ts::metrics

// The sensor panel's compare part with --compare (issue 18): for the sensor picked in A, the
// server's comparison with B at that sensor's place (Client::Compare with include_series): both
// curves in one plot on A's time since ignition, and the numbers the FDS Validation Guide reports
// (peaks, their relative difference, the time shift of the peak, the RMS difference), each as the
// server computed it: the viewer computes none of them. Asked on a background task so that drawing
// never waits.
//
// The data path (Pick, Poll, WaitFor, comparison) needs no GUI and is what the tests drive against
// a real server; Draw is the ImGui part (between ImGui::NewFrame and ImGui::Render).
// Thread-safety: use one SensorComparison from one thread; the fetch runs on its own task with its
// own connection. Failure: kept as status() and shown in the panel.
#pragma once

#include <chrono>
#include <cstdint>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "compare_options.h"
#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::viewer {

// The request for sensor `id` of `a` against `b`, as the options map them.
client::CompareRequest SensorCompareRequest(const std::string& a, const std::string& b, const std::string& id,
                                            const CompareOptions& compare);

// Both curves on one value range and one time range (A's time since ignition): what the plot draws.
struct CompareCurves {
  std::vector<float> a, b;  // resampled evenly over [t0_s, t1_s], NaN where unknown
  float lo = 0, hi = 1;
  double t0_s = 0, t1_s = 1;
  double time_fraction = 0;  // where `since_ignition_s` lies, 0 .. 1 inside
};
// `points` >= 2; empty curves when the comparison has no series.
CompareCurves MakeCompareCurves(const client::Comparison& c, double since_ignition_s, int points = 256);

// "sensor TC-1 (temperature, C): peak A 812.4, B 790.1 (at 612 s, 640 s); relative difference
// -2.8 %; peak time shift +28.0 s; RMS difference 35.2 C over 250 samples": the server's numbers.
std::string ComparisonLine(const client::Comparison& c);

// The index of sensor `id` in `sensors`, or -1.
int SensorIndex(const std::vector<client::SensorInfo>& sensors, const std::string& id);

class SensorComparison {
 public:
  SensorComparison(std::string host, std::uint16_t port, client::TlsOptions tls, std::string a, std::string b,
                   CompareOptions compare);
  ~SensorComparison();  // waits for a fetch in flight
  SensorComparison(const SensorComparison&) = delete;
  SensorComparison& operator=(const SensorComparison&) = delete;

  // Asks for sensor `id` ("": none); a fetch in flight for another is awaited and dropped. The
  // same id again asks nothing.
  void Pick(const std::string& id);
  const std::string& picked() const { return picked_; }
  // Takes a finished fetch. True when comparison() or status() changed.
  bool Poll();
  bool WaitFor(std::chrono::milliseconds timeout);
  const std::optional<client::Comparison>& comparison() const { return comparison_; }
  const Status& status() const { return status_; }

  // The panel "sensor A vs B" in the box the caller placed (panel_place.h).
  void Draw(double since_ignition_s, float ui_scale);

 private:
  const std::string host_;
  const std::uint16_t port_;
  const client::TlsOptions tls_;
  const std::string a_, b_;
  const CompareOptions compare_;
  std::string picked_;
  std::future<Result<client::CompareResult>> fetch_;
  std::optional<client::Comparison> comparison_;
  Status status_;
};

}  // namespace ts::viewer

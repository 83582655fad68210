// The sensor picker (issue 5): a list of the experiment's sensors (id, kind, position) to pick
// one from; the picked sensor's measured time series, asked of the server (Client::
// GetSensorSeries) on a background task so that drawing never waits, plotted with its unit and
// the playback time marked and a time axis under it. The scene marks the sensors in 3D (render::SensorMarks); the panel
// says which one is picked.
//
// The data path (Pick, Poll, series, MakeSensorPlot) needs no GUI and is what the tests drive
// against a real server; Draw is the ImGui part (between ImGui::NewFrame and ImGui::Render).
// Thread-safety: use one SensorPanel from one thread (the render thread); the fetch runs on its own
// task with its own connection.
// Failure: a failed connect or query is kept as status() and shown in the panel.
#pragma once

#include <chrono>
#include <cstdint>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::viewer {

// A series resampled for a line plot: `values` evenly spaced over [t0_s, t1_s] (linear between
// samples; a missing sample bridged by its neighbours), their range, and where the playback
// time falls (0 at t0 .. 1 at t1; outside when the time is).
struct SensorPlot {
  std::vector<float> values;
  float lo = 0, hi = 1;
  double t0_s = 0, t1_s = 1;
  double time_fraction = 0;
  std::string value_label;  // "temperature (C)"
};

// `points` >= 2. Empty values when the series has no known sample.
SensorPlot MakeSensorPlot(const client::SensorSeries& series, double time_s, int points = 256);

// The plot's time axis: round times (1, 2 or 5 x a power of ten apart) within [t0_s, t1_s], at
// most about `max_ticks`, each at its fraction of the plot's width, labelled in seconds.
struct SensorPlotTick {
  double fraction = 0;  // 0 at t0_s .. 1 at t1_s
  std::string label;    // "60"
};
std::vector<SensorPlotTick> SensorPlotTimeTicks(const SensorPlot& plot, int max_ticks);

class SensorPanel {
 public:
  SensorPanel(std::string host, std::uint16_t port, client::TlsOptions tls, std::string experiment,
              std::vector<client::SensorInfo> sensors);
  ~SensorPanel();  // waits for a fetch in flight
  SensorPanel(const SensorPanel&) = delete;
  SensorPanel& operator=(const SensorPanel&) = delete;

  const std::vector<client::SensorInfo>& sensors() const { return sensors_; }
  // The sensors' positions (m), in the list's order: what the scene marks.
  std::vector<glm::vec3> Positions() const;

  // Picks sensor `index` (-1: none) and asks the server for its series; a fetch in flight for an
  // earlier pick is awaited and dropped.
  void Pick(int index);
  int picked() const { return picked_; }
  // Takes a finished fetch. True when series() or status() changed.
  bool Poll();
  // Waits up to `timeout` for the fetch in flight, then Poll()s. For tests and headless use.
  bool WaitForSeries(std::chrono::milliseconds timeout);
  const std::optional<client::SensorSeries>& series() const { return series_; }
  const Status& status() const { return status_; }

  // The panel. Returns true when the user picked another sensor (Pick has run).
  bool Draw(double time_s);

 private:
  const std::string host_;
  const std::uint16_t port_;
  const client::TlsOptions tls_;
  const std::string experiment_;
  const std::vector<client::SensorInfo> sensors_;
  int picked_ = -1;
  std::future<Result<client::SensorSeries>> fetch_;
  std::optional<client::SensorSeries> series_;
  Status status_;
};

}  // namespace ts::viewer

#include "sensor_panel.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <imgui.h>

#include "convert.h"
#include "ts/render/colour_map.h"
#include "ts/text_pad.h"

namespace ts::viewer {
namespace {

// One connection per fetch: picks are rare, and a fresh connection needs no reconnect logic.
Result<client::SensorSeries> Fetch(const std::string& host, std::uint16_t port, const client::TlsOptions& tls,
                                   const std::string& experiment, const std::string& id) {
  client::ConnectOptions options;
  options.client_name = "tunnelsight-viewer sensors";
  options.tls = tls;
  auto connected = client::Client::Connect(host, port, options);
  if (!connected.ok()) return connected.status();
  return (*connected)->GetSensorSeries(experiment, id);
}

// The series' value at `t_s`, linear between the known samples around it (clamped at the ends).
float ValueAt(const client::SensorSeries& s, double t_s) {
  const auto& t = s.times_s;
  std::size_t after = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_s) - t.begin());
  std::size_t a = after, b = after;  // the known samples at or before, and at or after t_s
  while (a > 0 && (a >= t.size() || t[a] > t_s || !std::isfinite(s.values[a]))) --a;
  while (b < t.size() && !std::isfinite(s.values[b])) ++b;
  const bool has_a = a < t.size() && t[a] <= t_s && std::isfinite(s.values[a]);
  const bool has_b = b < t.size();
  if (has_a && has_b && t[b] > t[a]) {
    const double w = (t_s - t[a]) / (t[b] - t[a]);
    return static_cast<float>(s.values[a] + w * (s.values[b] - s.values[a]));
  }
  if (has_a) return s.values[a];
  if (has_b) return s.values[b];
  return NAN;
}

// Ticks and round time labels under the plot (which starts at `x0` and is `width` wide), the last
// one with its unit.
void DrawTimeAxis(const SensorPlot& plot, float x0, float width) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float y = ImGui::GetCursorScreenPos().y;
  const ImU32 colour = IM_COL32(220, 220, 220, 255);
  const std::vector<SensorPlotTick> ticks = SensorPlotTimeTicks(plot, 5);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const float x = x0 + static_cast<float>(ticks[i].fraction) * width;
    draw->AddLine(ImVec2(x, y), ImVec2(x, y + 4), colour);
    const std::string label = ticks[i].label + (i + 1 == ticks.size() ? " s" : "");
    const float w = ImGui::CalcTextSize(label.c_str()).x;
    draw->AddText(ImVec2(std::clamp(x - 0.5f * w, x0, x0 + width - w), y + 5), colour, label.c_str());
  }
  ImGui::Dummy(ImVec2(width, 5 + ImGui::GetTextLineHeightWithSpacing()));
}

}  // namespace

std::vector<SensorPlotTick> SensorPlotTimeTicks(const SensorPlot& plot, int max_ticks) {
  std::vector<SensorPlotTick> ticks;
  const double span = plot.t1_s - plot.t0_s;
  if (!(span > 0)) return ticks;
  for (float t : render::NiceTicks(static_cast<float>(plot.t0_s), static_cast<float>(plot.t1_s), max_ticks)) {
    ticks.push_back({(t - plot.t0_s) / span, fmt::format("{:g}", static_cast<double>(t))});
  }
  return ticks;
}

SensorPlot MakeSensorPlot(const client::SensorSeries& series, double time_s, int points) {
  SensorPlot plot;
  plot.value_label = series.quantity + " (" + series.unit + ")";
  if (series.times_s.empty() || series.times_s.size() != series.values.size()) return plot;
  plot.t0_s = series.times_s.front();
  plot.t1_s = series.times_s.back();
  const double span = plot.t1_s - plot.t0_s;
  plot.time_fraction = span > 0 ? (time_s - plot.t0_s) / span : 0;
  const int n = std::max(points, 2);
  plot.values.reserve(static_cast<std::size_t>(n));
  float lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n; ++i) {
    const float v = ValueAt(series, plot.t0_s + span * i / (n - 1));
    if (!std::isfinite(v)) {
      plot.values.clear();  // no known sample at all
      return plot;
    }
    plot.values.push_back(v);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  plot.lo = lo;
  plot.hi = hi > lo ? hi : lo + 1;
  return plot;
}

SensorPanel::SensorPanel(std::string host, std::uint16_t port, client::TlsOptions tls, std::string experiment,
                         std::vector<client::SensorInfo> sensors)
    : host_(std::move(host)), port_(port), tls_(std::move(tls)), experiment_(std::move(experiment)),
      sensors_(std::move(sensors)) {}

SensorPanel::~SensorPanel() {
  if (fetch_.valid()) fetch_.wait();
}

std::vector<glm::vec3> SensorPanel::Positions() const { return SensorPositions(sensors_); }

void SensorPanel::Pick(int index) {
  if (index < -1 || index >= static_cast<int>(sensors_.size())) index = -1;
  if (fetch_.valid()) fetch_.wait();
  fetch_ = {};
  picked_ = index;
  series_.reset();
  status_ = Status::Ok();
  if (index < 0) return;
  fetch_ = std::async(std::launch::async, Fetch, host_, port_, tls_, experiment_,
                      sensors_[static_cast<std::size_t>(index)].id);
}

bool SensorPanel::Poll() {
  if (!fetch_.valid() || fetch_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
  Result<client::SensorSeries> got = fetch_.get();
  if (got.ok()) {
    series_ = std::move(*got);
  } else {
    status_ = got.status();
  }
  return true;
}

bool SensorPanel::WaitForSeries(std::chrono::milliseconds timeout) {
  if (fetch_.valid()) fetch_.wait_for(timeout);
  return Poll();
}

bool SensorPanel::Draw(double time_s) {
  bool changed = false;
  // The caller places it (panel_place.h); its size is then at most its box.
  ImGui::SetNextWindowSize(ImVec2(420, 360), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  ImGui::Begin("sensors", nullptr, ImGuiWindowFlags_NoSavedSettings);
  ImGui::Text("%zu sensors", sensors_.size());
  if (ImGui::BeginListBox("##sensors", ImVec2(-1, 140))) {
    // Only the rows in sight are formatted and laid out: an FDS case has thousands of devices.
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(sensors_.size()));
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const auto& s = sensors_[static_cast<std::size_t>(i)];
        const std::string label = fmt::format("{} {} x={:.3g} y={:.3g} z={:.3g}", PadRight(s.id, 10),
                                              PadRight(s.kind, 13), s.position_m[0], s.position_m[1], s.position_m[2]);
        ImGui::PushID(i);
        if (ImGui::Selectable(label.c_str(), i == picked_)) {
          Pick(i == picked_ ? -1 : i);
          changed = true;
        }
        ImGui::PopID();
      }
    }
    ImGui::EndListBox();
  }
  if (picked_ >= 0) {
    const auto& s = sensors_[static_cast<std::size_t>(picked_)];
    if (!status_.ok()) {
      ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s: %s", s.id.c_str(), status_.message().c_str());
    } else if (!series_) {
      ImGui::Text("%s: asking the server...", s.id.c_str());
    } else {
      const SensorPlot plot = MakeSensorPlot(*series_, time_s);
      ImGui::Text("%s (%s) %s", s.id.c_str(), s.kind.c_str(), plot.value_label.c_str());
      if (plot.values.empty()) {
        ImGui::TextDisabled("no known sample");
      } else {
        ImGui::Text("%.1f", plot.hi);
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const ImVec2 size(ImGui::GetContentRegionAvail().x, 120);
        ImGui::PlotLines("##series", plot.values.data(), static_cast<int>(plot.values.size()), 0, nullptr, plot.lo,
                         plot.hi, size);
        if (plot.time_fraction >= 0 && plot.time_fraction <= 1) {
          // The playback time as a vertical line over the plot.
          const float x = at.x + static_cast<float>(plot.time_fraction) * size.x;
          ImGui::GetWindowDrawList()->AddLine(ImVec2(x, at.y), ImVec2(x, at.y + size.y), IM_COL32(255, 220, 60, 255),
                                              2.0f);
        }
        ImGui::Text("%.1f", plot.lo);
        DrawTimeAxis(plot, at.x, size.x);
        ImGui::Text("now %.1f s; %s", time_s, plot.value_label.c_str());
      }
    }
  }
  ImGui::End();
  return changed;
}

}  // namespace ts::viewer

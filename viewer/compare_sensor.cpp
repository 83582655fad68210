#include "compare_sensor.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "ts/render/colour_map.h"

namespace ts::viewer {
namespace {

constexpr ImU32 kColourA = IM_COL32(255, 190, 60, 255);  // A: amber
constexpr ImU32 kColourB = IM_COL32(90, 180, 255, 255);  // B: blue

Result<client::CompareResult> Fetch(const std::string& host, std::uint16_t port, const client::TlsOptions& tls,
                                    const client::CompareRequest& request) {
  client::ConnectOptions options;
  options.client_name = "tunnelsight-viewer compare";
  options.tls = tls;
  auto connected = client::Client::Connect(host, port, options);
  if (!connected.ok()) return connected.status();
  return (*connected)->Compare(request);
}

// Linear between the finite samples around t (NaN outside them or between a gap's ends).
float At(const std::vector<double>& t, const std::vector<float>& v, double at) {
  if (t.empty() || v.size() != t.size() || at < t.front() || at > t.back()) return NAN;
  const auto after = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), at) - t.begin());
  if (after == 0) return v[0];
  const std::size_t before = after - 1;
  if (after >= t.size()) return v[before];
  const double w = t[after] > t[before] ? (at - t[before]) / (t[after] - t[before]) : 0;
  return static_cast<float>(v[before] + w * (v[after] - v[before]));
}

void Curve(ImDrawList* draw, const std::vector<float>& values, const CompareCurves& c, ImVec2 at, ImVec2 size,
           ImU32 colour) {
  const float n = static_cast<float>(std::max<std::size_t>(values.size(), 2) - 1);
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (!std::isfinite(values[i - 1]) || !std::isfinite(values[i])) continue;
    auto y = [&](float v) { return at.y + size.y * (1 - (v - c.lo) / (c.hi - c.lo)); };
    draw->AddLine(ImVec2(at.x + size.x * static_cast<float>(i - 1) / n, y(values[i - 1])),
                  ImVec2(at.x + size.x * static_cast<float>(i) / n, y(values[i])), colour, 1.5f);
  }
}

}  // namespace

client::CompareRequest SensorCompareRequest(const std::string& a, const std::string& b, const std::string& id,
                                            const CompareOptions& compare) {
  client::CompareRequest r;
  r.experiment_a = a;
  r.experiment_b = b;
  r.sensor_ids = {id};
  r.include_series = true;
  r.time_shift_s = compare.time_shift_s;
  r.froude = compare.froude;
  return r;
}

CompareCurves MakeCompareCurves(const client::Comparison& c, double since_ignition_s, int points) {
  CompareCurves out;
  if (c.times_s.size() < 2) return out;
  out.t0_s = c.times_s.front();
  out.t1_s = c.times_s.back();
  const double span = out.t1_s - out.t0_s;
  out.time_fraction = span > 0 ? (since_ignition_s - out.t0_s) / span : 0;
  const int n = std::max(points, 2);
  float lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n; ++i) {
    const double t = out.t0_s + span * i / (n - 1);
    out.a.push_back(At(c.times_s, c.values_a, t));
    out.b.push_back(At(c.times_s, c.values_b, t));
    for (float v : {out.a.back(), out.b.back()}) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) return CompareCurves{};
  out.lo = lo;
  out.hi = hi > lo ? hi : lo + 1;
  return out;
}

std::string ComparisonLine(const client::Comparison& c) {
  const std::string relative =
      c.relative_difference ? fmt::format("{:+.1f} %", 100.0 * *c.relative_difference) : std::string("n/a (A flat)");
  return fmt::format(
      "sensor {} ({}, {}): peak A {:.4g}, B {:.4g} (at {:.0f} s, {:.0f} s since ignition); relative difference {}; "
      "peak time shift {:+.1f} s; RMS difference {:.3g} {} over {} samples",
      c.id, c.quantity, c.unit, c.peak_a, c.peak_b, c.peak_a_time_s, c.peak_b_time_s, relative, c.peak_time_shift_s,
      c.rms_difference, c.unit, c.samples);
}

int SensorIndex(const std::vector<client::SensorInfo>& sensors, const std::string& id) {
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    if (sensors[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

SensorComparison::SensorComparison(std::string host, std::uint16_t port, client::TlsOptions tls, std::string a,
                                   std::string b, CompareOptions compare)
    : host_(std::move(host)),
      port_(port),
      tls_(std::move(tls)),
      a_(std::move(a)),
      b_(std::move(b)),
      compare_(std::move(compare)) {}

SensorComparison::~SensorComparison() {
  if (fetch_.valid()) fetch_.wait();
}

void SensorComparison::Pick(const std::string& id) {
  if (id == picked_) return;
  if (fetch_.valid()) fetch_.wait();
  fetch_ = {};
  picked_ = id;
  comparison_.reset();
  status_ = Status::Ok();
  if (id.empty()) return;
  fetch_ = std::async(std::launch::async, Fetch, host_, port_, tls_, SensorCompareRequest(a_, b_, id, compare_));
}

bool SensorComparison::Poll() {
  if (!fetch_.valid() || fetch_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
  Result<client::CompareResult> got = fetch_.get();
  if (!got.ok()) {
    status_ = got.status();
  } else if (got->comparisons.empty()) {
    status_ =
        Status::NotFound("the server compared nothing at " + picked_ + " (B gives no " + picked_ + "'s quantity?)");
  } else {
    comparison_ = std::move(got->comparisons.front());
  }
  return true;
}

bool SensorComparison::WaitFor(std::chrono::milliseconds timeout) {
  if (fetch_.valid()) fetch_.wait_for(timeout);
  return Poll();
}

void SensorComparison::Draw(double since_ignition_s, float ui_scale) {
  Poll();
  ImGui::Begin("sensor A vs B", nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  if (picked_.empty()) {
    ImGui::TextUnformatted("pick a sensor (sensors panel) to compare A and B there");
  } else if (!status_.ok()) {
    ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s: %s", picked_.c_str(), status_.message().c_str());
  } else if (!comparison_) {
    ImGui::Text("%s: asking the server to compare ...", picked_.c_str());
  } else {
    const client::Comparison& c = *comparison_;
    ImGui::Text("%s, %s (%s)", c.id.c_str(), c.quantity.c_str(), c.unit.c_str());
    ImGui::TextColored(ImVec4(1, 0.75f, 0.25f, 1), "A %s", a_.c_str());
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.35f, 0.7f, 1, 1), "  B %s", b_.c_str());
    const CompareCurves curves = MakeCompareCurves(c, since_ignition_s);
    if (curves.a.empty()) {
      ImGui::TextDisabled("no series in the answer");
    } else {
      ImGui::Text("%.1f", curves.hi);
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const ImVec2 size(std::max(100.0f, ImGui::GetContentRegionAvail().x), 110 * ui_scale);
      ImDrawList* draw = ImGui::GetWindowDrawList();
      draw->AddRectFilled(at, ImVec2(at.x + size.x, at.y + size.y), IM_COL32(30, 32, 38, 255));
      Curve(draw, curves.a, curves, at, size, kColourA);
      Curve(draw, curves.b, curves, at, size, kColourB);
      if (curves.time_fraction >= 0 && curves.time_fraction <= 1) {
        const float x = at.x + static_cast<float>(curves.time_fraction) * size.x;
        draw->AddLine(ImVec2(x, at.y), ImVec2(x, at.y + size.y), IM_COL32(255, 255, 255, 200), 1.5f);
      }
      ImGui::Dummy(size);
      ImGui::Text("%.1f   time since A's ignition %.0f .. %.0f s", curves.lo, curves.t0_s, curves.t1_s);
    }
    ImGui::Text("peak A %.4g  B %.4g %s (at %.0f s, %.0f s)", c.peak_a, c.peak_b, c.unit.c_str(), c.peak_a_time_s,
                c.peak_b_time_s);
    // Absent where A does not depart from its baseline (no ratio to take).
    const std::string relative =
        c.relative_difference ? fmt::format("{:+.1f} %", 100.0 * *c.relative_difference) : std::string("n/a (A flat)");
    ImGui::Text("relative difference %s   peak time shift %+.1f s", relative.c_str(), c.peak_time_shift_s);
    ImGui::Text("RMS difference %.3g %s over %d samples", c.rms_difference, c.unit.c_str(), c.samples);
  }
  ImGui::End();
}

}  // namespace ts::viewer

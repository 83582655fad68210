#include "walk.h"

#include <algorithm>

namespace ts::viewer {
namespace {

constexpr double kMinStepM = 0.5;
constexpr double kMaxGapS = 5.0;
// Well inside the protocol's 100,000 waypoints: beyond it every other waypoint is dropped.
constexpr std::size_t kMaxWaypoints = 50'000;
// Walls are not inside: keep a centimetre off them.
constexpr float kInsetM = 0.01f;

}  // namespace

void WalkRecorder::Record(const glm::vec3& position_m, double time_s) {
  const glm::vec3 half = 0.5f * tunnel_size_m_;
  const glm::vec3 p(std::clamp(position_m.x, kInsetM, tunnel_size_m_.x - kInsetM),
                    std::clamp(position_m.y, -half.y + kInsetM, half.y - kInsetM),
                    std::clamp(position_m.z, kInsetM, tunnel_size_m_.z - kInsetM));
  if (!waypoints_.empty() && time_s < *waypoints_.back().time_s) Restart();  // time went back: a new walk
  if (!waypoints_.empty()) {
    const auto& last = waypoints_.back();
    const double last_t = *last.time_s;
    const glm::dvec3 q(last.position_m[0], last.position_m[1], last.position_m[2]);
    const double moved = glm::length(glm::dvec3(p) - q);
    if (time_s <= last_t || (moved < kMinStepM && time_s - last_t < kMaxGapS)) return;
  }
  waypoints_.push_back({{p.x, p.y, p.z}, time_s});
  if (waypoints_.size() > kMaxWaypoints) {
    std::vector<client::RouteWaypoint> thinned;
    for (std::size_t i = 0; i < waypoints_.size(); i += 2) thinned.push_back(waypoints_[i]);
    if (thinned.back().time_s != waypoints_.back().time_s) thinned.push_back(waypoints_.back());
    waypoints_ = std::move(thinned);
  }
  ++version_;
}

void WalkRecorder::Restart() {
  waypoints_.clear();
  ++version_;
}

client::DoseRequest WalkRecorder::Request(const std::string& experiment) const {
  client::DoseRequest request;
  request.experiment = experiment;
  request.waypoints = waypoints_;
  request.band_sigmas = 1.0;  // also the FED band: every input moved by one error estimate
  return request;
}

}  // namespace ts::viewer

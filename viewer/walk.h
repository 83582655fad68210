// The camera's own walk through the tunnel as an escape route for the dose (docs/science.md,
// "Dose"): positions with the experiment times they were reached at, asked of the server as a
// DoseRequest over waypoints with times. The viewer only records; the server integrates.
//
// A waypoint is added when the camera has moved 0.5 m or 5 s of experiment time have passed since
// the last one, and only when time moved forwards; positions are held inside the tunnel (the server
// refuses points outside it). Time going backwards (rewind, a seek back) starts a new walk, as does
// Restart (the viewer calls it on every seek and step). Plain value, not thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ts/client/client.h"

namespace ts::viewer {

class WalkRecorder {
 public:
  explicit WalkRecorder(const glm::vec3& tunnel_size_m) : tunnel_size_m_(tunnel_size_m) {}

  void Record(const glm::vec3& position_m, double time_s);
  void Restart();

  // The DoseRequest over the walk so far (waypoints with times; seed mode, the defaults), with the
  // FED band of one error estimate (band_sigmas = 1).
  client::DoseRequest Request(const std::string& experiment) const;
  const std::vector<client::RouteWaypoint>& waypoints() const { return waypoints_; }
  // Counts changes to the walk, so that the caller asks again only when it changed.
  std::uint64_t version() const { return version_; }

 private:
  glm::vec3 tunnel_size_m_;
  std::vector<client::RouteWaypoint> waypoints_;
  std::uint64_t version_ = 0;
};

}  // namespace ts::viewer

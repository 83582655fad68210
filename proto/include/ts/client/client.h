// The client library every tunnelsight client uses (viewer, CLI, tests): a blocking connection to
// tunnelsight-server over the framed protocol of proto/README.md, with the version handshake done
// in Connect. Replies are converted to the plain structs below, so callers never see protobuf.
//
// Thread-safety: a Client is used from one thread at a time (one request in flight).
// Failure: every call returns a Status; a server error reply becomes a Status with the server's
// message; a broken connection is kUnavailable, and the Client must then be discarded.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ts/status.h"

namespace ts::client {

struct SensorInfo {
  std::string id;
  std::string kind;      // "thermocouple", ...
  std::string quantity;  // "temperature", ...
  std::string unit;      // "C", ...
  std::array<double, 3> position_m{};
};

struct ExperimentEntry {
  std::string name;
  std::string title;
  std::string scale;
  int sensor_count = 0;
  double start_time_s = 0;
  double end_time_s = 0;
};

struct ExperimentMetadata {
  std::string name, title, description, source, scale;
  double scale_factor = 1;
  std::array<double, 3> tunnel_size_m{};      // length, width, height
  std::array<double, 3> fire_base_centre_m{}; // centre of the fire box's base
  std::array<double, 3> fire_size_m{};
  std::optional<double> peak_hrr_kw;
  std::string ventilation_kind, ventilation_direction;
  std::optional<double> ventilation_velocity_m_s;
  double fire_temperature_c = 400, visibility_factor = 3, max_visibility_m = 30;
  std::map<std::string, std::pair<double, double>> ranges;  // display ranges, e.g. temperature_c
  double ambient_temperature_c = 20;     // the air before the fire
  double start_time_s = 0, end_time_s = 0;
  std::vector<double> keyframe_times_s;  // the data's own sample times (union over sensors)
  std::vector<SensorInfo> sensors;
};

struct FrameRequest {
  std::string experiment;
  double time_s = 0;
  std::vector<std::string> fields{"temperature"};
  // The box the grid spans, both ends included; absent: the whole tunnel.
  std::optional<std::array<double, 3>> region_lo_m, region_hi_m;
  int nx = 32, ny = 8, nz = 8;
};

// Values laid out x outermost, z innermost: index = (i*ny + j)*nz + k. NaN where unknown.
struct Frame {
  double time_s = 0;
  std::array<double, 3> origin_m{}, spacing_m{};
  int nx = 0, ny = 0, nz = 0;
  std::map<std::string, std::vector<float>> fields;
};

// "HOST:PORT" -> (host, port); kInvalidArgument naming the text otherwise. The same parser as
// ts::proto::ParseHostPort (ts/proto/host_port.h, which says what it accepts).
Result<std::pair<std::string, std::uint16_t>> ParseHostPort(std::string_view text);

class Client {
 public:
  // Connects and performs the version handshake within `timeout`.
  static Result<std::unique_ptr<Client>> Connect(const std::string& host, std::uint16_t port,
                                                 std::chrono::milliseconds timeout = std::chrono::seconds(5));
  virtual ~Client() = default;
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  virtual Result<std::vector<ExperimentEntry>> ListExperiments() = 0;
  virtual Result<ExperimentMetadata> GetMetadata(std::string_view name) = 0;
  virtual Result<Frame> GetFrame(const FrameRequest& request) = 0;
  // The version string the server sent in the handshake.
  virtual const std::string& server_version() const = 0;

 protected:
  Client() = default;
};

}  // namespace ts::client

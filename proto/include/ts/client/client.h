// The client library every tunnelsight client uses (viewer, CLI, tests): a blocking connection to
// tunnelsight-server over the framed protocol of proto/README.md, with the version handshake (and
// the access token, "Tokens and roles") done in Connect; or the same requests to a service in this
// process (InProcess: the CLI's local mode). Replies are converted to the plain structs
// below, so callers never see protobuf.
//
// Thread-safety: a Client is used from one thread at a time (one request in flight).
// Failure: every call returns a Status; a server error reply becomes a Status with the server's
// message; a broken connection is kUnavailable, and the Client must then be discarded.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ts/client/grid.h"
#include "ts/client/tls_options.h"
#include "ts/status.h"

namespace ts::client {

struct SensorInfo {
  std::string id;
  std::string kind;      // "thermocouple", ...
  std::string quantity;  // "temperature", ...
  std::string unit;      // "C", ...
  std::array<double, 3> position_m{};
  int sample_count = 0;   // samples in the series, missing ones included
  int missing_count = 0;  // of which missing (dropouts)
};

struct ExperimentEntry {
  std::string name;
  std::string title;
  std::string scale;
  int sensor_count = 0;
  double start_time_s = 0;
  double end_time_s = 0;
  std::int64_t imported_at_unix_s = 0;
  double ignition_s = 0;  // experiment time of ignition
  bool live = false;      // still being recorded; end_time_s is the newest row so far
};

// A live experiment's recording as GetMetadata found it (GetMetadataReply.live).
struct LiveState {
  double late_window_s = 0;  // a row may arrive this far behind the newest row of its table
  double readings_until_s = 0;
  std::int64_t readings_rows = 0;
  double signals_until_s = 0;
  std::int64_t signals_rows = 0;
  std::vector<std::string> signals;  // the signal columns it was created with
};

// A measured quantity's correlation with the temperature rise, calibrated to the experiment
// (docs/science.md, "Measured quantities"): intercept + slope * basis + along_x * (x - x_ref_m).
struct CorrelationFit {
  double intercept = 0, slope = 0, along_x = 0, x_ref_m = 0;
  bool slope_fitted = false, along_x_fitted = false, slope_clamped = false;
  std::int64_t samples = 0;
  double rms_residual = 0, value_spread = 0;
  double t_begin_s = 0, t_end_s = 0;
};

struct QuantityCalibration {
  std::string quantity, unit, slope_unit;  // "co", "ppm", "ppm/K"
  bool has_sensors = false;
  CorrelationFit default_fit, whole;
  std::vector<CorrelationFit> windows;
  double residual_radius_m = 0;  // infinity: the residuals reach everywhere
  double residual_loo_rms = 0;
  std::int64_t residual_loo_samples = 0;
};

// Where the data of a live experiment ended when an answer was computed (DataExtent).
struct DataExtent {
  bool live = false;      // the experiment was live then
  double until_s = 0;     // s, the newest reading row the answer saw (experiment time)
  std::int64_t rows = 0;  // reading rows it saw
  double reaches_s = 0;   // s, the latest time the question asked about; past until_s the last data is held
};

struct ExperimentMetadata {
  std::string name, title, description, source, scale;
  double scale_factor = 1;
  std::array<double, 3> tunnel_size_m{};       // length, width, height
  std::array<double, 3> fire_base_centre_m{};  // centre of the fire box's base
  std::array<double, 3> fire_size_m{};
  std::optional<double> peak_hrr_kw;
  std::vector<double> hrr_times_s;  // the heat release over time (signal "hrr_kw"), s; empty: none
  std::vector<float> hrr_kw;        // kW, one per time (NaN: missing)
  std::string ventilation_kind, ventilation_direction;
  std::optional<double> ventilation_velocity_m_s;
  // The experiment's [thresholds] as the server sends them; the defaults (core's Thresholds, which
  // the client cannot include) only stand in a metadata made by hand.
  double fire_temperature_c = 400, visibility_factor = 3, max_visibility_m = 30;
  std::map<std::string, std::pair<double, double>> ranges;  // display ranges, e.g. temperature_c
  double ambient_temperature_c = 20;                        // the air before the fire
  double start_time_s = 0, end_time_s = 0;
  double ignition_s = 0;                 // experiment time of ignition ([fire] ignition_s; default start_time_s)
  std::vector<double> keyframe_times_s;  // the data's own sample times (union over sensors)
  std::vector<SensorInfo> sensors;
  std::string tunnel_cross_section;          // "rectangular", ...
  std::map<std::string, double> derivation;  // the experiment's [derivation] table as stored
  std::vector<std::string> signals;          // whole-experiment signal names, e.g. "hrr_kw"
  std::vector<QuantityCalibration> calibration;  // o2, co, co2, extinction
  std::optional<LiveState> live;                 // set while the experiment is live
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

// ---- Queries (proto/README.md, "Queries"). Positions are {x, y, z} in the tunnel's metres, times
// experiment seconds. Names ("pile", "seed", "trapezoid", ...) are the wire's; "" means the default.

struct ProbeRequest {
  std::string experiment;
  double time_s = 0;
  std::vector<std::string> fields{"temperature"};  // "temperature", "co", "visibility", ...
  std::vector<std::array<double, 3>> points;       // at most 10,000, inside the tunnel
  std::string method;                              // "trend" (""), "pile", "idw", "rbf" or "delaunay"
};

struct ProbeField {
  std::string name;
  std::string unit;            // "C", "1/m", "m", "%", "ppm"
  std::vector<double> values;  // one per requested point
  std::string source;          // "interpolated", "measured", "derived-calibrated" or "derived-default"
};

struct ProbeResult {
  double time_s = 0;
  std::vector<ProbeField> fields;  // in request order
  std::optional<DataExtent> data;  // on a live experiment: the answer is on the data up to data->until_s
};

struct VisibilityRequest {
  std::string experiment;
  double time_s = 0;
  std::array<double, 3> from_m{};
  std::array<double, 3> direction{};  // non-zero
  std::string method;
  double fixed_step_m = 0;  // 0: the exact integrator
};

struct VisibilityResult {
  double distance_m = 0;  // full-scale metres for a model-scale experiment
  std::string reason;     // "threshold", "wall", "ceiling", "road", "portal" or "cap"
  std::array<double, 3> end_m{};
  double optical_depth = 0;
  bool full_scale = false;  // true when a model-scale answer was scaled to full scale
  std::optional<DataExtent> data;  // on a live experiment
};

struct RouteWaypoint {
  std::array<double, 3> position_m{};
  std::optional<double> time_s;  // required on every waypoint without a speed
};

struct DoseRequest {
  std::string experiment;
  std::vector<RouteWaypoint> waypoints;  // at most 100,000
  std::optional<double> speed_m_s;       // absent: walk at the waypoints' times
  std::optional<double> start_time_s;    // with a speed; absent: the start of the record
  std::string mode;                      // "seed" ("") or "fds"
  std::string activity;                  // "rest", "light" ("") or "heavy"
  std::string rule;                      // "trapezoid" ("") or "seed-samples"
  std::string method;
  std::optional<double> band_sigmas;     // >= 0: also the FED band (error estimates moved this many times)
};

struct DoseTotals {
  double fed = 0, gas = 0, co2 = 0, heat = 0;
  std::string governing;  // "gas", "co2" or "heat"
};

struct DoseCrossing {
  double time_s = 0;
  std::array<double, 3> position_m{};
};

struct DoseStep {
  double time_s = 0;
  std::array<double, 3> position_m{};
  double temperature_c = 0, o2_pct = 0, co_ppm = 0, co2_pct = 0, optical_density_per_m = 0, visibility_m = 0;
  double fed_gas = 0, fed_co2 = 0, fed_heat = 0, fed = 0;  // accumulated up to this step
};

struct DoseBand {
  double sigmas = 1;
  DoseTotals low, high;
  std::optional<DoseCrossing> earliest_fed_0_3, earliest_fed_1;  // the high walk's
  std::optional<DoseCrossing> latest_fed_0_3, latest_fed_1;      // the low walk's
};

struct DoseResult {
  DoseTotals totals;
  std::optional<DoseCrossing> fed_0_3, fed_1;  // absent when not reached
  bool full_scale_time = true;
  std::vector<DoseStep> steps;  // every sub-step
  std::optional<DoseBand> band;  // when asked for
  std::optional<DataExtent> data;  // on a live experiment
};

struct SweepRequest {
  std::string experiment;
  std::vector<RouteWaypoint> waypoints;
  double speed_m_s = 0;  // > 0
  std::string mode, activity, rule, method;
  double from_s = 0, to_s = 0, every_s = 0;  // at most 10,000 starts
  std::optional<double> band_sigmas;         // as DoseRequest.band_sigmas
};

struct Departure {
  double start_s = 0;
  std::optional<double> t_fed_0_3_s, t_fed_1_s;  // absent: never reached
  std::optional<double> earliest_t_fed_0_3_s, earliest_t_fed_1_s;  // with a band
};

struct SweepResult {
  std::vector<Departure> departures;
  std::optional<double> latest_safe_start_s;
  bool full_scale_time = true;
  std::optional<double> latest_safe_start_high_s;  // with a band: for the high walks
  bool band = false;
  std::optional<DataExtent> data;  // on a live experiment
};

struct SensorSeries {
  std::string id, kind, quantity, unit;
  std::array<double, 3> position_m{};
  std::vector<double> times_s;
  std::vector<float> values;  // NaN marks a missing sample
};

// ---- Analysis (proto/README.md, "Analysis").
// from .. to (absent: the record's ends) every every_s; every_s 0: the experiment's keyframe times.
struct TimeSpan {
  std::optional<double> from_s, to_s;
  double every_s = 0;
};
struct HistoryRequest {
  std::string experiment;
  std::vector<std::string> fields{"temperature"};  // probe fields, or "fed" (a person standing there)
  std::vector<std::array<double, 3>> points;       // at most 1,000
  TimeSpan times;
  std::string method, mode, activity;  // mode and activity: for "fed"
};
struct HistoryField {
  std::string name, unit;
  std::vector<float> values;  // point-major: index p * times_s.size() + t
};
struct HistoryResult {
  std::vector<double> times_s;
  std::vector<HistoryField> fields;
};
struct FrontRequest {
  std::string experiment;
  std::string field = "temperature";
  double level = 50;
  std::optional<double> y_m, z_m;  // absent: the centreline; 0.9 H (visibility, fed: eye height)
  int nx = 0;                      // 0: one point per 0.25 tunnel heights
  TimeSpan times;
  std::string method, mode, activity;
};
struct FrontAtTime {
  double time_s = 0;
  std::optional<double> upstream_x_m, downstream_x_m;
};
struct FrontArrival {
  double x_m = 0;
  std::optional<double> time_s;  // absent: never reached
};
struct FrontResult {
  std::string field, unit;
  double level = 0, y_m = 0, z_m = 0, fire_x_m = 0;
  std::string downstream;  // "+x" or "-x"
  std::vector<double> x_m, times_s;
  std::vector<float> values;  // time-major: index t * x_m.size() + i
  std::vector<FrontAtTime> fronts;
  std::vector<FrontArrival> arrivals;
  std::optional<double> upstream_speed_m_s, downstream_speed_m_s;
};
struct CompareRequest {
  std::string experiment_a, experiment_b;
  std::vector<std::string> quantities;        // empty: every quantity of A's sensors B gives
  std::vector<std::string> sensor_ids;        // empty: all
  std::vector<std::array<double, 3>> points;  // instead of sensors
  TimeSpan times;                             // with points: since-ignition times
  double time_shift_s = 0;
  bool froude = false;
  std::string method;
  bool include_series = false;
};
struct Comparison {
  std::string id, quantity, unit;
  std::array<double, 3> position_a_m{}, position_b_m{};
  double baseline_a = 0, baseline_b = 0, peak_a = 0, peak_b = 0;
  double peak_a_time_s = 0, peak_b_time_s = 0;  // since A's ignition
  std::optional<double> relative_difference;    // absent: A does not depart from its baseline
  double peak_time_shift_s = 0, rms_difference = 0;
  int samples = 0;
  std::vector<double> times_s;  // with include_series: since A's ignition
  std::vector<float> values_a, values_b;
};
struct CompareSummary {
  std::string quantity, unit;
  int comparisons = 0;
  double mean_relative_difference = 0, rms_relative_difference = 0, mean_time_shift_s = 0, mean_rms_difference = 0;
  int with_rise = 0;  // comparisons in the relative-difference statistics (a rise of 5 % of the largest or more)
};
struct CompareResult {
  std::vector<Comparison> comparisons;
  std::vector<CompareSummary> summary;
  double ignition_a_s = 0, ignition_b_s = 0, time_scale = 1, length_scale = 1;
};
struct DifferenceRequest {
  std::string experiment_a, experiment_b;
  std::string field = "temperature";
  char axis = 'x';  // the plane x = position_m ('x'), y = ... ('y') or z = ... ('z'), in A
  double position_m = 0;
  int nu = 64, nv = 32;  // points along the plane's free axes (x: y, z; y: x, z; z: x, y)
  double since_ignition_s = 0;
  double time_shift_s = 0;
  bool froude = false;
  std::string method;
};
struct DifferenceResult {
  std::string field, unit;
  Grid grid;  // in A's coordinates, 1 point along the plane's axis
  double time_a_s = 0, time_b_s = 0;
  std::vector<float> a, b, difference;
  double max_abs_difference = 0;
};

// How many requests of one kind ended with one outcome (proto RequestCount).
struct RequestCount {
  std::string kind, outcome;  // "get_frame"; "ok" or an error code's name
  std::uint64_t count = 0;
  double total_ms = 0;  // ms, their durations summed
};

struct ServerStatus {
  std::string server_version;
  double uptime_s = 0;
  int experiments = 0;
  std::optional<int> connections;  // absent when the server does not count them
  std::uint64_t requests_served = 0;
  std::uint32_t scenes = 0, sessions = 0, live_experiments = 0;
  std::uint64_t keyframes_sent = 0, frames_computed = 0;
  std::uint64_t frame_cache_bytes = 0, frame_cache_lookups = 0;  // hits = lookups - frames_computed
  std::uint64_t resident_bytes = 0;                              // 0: unknown
  std::vector<RequestCount> requests;                            // by kind, then outcome
};

// ---- Writes (proto/README.md, "Writes"): need a token of role write (replace: admin).

// What an import stored.
struct ImportResult {
  ExperimentEntry experiment;
  std::vector<std::string> notes;  // the server's notes for people ("replaced the experiment ...")
};

// Told after each chunk the server has taken: bytes sent so far and the bundle's total.
using UploadProgress = std::function<void(std::uint64_t sent_bytes, std::uint64_t total_bytes)>;

// ---- Live experiments (proto/README.md, "Live experiments"): need a token of role write.

// A new live experiment from a bundle's experiment.toml and sensors.csv, as text.
struct CreateLiveRequest {
  std::string experiment_toml, sensors_csv;
  std::vector<std::string> signals;  // signals.csv's columns after time_s; may be empty
  double late_window_s = 0;          // s; 0: the server's default (60 s); at most 3600
};

struct CreateLiveResult {
  std::string experiment;
  int sensor_count = 0;
  double late_window_s = 0;
};

enum class LiveTable {
  kReadings,  // readings.csv: the columns are sensor ids
  kSignals,   // signals.csv: the columns are the experiment's signal names
};

// Rows for a live experiment, all or nothing.
struct AppendRowsRequest {
  std::string experiment;
  LiveTable table = LiveTable::kReadings;
  std::vector<std::string> columns;  // the rows' columns, each at most once
  std::vector<double> times_s;       // s, one per row, finite, distinct
  std::vector<float> values;         // row-major: values[r * columns.size() + c]; NaN: missing
  std::string source;                // names the rows' origin in errors ("readings.csv"); "": "batch"
  std::int64_t first_line = 1;       // the line of row 0 in `source`
};

struct AppendRowsResult {
  int appended = 0;       // rows stored
  int duplicates = 0;     // rows dropped as stored already with the same values
  double until_s = 0;     // s, the table's newest row now
  std::int64_t rows = 0;  // the table's rows now
};

struct CloseLiveResult {
  std::string experiment;
  std::int64_t reading_rows = 0, signal_rows = 0;
  double start_time_s = 0, end_time_s = 0;
};

struct ConnectOptions {
  std::string token;                             // Hello.token; "" for none
  std::string client_name = "tunnelsight-client";  // Hello.client_name, for the server's logs
  std::chrono::milliseconds timeout = std::chrono::seconds(5);  // connect and handshake
  TlsOptions tls;
};

// "HOST:PORT" -> (host, port); kInvalidArgument naming the text otherwise. The same parser as
// ts::proto::ParseHostPort (ts/proto/host_port.h, which says what it accepts).
Result<std::pair<std::string, std::uint16_t>> ParseHostPort(std::string_view text);

// A service in this process: takes one serialized request Envelope (tunnelsight.proto) and returns
// the serialized reply Envelope, as the server's service does (ts::service::Service::Handle).
using InProcessHandler = std::function<std::string(const std::string& request)>;

class Client {
 public:
  // Connects and performs the version handshake within `timeout`, without a token.
  static Result<std::unique_ptr<Client>> Connect(const std::string& host, std::uint16_t port,
                                                 std::chrono::milliseconds timeout = std::chrono::seconds(5));
  // Connects with `options`. A token the server refuses is kPermissionDenied with its message
  // ("the token is not valid on this server").
  static Result<std::unique_ptr<Client>> Connect(const std::string& host, std::uint16_t port,
                                                 const ConnectOptions& options);
  // A client of the service `handle` stands for, in this process: the same requests and replies
  // as over a connection, without a socket or a handshake (server_version() and role() are the
  // given ones). Calls run `handle` on the calling thread.
  static std::unique_ptr<Client> InProcess(InProcessHandler handle, std::string server_version, std::string role);
  virtual ~Client() = default;
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  virtual Result<std::vector<ExperimentEntry>> ListExperiments() = 0;
  virtual Result<ExperimentMetadata> GetMetadata(std::string_view name) = 0;
  virtual Result<Frame> GetFrame(const FrameRequest& request) = 0;
  // The queries. A server error (unknown experiment, field or method, a point outside the tunnel, a
  // route too long, ...) is its Status; the connection stays usable after one.
  virtual Result<ProbeResult> Probe(const ProbeRequest& request) = 0;
  virtual Result<VisibilityResult> Visibility(const VisibilityRequest& request) = 0;
  virtual Result<DoseResult> Dose(const DoseRequest& request) = 0;
  virtual Result<SweepResult> Sweep(const SweepRequest& request) = 0;
  virtual Result<SensorSeries> GetSensorSeries(std::string_view experiment, std::string_view sensor_id) = 0;
  virtual Result<ServerStatus> GetServerStatus() = 0;
  // The analysis requests (proto/README.md, "Analysis"); errors as the queries'.
  virtual Result<HistoryResult> History(const HistoryRequest& request) = 0;
  virtual Result<FrontResult> Front(const FrontRequest& request) = 0;
  virtual Result<CompareResult> Compare(const CompareRequest& request) = 0;
  virtual Result<DifferenceResult> Difference(const DifferenceRequest& request) = 0;

  // Sends the bundle in `dir` (its regular files, hidden ones left out; docs/formats.md) in chunks
  // of at most 1 MiB, calling `progress` after each; the upload id for Import. kInvalidArgument
  // when `dir` is not a folder or holds no file, kIoError when a file cannot be read or changes
  // size meanwhile; the server's refusals (no write token: kPermissionDenied; too large:
  // kResourceExhausted) as they come.
  virtual Result<std::string> UploadBundle(const std::filesystem::path& dir, const UploadProgress& progress = {}) = 0;
  // Imports a finished upload. A bad bundle is the importer's error naming the file, line and
  // field ("readings.csv:6: column TC_214_B: 'abc' is not a number"), and the store is unchanged;
  // an existing name is kAlreadyExists unless `replace` (which needs role admin).
  virtual Result<ImportResult> Import(std::string_view upload_id, bool replace) = 0;
  // UploadBundle, then Import.
  Result<ImportResult> ImportBundle(const std::filesystem::path& dir, bool replace, const UploadProgress& progress = {});
  // Deletes an experiment. kNotFound for an unknown name.
  virtual Status Delete(std::string_view name) = 0;

  // Live experiments. CreateLive checks what an import of the bundle would (the errors name
  // experiment.toml or sensors.csv, line and field); an existing name is kAlreadyExists.
  virtual Result<CreateLiveResult> CreateLive(const CreateLiveRequest& request) = 0;
  // Acknowledged only once the rows are durable in the store; a refused batch (a late row, a row
  // that changes a stored one, a value that is not finite, an unknown column) is the server's
  // error naming `source:line` and the column, and none of its rows is stored.
  virtual Result<AppendRowsResult> AppendRows(const AppendRowsRequest& request) = 0;
  // Ends recording: the experiment becomes an ordinary one. kNotFound for an unknown name.
  virtual Result<CloseLiveResult> CloseLive(std::string_view experiment) = 0;

  // The version string the server sent in the handshake.
  virtual const std::string& server_version() const = 0;
  // What this connection may do, from HelloReply.role: "read", "write", "admin", "none" (the
  // server needs a token even to read), or "" from a server that does not say.
  virtual const std::string& role() const = 0;

 protected:
  Client() = default;
};

}  // namespace ts::client

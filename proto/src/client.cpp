// The blocking client: each call is one request and one reply, over the shared WireConnection
// (wire_connection.h: connect, handshake, a reader thread matching replies to requests by id; the
// same transport the SceneClient uses) or to a service in this process (InProcess). This file
// only converts requests and replies; both transports turn replies into Results alike
// (internal::CheckReply).
#include "ts/client/client.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>

#include "client_convert.h"
#include "ts/proto/envelope.h"
#include "ts/proto/host_port.h"
#include "wire_connection.h"

namespace ts::client {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using internal::Guarded;

// Requests after the handshake may wait for the server to compute a large frame; this bounds them.
constexpr std::chrono::seconds kRequestTimeout{60};
// Upload chunks: well under the server's 8 MiB limit, small enough for a lively progress line.
constexpr std::size_t kUploadChunkBytes = 1 << 20;

// Where a request goes and its reply comes from.
class Transport {
 public:
  virtual ~Transport() = default;
  // The reply to `request`: an ErrorReply is its Status, a reply of another body than `expected`
  // kInternal (internal::CheckReply).
  virtual Result<v1::Envelope> Call(v1::Envelope request, v1::Envelope::BodyCase expected,
                                    std::chrono::milliseconds timeout) = 0;
  virtual const std::string& server_version() const = 0;
  virtual const std::string& role() const = 0;
};

class WireTransport final : public Transport {
 public:
  explicit WireTransport(std::unique_ptr<internal::WireConnection> connection) : connection_(std::move(connection)) {}
  Result<v1::Envelope> Call(v1::Envelope request, v1::Envelope::BodyCase expected,
                            std::chrono::milliseconds timeout) override {
    auto reply = connection_->Call(std::move(request), expected, timeout);
    if (!reply.ok()) return reply.status();
    return std::move(reply->envelope);
  }
  const std::string& server_version() const override { return connection_->server_version(); }
  const std::string& role() const override { return connection_->role(); }

 private:
  std::unique_ptr<internal::WireConnection> connection_;
};

// Each request serialized, handed to the service in this process, its reply parsed: the bytes a
// server would see, without a socket (no deadline: the call runs on this thread).
class InProcessTransport final : public Transport {
 public:
  InProcessTransport(InProcessHandler handle, std::string server_version, std::string role)
      : handle_(std::move(handle)), server_version_(std::move(server_version)), role_(std::move(role)) {}
  Result<v1::Envelope> Call(v1::Envelope request, v1::Envelope::BodyCase expected, std::chrono::milliseconds) override {
    request.set_request_id(++next_id_);
    v1::Envelope reply;
    if (!reply.ParseFromString(handle_(request.SerializeAsString())))
      return Status::Internal("the service's reply to " + std::string(proto::KindName(request)) +
                              " is not an Envelope");
    return internal::CheckReply(request, std::move(reply), expected);
  }
  const std::string& server_version() const override { return server_version_; }
  const std::string& role() const override { return role_; }

 private:
  InProcessHandler handle_;
  std::string server_version_, role_;
  std::uint64_t next_id_ = 0;
};

class RequestClient final : public Client {
 public:
  explicit RequestClient(std::unique_ptr<Transport> transport) : transport_(std::move(transport)) {}

  Result<std::vector<ExperimentEntry>> ListExperiments() override {
    return Guarded([&]() -> Result<std::vector<ExperimentEntry>> { return DoListExperiments(); });
  }
  Result<ExperimentMetadata> GetMetadata(std::string_view name) override {
    return Guarded([&]() -> Result<ExperimentMetadata> { return DoGetMetadata(name); });
  }
  Result<Frame> GetFrame(const FrameRequest& request) override {
    return Guarded([&]() -> Result<Frame> { return DoGetFrame(request); });
  }

  Result<ProbeResult> Probe(const ProbeRequest& request) override {
    return Guarded([&]() -> Result<ProbeResult> {
      v1::Envelope e;
      *e.mutable_probe_request() = ToProto(request);
      return Ask<ProbeResult>(std::move(e), v1::Envelope::kProbeReply, &v1::Envelope::probe_reply);
    });
  }
  Result<VisibilityResult> Visibility(const VisibilityRequest& request) override {
    return Guarded([&]() -> Result<VisibilityResult> {
      v1::Envelope e;
      *e.mutable_visibility_request() = ToProto(request);
      return Ask<VisibilityResult>(std::move(e), v1::Envelope::kVisibilityReply, &v1::Envelope::visibility_reply);
    });
  }
  Result<DoseResult> Dose(const DoseRequest& request) override {
    return Guarded([&]() -> Result<DoseResult> {
      v1::Envelope e;
      *e.mutable_dose_request() = ToProto(request);
      return Ask<DoseResult>(std::move(e), v1::Envelope::kDoseReply, &v1::Envelope::dose_reply);
    });
  }
  Result<SweepResult> Sweep(const SweepRequest& request) override {
    return Guarded([&]() -> Result<SweepResult> {
      v1::Envelope e;
      *e.mutable_sweep_request() = ToProto(request);
      return Ask<SweepResult>(std::move(e), v1::Envelope::kSweepReply, &v1::Envelope::sweep_reply);
    });
  }
  Result<SensorSeries> GetSensorSeries(std::string_view experiment, std::string_view sensor_id) override {
    return Guarded([&]() -> Result<SensorSeries> {
      v1::Envelope e;
      e.mutable_sensor_series_request()->set_experiment(std::string(experiment));
      e.mutable_sensor_series_request()->set_sensor_id(std::string(sensor_id));
      return Ask<SensorSeries>(std::move(e), v1::Envelope::kSensorSeriesReply, &v1::Envelope::sensor_series_reply);
    });
  }
  Result<ServerStatus> GetServerStatus() override {
    return Guarded([&]() -> Result<ServerStatus> {
      v1::Envelope e;
      e.mutable_server_status_request();
      return Ask<ServerStatus>(std::move(e), v1::Envelope::kServerStatusReply, &v1::Envelope::server_status_reply);
    });
  }

  Result<HistoryResult> History(const HistoryRequest& request) override {
    return Guarded([&]() -> Result<HistoryResult> {
      v1::Envelope e;
      *e.mutable_history_request() = ToProto(request);
      return Ask<HistoryResult>(std::move(e), v1::Envelope::kHistoryReply, &v1::Envelope::history_reply);
    });
  }
  Result<FrontResult> Front(const FrontRequest& request) override {
    return Guarded([&]() -> Result<FrontResult> {
      v1::Envelope e;
      *e.mutable_front_request() = ToProto(request);
      return Ask<FrontResult>(std::move(e), v1::Envelope::kFrontReply, &v1::Envelope::front_reply);
    });
  }
  Result<CompareResult> Compare(const CompareRequest& request) override {
    return Guarded([&]() -> Result<CompareResult> {
      v1::Envelope e;
      *e.mutable_compare_request() = ToProto(request);
      return Ask<CompareResult>(std::move(e), v1::Envelope::kCompareReply, &v1::Envelope::compare_reply);
    });
  }
  Result<DifferenceResult> Difference(const DifferenceRequest& request) override {
    return Guarded([&]() -> Result<DifferenceResult> {
      v1::Envelope e;
      *e.mutable_difference_request() = ToProto(request);
      return Ask<DifferenceResult>(std::move(e), v1::Envelope::kDifferenceReply, &v1::Envelope::difference_reply);
    });
  }

  Result<std::string> UploadBundle(const fs::path& dir, const UploadProgress& progress) override {
    return Guarded([&]() -> Result<std::string> { return DoUpload(dir, progress); });
  }
  Result<ImportResult> Import(std::string_view upload_id, bool replace) override {
    return Guarded([&]() -> Result<ImportResult> {
      v1::Envelope e;
      e.mutable_import_request()->set_upload_id(std::string(upload_id));
      e.mutable_import_request()->set_replace(replace);
      return Ask<ImportResult>(std::move(e), v1::Envelope::kImportReply, &v1::Envelope::import_reply);
    });
  }
  Status Delete(std::string_view name) override {
    return Guarded([&]() -> Status {
      v1::Envelope e;
      e.mutable_delete_request()->set_experiment(std::string(name));
      auto reply = Call(std::move(e), v1::Envelope::kDeleteReply, Clock::now() + kRequestTimeout);
      return reply.ok() ? Status::Ok() : reply.status();
    });
  }

  Result<CreateLiveResult> CreateLive(const CreateLiveRequest& request) override {
    return Guarded([&]() -> Result<CreateLiveResult> {
      v1::Envelope e;
      *e.mutable_create_live_request() = ToProto(request);
      return Ask<CreateLiveResult>(std::move(e), v1::Envelope::kCreateLiveReply, &v1::Envelope::create_live_reply);
    });
  }
  Result<AppendRowsResult> AppendRows(const AppendRowsRequest& request) override {
    return Guarded([&]() -> Result<AppendRowsResult> {
      if (request.values.size() != request.times_s.size() * request.columns.size()) {
        return Status::InvalidArgument("AppendRows: " + std::to_string(request.values.size()) + " values for " +
                                       std::to_string(request.times_s.size()) + " rows of " +
                                       std::to_string(request.columns.size()) + " columns");
      }
      v1::Envelope e;
      *e.mutable_append_rows_request() = ToProto(request);
      return Ask<AppendRowsResult>(std::move(e), v1::Envelope::kAppendRowsReply, &v1::Envelope::append_rows_reply);
    });
  }
  Result<CloseLiveResult> CloseLive(std::string_view experiment) override {
    return Guarded([&]() -> Result<CloseLiveResult> {
      v1::Envelope e;
      e.mutable_close_live_request()->set_experiment(std::string(experiment));
      return Ask<CloseLiveResult>(std::move(e), v1::Envelope::kCloseLiveReply, &v1::Envelope::close_live_reply);
    });
  }

  const std::string& server_version() const override { return transport_->server_version(); }
  const std::string& role() const override { return transport_->role(); }

 private:
  struct BundleFile {
    fs::path path;
    std::string name;  // its path in the bundle
    std::uint64_t size = 0;
  };

  // The bundle's regular files, hidden ones left out, by name.
  static Result<std::vector<BundleFile>> BundleFiles(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return Status::InvalidArgument(dir.string() + ": bundle folder not found");
    std::vector<BundleFile> files;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.starts_with(".") || !it->is_regular_file(ec)) continue;
      const std::uint64_t size = it->file_size(ec);
      if (ec) break;
      files.push_back({it->path(), name, size});
    }
    if (ec) return Status::IoError(dir.string() + ": cannot list the folder: " + ec.message());
    if (files.empty()) return Status::InvalidArgument(dir.string() + ": the folder holds no file");
    std::sort(files.begin(), files.end(), [](const BundleFile& a, const BundleFile& b) { return a.name < b.name; });
    return files;
  }

  Result<std::string> DoUpload(const fs::path& dir, const UploadProgress& progress) {
    auto files = BundleFiles(dir);
    if (!files.ok()) return files.status();
    std::uint64_t total = 0;
    for (const auto& f : *files) total += f.size;
    v1::Envelope begin;
    begin.mutable_begin_upload_request()->set_total_bytes(total);
    auto began = Call(std::move(begin), v1::Envelope::kBeginUploadReply, Clock::now() + kRequestTimeout);
    if (!began.ok()) return began.status();
    const std::string id = began->begin_upload_reply().upload_id();

    std::uint64_t sent = 0;
    if (progress) progress(sent, total);
    std::string buffer;
    for (const auto& f : *files) {
      std::ifstream in(f.path, std::ios::binary);
      if (!in) return Status::IoError(f.path.string() + ": cannot open");
      std::uint64_t offset = 0;
      // An empty file still goes as one empty chunk, so that it exists on the server too.
      do {
        const auto want = static_cast<std::size_t>(std::min<std::uint64_t>(kUploadChunkBytes, f.size - offset));
        buffer.resize(want);
        in.read(buffer.data(), static_cast<std::streamsize>(want));
        if (static_cast<std::size_t>(in.gcount()) != want) {
          return Status::IoError(f.path.string() + ": changed while being uploaded (shorter than " +
                                 std::to_string(f.size) + " bytes)");
        }
        v1::Envelope chunk;
        v1::UploadChunkRequest* c = chunk.mutable_upload_chunk_request();
        c->set_upload_id(id);
        c->set_path(f.name);
        c->set_offset(offset);
        c->set_data(buffer);
        auto taken = Call(std::move(chunk), v1::Envelope::kUploadChunkReply, Clock::now() + kRequestTimeout);
        if (!taken.ok()) return taken.status();
        offset += want;
        sent += want;
        if (progress) progress(sent, total);
      } while (offset < f.size);
    }
    return id;
  }

  // One request, its reply's body converted by FromProto.
  template <typename Out, typename Body>
  Result<Out> Ask(v1::Envelope request, v1::Envelope::BodyCase expected, const Body& (v1::Envelope::*body)() const) {
    auto reply = Call(std::move(request), expected, Clock::now() + kRequestTimeout);
    if (!reply.ok()) return reply.status();
    return FromProto(((*reply).*body)());
  }

  Result<std::vector<ExperimentEntry>> DoListExperiments() {
    v1::Envelope request;
    request.mutable_list_experiments_request();
    auto reply = Call(std::move(request), v1::Envelope::kListExperimentsReply, Clock::now() + kRequestTimeout);
    if (!reply.ok()) return reply.status();
    return FromProto(reply->list_experiments_reply());
  }

  Result<ExperimentMetadata> DoGetMetadata(std::string_view name) {
    v1::Envelope request;
    request.mutable_get_metadata_request()->set_experiment(std::string(name));
    auto reply = Call(std::move(request), v1::Envelope::kGetMetadataReply, Clock::now() + kRequestTimeout);
    if (!reply.ok()) return reply.status();
    return FromProto(reply->get_metadata_reply());
  }

  Result<Frame> DoGetFrame(const FrameRequest& frame_request) {
    auto body = ToProto(frame_request);
    if (!body.ok()) return body.status();
    v1::Envelope request;
    *request.mutable_get_frame_request() = std::move(body).value();
    auto reply = Call(std::move(request), v1::Envelope::kGetFrameReply, Clock::now() + kRequestTimeout);
    if (!reply.ok()) return reply.status();
    return FromProto(reply->get_frame_reply());
  }

  // Sends `request` and waits for its reply. An ErrorReply becomes its Status; a reply of another
  // kind than `expected` is kInternal; a broken connection is kUnavailable.
  Result<v1::Envelope> Call(v1::Envelope request, v1::Envelope::BodyCase expected, Clock::time_point deadline) {
    const auto timeout = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    return transport_->Call(std::move(request), expected, std::max(timeout, std::chrono::milliseconds(1)));
  }

  std::unique_ptr<Transport> transport_;
};

}  // namespace

// Out of line, so that users of ts::client need not link ts_proto themselves.
Result<std::pair<std::string, std::uint16_t>> ParseHostPort(std::string_view text) {
  return proto::ParseHostPort(text);
}

Result<std::unique_ptr<Client>> Client::Connect(const std::string& host, std::uint16_t port,
                                                std::chrono::milliseconds timeout) {
  ConnectOptions options;
  options.timeout = timeout;
  return Connect(host, port, options);
}

Result<std::unique_ptr<Client>> Client::Connect(const std::string& host, std::uint16_t port,
                                                const ConnectOptions& options) {
  return Guarded([&]() -> Result<std::unique_ptr<Client>> {
    internal::WireOptions wire;
    wire.client_name = options.client_name;
    wire.token = options.token;
    wire.connect_timeout = options.timeout;
    wire.tls = options.tls;
    // A request-reply client opens no scene, so the server pushes nothing to it: nothing to keep.
    auto connection =
        internal::WireConnection::Open(host, port, wire, [](v1::Envelope, Clock::time_point, std::size_t) {});
    if (!connection.ok()) return connection.status();
    return std::unique_ptr<Client>(
        std::make_unique<RequestClient>(std::make_unique<WireTransport>(std::move(connection).value())));
  });
}

std::unique_ptr<Client> Client::InProcess(InProcessHandler handle, std::string server_version, std::string role) {
  return std::make_unique<RequestClient>(
      std::make_unique<InProcessTransport>(std::move(handle), std::move(server_version), std::move(role)));
}

Result<ImportResult> Client::ImportBundle(const fs::path& dir, bool replace, const UploadProgress& progress) {
  auto id = UploadBundle(dir, progress);
  if (!id.ok()) return id.status();
  return Import(*id, replace);
}

}  // namespace ts::client

// The blocking client: every call runs the Asio operations it needs on the Client's own io_context
// with run_one_until(deadline), so a call never waits past its deadline; on timeout the socket is
// closed, the aborted operation is allowed to complete, and the Client is marked broken.
#include "ts/client/client.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>

#include "asio.h"
#include "client_convert.h"
#include "ts/proto/envelope.h"
#include "ts/proto/framing.h"
#include "ts/proto/host_port.h"

namespace ts::client {
namespace {

namespace asio = boost::asio;
namespace fs = std::filesystem;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// Requests after the handshake may wait for the server to compute a large frame; this bounds them.
constexpr std::chrono::seconds kRequestTimeout{60};
constexpr std::size_t kReadChunkBytes = 64 * 1024;
// Upload chunks: well under the server's 8 MiB limit, small enough for a lively progress line.
constexpr std::size_t kUploadChunkBytes = 1 << 20;

// Runs `body`, turning an escaping exception (bad_alloc, an Asio or protobuf throw) into a Status:
// no exception leaves the library.
template <typename F>
auto Guarded(F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::exception& e) {
    return Status::Internal(std::string("client library error: ") + e.what());
  }
}

std::string Millis(Clock::duration d) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
}

class AsioClient final : public Client {
 public:
  AsioClient() : socket_(io_) {}
  ~AsioClient() override {
    boost::system::error_code ignored;
    socket_.close(ignored);
  }

  Status Open(const std::string& host, std::uint16_t port, const ConnectOptions& options) {
    const std::chrono::milliseconds timeout = options.timeout;
    const auto deadline = Clock::now() + timeout;
    const std::string where = host + ":" + std::to_string(port);

    tcp::resolver resolver(io_);
    tcp::resolver::results_type endpoints;
    boost::system::error_code ec;
    bool done = false;
    resolver.async_resolve(host, std::to_string(port), [&](const boost::system::error_code& e, auto results) {
      ec = e;
      endpoints = std::move(results);
      done = true;
    });
    if (!RunUntil(done, deadline, [&] { resolver.cancel(); })) {
      return Status::Unavailable("resolving " + host + " timed out after " + Millis(timeout));
    }
    if (ec) return Status::Unavailable("cannot resolve " + host + ": " + ec.message());

    done = false;
    asio::async_connect(socket_, endpoints, [&](const boost::system::error_code& e, const tcp::endpoint&) {
      ec = e;
      done = true;
    });
    if (!RunUntil(done, deadline, [&] { CloseSocket(); })) {
      return Status::Unavailable("connecting to " + where + " timed out after " + Millis(timeout));
    }
    if (ec) return Status::Unavailable("cannot connect to " + where + ": " + ec.message());
    socket_.set_option(tcp::no_delay(true), ec);

    v1::Envelope hello;
    hello.mutable_hello()->set_protocol_version(proto::kProtocolVersion);
    hello.mutable_hello()->set_client_name(options.client_name);
    hello.mutable_hello()->set_token(options.token);
    auto reply = Call(std::move(hello), v1::Envelope::kHelloReply, deadline);
    if (!reply.ok()) return reply.status();
    server_version_ = reply->hello_reply().server_version();
    role_ = reply->hello_reply().role();
    return Status::Ok();
  }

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

  const std::string& server_version() const override { return server_version_; }
  const std::string& role() const override { return role_; }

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

  void CloseSocket() {
    boost::system::error_code ignored;
    socket_.close(ignored);
  }

  // Runs io_ until `done` or `deadline`. On timeout calls `cancel` and lets the aborted operation
  // complete (its handler refers to locals of the caller). Returns whether `done` came in time.
  bool RunUntil(const bool& done, Clock::time_point deadline, const std::function<void()>& cancel) {
    io_.restart();
    while (!done && Clock::now() < deadline) {
      if (io_.run_one_until(deadline) == 0 && io_.stopped()) break;
    }
    if (done) return true;
    cancel();
    io_.restart();
    while (!done && io_.run_one() > 0) {
    }
    return false;
  }

  // Sends `request` with a fresh id and waits for the reply with that id. An ErrorReply becomes its
  // Status; a reply of another kind than `expected` is kInternal; I/O failures and timeouts are
  // kUnavailable and break the connection.
  Result<v1::Envelope> Call(v1::Envelope request, v1::Envelope::BodyCase expected, Clock::time_point deadline) {
    if (broken_) return Status::Unavailable("the connection to the server is broken; connect again");
    const std::uint64_t id = next_id_++;
    request.set_request_id(id);
    const std::string_view kind = proto::KindName(request);
    auto frame = proto::EncodeFrame(request);
    if (!frame.ok()) return frame.status();

    boost::system::error_code ec;
    bool done = false;
    asio::async_write(socket_, asio::buffer(*frame), [&](const boost::system::error_code& e, std::size_t) {
      ec = e;
      done = true;
    });
    if (!RunUntil(done, deadline, [&] { CloseSocket(); })) return Broken("sending " + std::string(kind) + " timed out");
    if (ec) return Broken("sending " + std::string(kind) + " failed: " + ec.message());

    for (;;) {
      while (auto message = decoder_.Next()) {
        if (message->request_id() == id) {
          if (message->has_error()) return proto::StatusFromError(message->error());
          if (message->body_case() != expected) {
            return Status::Internal("the server answered " + std::string(kind) + " with " +
                                    std::string(proto::KindName(*message)));
          }
          return std::move(*message);
        }
        // Id 0 carries errors about the stream itself; the server closes after sending one.
        if (message->request_id() == 0 && message->has_error()) {
          broken_ = true;
          return proto::StatusFromError(message->error());
        }
      }
      if (decoder_.failed()) return Broken("the server sent a malformed message: " + decoder_.status().message());
      std::size_t n = 0;
      done = false;
      socket_.async_read_some(asio::buffer(read_buffer_), [&](const boost::system::error_code& e, std::size_t got) {
        ec = e;
        n = got;
        done = true;
      });
      if (!RunUntil(done, deadline, [&] { CloseSocket(); })) {
        return Broken("no reply to " + std::string(kind) + " in time");
      }
      if (ec == asio::error::eof) return Broken("the server closed the connection");
      if (ec) return Broken("receiving the reply to " + std::string(kind) + " failed: " + ec.message());
      // A decoding error is reported by the failed() check on the next pass.
      (void)decoder_.Feed(std::string_view(read_buffer_.data(), n));
    }
  }

  Status Broken(std::string message) {
    broken_ = true;
    CloseSocket();
    return Status::Unavailable(std::move(message));
  }

  asio::io_context io_;
  tcp::socket socket_;
  proto::FrameDecoder decoder_;
  std::array<char, kReadChunkBytes> read_buffer_{};
  std::uint64_t next_id_ = 1;
  bool broken_ = false;
  std::string server_version_;
  std::string role_;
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
    auto client = std::make_unique<AsioClient>();
    TS_RETURN_IF_ERROR(client->Open(host, port, options));
    return std::unique_ptr<Client>(std::move(client));
  });
}

Result<ImportResult> Client::ImportBundle(const fs::path& dir, bool replace, const UploadProgress& progress) {
  auto id = UploadBundle(dir, progress);
  if (!id.ok()) return id.status();
  return Import(*id, replace);
}

}  // namespace ts::client

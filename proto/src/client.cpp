// The blocking client: every call runs the Asio operations it needs on the Client's own io_context
// with run_one_until(deadline), so a call never waits past its deadline; on timeout the socket is
// closed, the aborted operation is allowed to complete, and the Client is marked broken.
#include "ts/client/client.h"

#include <array>
#include <functional>

#include "asio.h"
#include "client_convert.h"
#include "ts/proto/envelope.h"
#include "ts/proto/framing.h"
#include "ts/proto/host_port.h"

namespace ts::client {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// Requests after the handshake may wait for the server to compute a large frame; this bounds them.
constexpr std::chrono::seconds kRequestTimeout{60};
constexpr std::size_t kReadChunkBytes = 64 * 1024;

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

  Status Open(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout) {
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
    hello.mutable_hello()->set_client_name("tunnelsight-client");
    auto reply = Call(std::move(hello), v1::Envelope::kHelloReply, deadline);
    if (!reply.ok()) return reply.status();
    server_version_ = reply->hello_reply().server_version();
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

  const std::string& server_version() const override { return server_version_; }

 private:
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
};

}  // namespace

// Out of line, so that users of ts::client need not link ts_proto themselves.
Result<std::pair<std::string, std::uint16_t>> ParseHostPort(std::string_view text) {
  return proto::ParseHostPort(text);
}

Result<std::unique_ptr<Client>> Client::Connect(const std::string& host, std::uint16_t port,
                                                std::chrono::milliseconds timeout) {
  return Guarded([&]() -> Result<std::unique_ptr<Client>> {
    auto client = std::make_unique<AsioClient>();
    TS_RETURN_IF_ERROR(client->Open(host, port, timeout));
    return std::unique_ptr<Client>(std::move(client));
  });
}

}  // namespace ts::client

// The remote data source: answers from tunnelsight-server through the client library, converted
// back to the core's answer structs so that they print exactly as the local ones. Connects on the
// first call, sending the access token it was given ("" for none). A server that cannot be reached
// (or a connection that breaks) is one message, "cannot reach the server at HOST:PORT: ...".
// Not thread-safe.
#pragma once

#include <memory>

#include "arguments.h"
#include "data_source.h"
#include "ts/client/client.h"

namespace ts::cli {

class RemoteSource final : public DataSource {
 public:
  explicit RemoteSource(ServerAddress server, std::string token = {}, client::TlsOptions tls = {})
      : server_(std::move(server)), token_(std::move(token)), tls_(std::move(tls)) {}

  std::string Where() const override { return "on " + server_.text; }
  Result<std::vector<store::ExperimentSummary>> List() override;
  Result<ExperimentDescription> Describe(const std::string& experiment) override;
  Result<ProbeAnswer> Probe(const ProbeQuestion& question) override;
  Result<core::VisibilityAnswer> Visibility(const VisibilityQuestion& question) override;
  Result<core::DoseAnswer> Dose(const DoseQuestion& question) override;
  Result<core::SweepAnswer> Sweep(const SweepQuestion& question) override;
  Result<core::Sensor> Series(const SeriesQuestion& question) override;

  // The connected client, connecting first when needed (for the commands that write).
  Result<client::Client*> Connection();
  // `status` as the user sees it: an unavailable server names the address.
  Status Failure(const Status& status) const;
  const ServerAddress& server() const { return server_; }
  bool has_token() const { return !token_.empty(); }

 private:
  ServerAddress server_;
  std::string token_;
  client::TlsOptions tls_;
  std::unique_ptr<client::Client> client_;
};

}  // namespace ts::cli

// The CLI's one data source: every answer comes through the client library, from a server
// (Remote: connects on the first call, sending the access token it was given, "" for none) or
// from the server's own service run in this process on a database file (Local). Both modes send
// the same requests and get the same replies, checked once by the service, converted here to the
// core's answer structs that the printers take, so that local and remote output cannot differ.
// A server that cannot be reached (or a connection that breaks) is one message, "cannot reach the
// server at HOST:PORT: ...". Not thread-safe.
#pragma once

#include <memory>
#include <optional>

#include "arguments.h"
#include "data_source.h"
#include "ts/client/client.h"

namespace ts::service {
class Service;
}

namespace ts::cli {

class ClientSource final : public DataSource {
 public:
  // A server at `server`.
  static std::unique_ptr<ClientSource> Remote(ServerAddress server, std::string token = {},
                                              client::TlsOptions tls = {});
  // The service on `store` (which must outlive the source), in this process; `db` names the file
  // in messages.
  static std::unique_ptr<ClientSource> Local(store::ExperimentStore& store, std::string db);
  ~ClientSource() override;

  std::string Where() const override { return where_; }
  Result<std::vector<ListedExperiment>> List() override;
  Result<ExperimentDescription> Describe(const std::string& experiment) override;
  Result<ProbeAnswer> Probe(const ProbeQuestion& question) override;
  Result<OnData<core::VisibilityAnswer>> Visibility(const VisibilityQuestion& question) override;
  Result<OnData<core::DoseAnswer>> Dose(const DoseQuestion& question) override;
  Result<OnData<core::SweepAnswer>> Sweep(const SweepQuestion& question) override;
  Result<core::Sensor> Series(const SeriesQuestion& question) override;

  // The connected client, connecting first when needed (for the commands that write).
  Result<client::Client*> Connection();
  // Drops the connection after it broke (kUnavailable): the next Connection() connects anew. Local:
  // nothing.
  void Disconnect();
  // `status` as the user sees it: an unavailable server names the address.
  Status Failure(const Status& status) const;
  // REQUIRES: a Remote source.
  const ServerAddress& server() const { return *server_; }
  bool has_token() const { return !token_.empty(); }

 private:
  ClientSource() = default;

  std::string where_;                    // "on HOST:PORT", "in FILE"
  std::optional<ServerAddress> server_;  // Remote only
  std::string token_;
  client::TlsOptions tls_;
  std::unique_ptr<service::Service> service_;  // Local only; outlives client_
  std::unique_ptr<client::Client> client_;
};

}  // namespace ts::cli

// How a client reaches a server started with TLS (--tls-cert/--tls-key): off by default.
#pragma once

#include <string>

namespace ts::client {

struct TlsOptions {
  bool enabled = false;
  // The PEM file that vouches for the server (its CA, or its self-signed certificate itself); ""
  // trusts the system's CAs. The server's name (or IP address) must match its certificate.
  std::string ca_file;
};

}  // namespace ts::client

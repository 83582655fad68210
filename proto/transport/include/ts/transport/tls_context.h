// TLS settings for the server (its certificate chain and private key) and for clients (whom they
// trust), as Boost.Asio SSL contexts: TLS 1.2 or later only. Errors name the file and what is wrong
// with it; nothing throws.
#pragma once

#include <boost/asio/ssl/context.hpp>
#include <filesystem>
#include <memory>
#include <string>

#include "ts/status.h"

namespace ts::transport {

// The server's context: `cert_file` a PEM certificate chain, `key_file` its PEM private key.
Result<std::shared_ptr<boost::asio::ssl::context>> ServerTlsContext(const std::filesystem::path& cert_file,
                                                                    const std::filesystem::path& key_file);

// A client's context: the server's certificate is verified against `ca_file` (a PEM file: a CA, or
// a self-signed server certificate itself), or against the system's trusted CAs when it is empty.
Result<std::shared_ptr<boost::asio::ssl::context>> ClientTlsContext(const std::filesystem::path& ca_file);

// What OpenSSL says about `ec`, made readable ("certificate verify failed", "wrong version number").
std::string TlsErrorText(const boost::system::error_code& ec);

}  // namespace ts::transport

// A self-signed TLS certificate for the tests (made with the openssl command, valid for localhost
// and 127.0.0.1): the certificate is also the CA file a client trusts.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace ts::testing {

struct Certificate {
  std::filesystem::path cert, key;  // PEM files in the directory given
};

// `dir`/NAME-cert.pem and `dir`/NAME-key.pem (the key private to its owner); nullopt when openssl
// failed.
std::optional<Certificate> MakeCertificate(const std::filesystem::path& dir, const std::string& name);

}  // namespace ts::testing

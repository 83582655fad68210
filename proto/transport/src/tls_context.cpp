#include "ts/transport/tls_context.h"

#include <openssl/err.h>

#include <boost/asio/ssl/error.hpp>
#include <system_error>

namespace ts::transport {
namespace ssl = boost::asio::ssl;

namespace {

constexpr auto kOptions = ssl::context::default_workarounds | ssl::context::no_sslv2 | ssl::context::no_sslv3 |
                          ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1 | ssl::context::single_dh_use;

Status Readable(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return Status::NotFound(what + " '" + file.string() + "' does not exist or is not a file");
  }
  return Status::Ok();
}

}  // namespace

std::string TlsErrorText(const boost::system::error_code& ec) {
  if (ec.category() == boost::asio::error::get_ssl_category()) {
    const auto code = static_cast<unsigned long>(ec.value());
    if (const char* reason = ERR_reason_error_string(code)) return std::string("TLS: ") + reason;
    char text[256] = {};
    ERR_error_string_n(code, text, sizeof text);
    return std::string("TLS: ") + text;
  }
  if (ec == ssl::error::stream_truncated) return "TLS: the peer closed the connection during the TLS exchange";
  return ec.message();
}

Result<std::shared_ptr<ssl::context>> ServerTlsContext(const std::filesystem::path& cert_file,
                                                       const std::filesystem::path& key_file) {
  TS_RETURN_IF_ERROR(Readable(cert_file, "--tls-cert"));
  TS_RETURN_IF_ERROR(Readable(key_file, "--tls-key"));
  auto context = std::make_shared<ssl::context>(ssl::context::tls_server);
  boost::system::error_code ec;
  context->set_options(kOptions, ec);
  if (context->use_certificate_chain_file(cert_file.string(), ec)) {
    return Status::InvalidArgument("--tls-cert '" + cert_file.string() + "': not a PEM certificate chain (" +
                                   TlsErrorText(ec) + ")");
  }
  if (context->use_private_key_file(key_file.string(), ssl::context::pem, ec)) {
    return Status::InvalidArgument("--tls-key '" + key_file.string() + "': not a PEM private key (" +
                                   TlsErrorText(ec) + ")");
  }
  if (SSL_CTX_check_private_key(context->native_handle()) != 1) {
    return Status::InvalidArgument("--tls-key '" + key_file.string() + "' does not belong to the certificate in '" +
                                   cert_file.string() + "'");
  }
  return context;
}

Result<std::shared_ptr<ssl::context>> ClientTlsContext(const std::filesystem::path& ca_file) {
  auto context = std::make_shared<ssl::context>(ssl::context::tls_client);
  boost::system::error_code ec;
  context->set_options(kOptions, ec);
  context->set_verify_mode(ssl::verify_peer, ec);
  if (ca_file.empty()) {
    if (context->set_default_verify_paths(ec)) return Status::Internal("TLS: cannot load the system's trusted CAs");
    return context;
  }
  TS_RETURN_IF_ERROR(Readable(ca_file, "--tls-ca"));
  if (context->load_verify_file(ca_file.string(), ec)) {
    return Status::InvalidArgument("--tls-ca '" + ca_file.string() + "': not a PEM certificate (" + TlsErrorText(ec) +
                                   ")");
  }
  return context;
}

}  // namespace ts::transport

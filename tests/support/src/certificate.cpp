#include "ts/testing/certificate.h"

#include <cstdlib>

namespace ts::testing {

std::optional<Certificate> MakeCertificate(const std::filesystem::path& dir, const std::string& name) {
  Certificate c{dir / (name + "-cert.pem"), dir / (name + "-key.pem")};
  const std::string command = "openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=localhost -addext "
                              "subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout '" +
                              c.key.string() + "' -out '" + c.cert.string() + "' >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return std::nullopt;
  std::error_code ec;
  std::filesystem::permissions(c.key, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::replace, ec);
  return c;
}

}  // namespace ts::testing

// TLS (issue 6): a server started with a certificate and key speaks only TLS; the client library
// (and so the CLI and the viewer) connects with TlsOptions, verifying the certificate against the
// given CA file and the server's name; every mismatch is a clear error, never a hang.
#include <gtest/gtest.h>

#include <string>

#include "test_support.h"
#include "ts/testing/certificate.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/transport/tls_context.h"

namespace ts::testing {
namespace {

constexpr const char* kExperiment = "memorial-615b";

class TlsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto made = MakeCertificate(dir_.path(), "server");
    ASSERT_TRUE(made) << "openssl could not make a certificate";
    cert_ = *made;
    auto context = transport::ServerTlsContext(cert_.cert, cert_.key);
    ASSERT_TRUE(context.ok()) << context.status().ToString();
    std::string error;
    server_ = TestServer::Start(&error, [&](server::ServerConfig& c) { c.session.tls = *context; });
    ASSERT_TRUE(server_) << error;
  }
  client::ConnectOptions Tls(std::string ca) const {
    client::ConnectOptions o;
    o.tls.enabled = true;
    o.tls.ca_file = std::move(ca);
    return o;
  }

  TempDir dir_{"tls"};
  Certificate cert_;
  std::unique_ptr<TestServer> server_;
};

TEST_F(TlsTest, ClientTrustingTheCertificateListsExperiments) {
  auto c = client::Client::Connect("127.0.0.1", server_->port(), Tls(cert_.cert.string()));
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  auto list = (*c)->ListExperiments();
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ((*list)[0].name, kExperiment);
}

TEST_F(TlsTest, TheServerNameMayBeTheHostNameInTheCertificate) {
  auto c = client::Client::Connect("localhost", server_->port(), Tls(cert_.cert.string()));
  EXPECT_TRUE(c.ok()) << c.status().ToString();
}

TEST_F(TlsTest, PlainClientIsToldTheServerSpeaksTls) {
  auto c = client::Client::Connect("127.0.0.1", server_->port());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("speaks TLS"), std::string::npos) << c.status().message();
}

TEST_F(TlsTest, CertificateNobodyVouchedForIsRefused) {
  auto other = MakeCertificate(dir_.path(), "other");
  ASSERT_TRUE(other);
  auto c = client::Client::Connect("127.0.0.1", server_->port(), Tls(other->cert.string()));
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("certificate verify failed"), std::string::npos) << c.status().message();
}

TEST_F(TlsTest, SceneStreamsKeyframesOverTls) {
  client::SceneClientOptions o;
  o.tls.enabled = true;
  o.tls.ca_file = cert_.cert.string();
  auto c = client::SceneClient::Connect("127.0.0.1", server_->port(), o);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  client::SceneSpec spec;
  spec.experiment = kExperiment;
  auto info = (*c)->OpenScene(spec, 600);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  auto k = (*c)->NextKeyframe(std::chrono::seconds(10));
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(k->fields.at(0).values.size(), static_cast<std::size_t>(spec.nx * spec.ny * spec.nz));
}

TEST(TlsPlainServerTest, TlsClientToAPlainServerFailsClearly) {
  TempDir dir("tls-plain");
  auto cert = MakeCertificate(dir.path(), "server");
  ASSERT_TRUE(cert);
  std::string error;
  auto server = TestServer::Start(&error);
  ASSERT_TRUE(server) << error;
  client::ConnectOptions o;
  o.tls.enabled = true;
  o.tls.ca_file = cert->cert.string();
  auto c = client::Client::Connect("127.0.0.1", server->port(), o);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("TLS"), std::string::npos) << c.status().message();
}

TEST(TlsContextTest, KeyOfAnotherCertificateIsRefusedNamingTheFile) {
  TempDir dir("tls-keys");
  auto a = MakeCertificate(dir.path(), "a");
  auto b = MakeCertificate(dir.path(), "b");
  ASSERT_TRUE(a && b);
  auto context = transport::ServerTlsContext(a->cert, b->key);
  ASSERT_FALSE(context.ok());
  EXPECT_NE(context.status().message().find(b->key.string()), std::string::npos) << context.status().message();
}

TEST(TlsContextTest, MissingCertificateFileIsNamed) {
  auto context = transport::ServerTlsContext("/nonexistent/cert.pem", "/nonexistent/key.pem");
  ASSERT_FALSE(context.ok());
  EXPECT_NE(context.status().message().find("/nonexistent/cert.pem"), std::string::npos);
}

}  // namespace
}  // namespace ts::testing

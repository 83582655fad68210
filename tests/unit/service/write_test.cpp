// The service's writes and permissions, through Service::Handle with the RequestContext a
// connection would pass: uploads, imports (with the real bundle importer), replace and delete on a
// real store, and every refusal leaving the store as it was.
#include <gtest/gtest.h>

#include <fstream>

#include "linear_store_test.h"
#include "ts/import/bundle.h"
#include "ts/service/service.h"
#include "ts/testing/temp_dir.h"

namespace ts::service {
namespace {

namespace fs = std::filesystem;
namespace v1 = ::tunnelsight::v1;
using testing::LinearExperiment;

RequestContext As(auth::Role role, std::string token_id = "line1") { return {role, "127.0.0.1:1", token_id}; }

class WriteTest : public testing::LinearStoreTest {
 protected:
  void SetUp() override {
    LinearStoreTest::SetUp();
    if (HasFatalFailure()) return;
    ServiceOptions options;
    options.upload_parent = dir_.path();
    options.experiment_changed = [this](const std::string& name) { changed_.push_back(name); };
    service_ = std::make_unique<Service>(*store_, options);
  }

  v1::Envelope Call(v1::Envelope request, const RequestContext& context) {
    request.set_request_id(7);
    v1::Envelope reply = service_->Handle(request, context);
    EXPECT_EQ(reply.request_id(), 7u);
    return reply;
  }
  static void ExpectError(const v1::Envelope& reply, v1::ErrorCode code, const std::string& field,
                          const std::string& message) {
    ASSERT_TRUE(reply.has_error()) << reply.DebugString();
    EXPECT_EQ(reply.error().code(), code) << reply.error().message();
    EXPECT_EQ(reply.error().field(), field);
    EXPECT_EQ(reply.error().message(), message);
  }
  std::vector<std::string> Names() {
    auto list = store_->List();
    EXPECT_TRUE(list.ok());
    std::vector<std::string> names;
    for (const auto& e : *list) names.push_back(e.name);
    return names;
  }
  // `experiment` written as a bundle into a fresh folder of this test.
  fs::path Bundle(const core::Experiment& experiment) {
    const fs::path dir = bundles_.path() / ("bundle" + std::to_string(++bundles_made_));
    EXPECT_TRUE(import::WriteBundle(experiment, dir).ok());
    return dir;
  }
  // Uploads every file of `dir` in chunks of `chunk` bytes; the upload id, "" on failure.
  std::string Upload(const fs::path& dir, const RequestContext& context, std::size_t chunk = 1000) {
    std::uint64_t total = 0;
    for (const auto& f : fs::directory_iterator(dir)) total += fs::file_size(f.path());
    v1::Envelope begin;
    begin.mutable_begin_upload_request()->set_total_bytes(total);
    const v1::Envelope began = Call(begin, context);
    if (!began.has_begin_upload_reply()) {
      ADD_FAILURE() << began.DebugString();
      return "";
    }
    const std::string id = began.begin_upload_reply().upload_id();
    for (const auto& f : fs::directory_iterator(dir)) {
      const std::string bytes = ::ts::testing::ReadAll(f.path());
      for (std::size_t at = 0; at < bytes.size(); at += chunk) {
        v1::Envelope e;
        auto* c = e.mutable_upload_chunk_request();
        c->set_upload_id(id);
        c->set_path(f.path().filename().string());
        c->set_offset(at);
        c->set_data(bytes.substr(at, chunk));
        const v1::Envelope r = Call(e, context);
        if (!r.has_upload_chunk_reply()) {
          ADD_FAILURE() << r.DebugString();
          return "";
        }
      }
    }
    return id;
  }
  v1::Envelope Import(const std::string& id, bool replace, const RequestContext& context) {
    v1::Envelope e;
    e.mutable_import_request()->set_upload_id(id);
    e.mutable_import_request()->set_replace(replace);
    return Call(e, context);
  }
  v1::Envelope Delete(const std::string& name, const RequestContext& context) {
    v1::Envelope e;
    e.mutable_delete_request()->set_experiment(name);
    return Call(e, context);
  }
  v1::Envelope Metadata(const std::string& name) {
    v1::Envelope e;
    e.mutable_get_metadata_request()->set_experiment(name);
    return Call(e, As(auth::Role::kRead));
  }
  double ProbeTemperature(const std::string& name) {
    v1::Envelope e;
    auto* p = e.mutable_probe_request();
    p->set_experiment(name);
    p->set_time_s(10);
    p->add_fields("temperature");
    auto* point = p->add_points();
    point->set_x(40);
    point->set_z(3);
    const v1::Envelope r = Call(e, As(auth::Role::kRead));
    EXPECT_TRUE(r.has_probe_reply()) << r.DebugString();
    return r.has_probe_reply() ? r.probe_reply().fields(0).values(0) : 0.0;
  }

  ::ts::testing::TempDir bundles_{"service-bundles"};
  int bundles_made_ = 0;
  std::vector<std::string> changed_;
  std::unique_ptr<Service> service_;
};

TEST_F(WriteTest, ReadRoleCannotDeleteAndNothingChanges) {
  ExpectError(Delete("linear-tunnel", As(auth::Role::kRead)), v1::ERROR_CODE_PERMISSION_DENIED, "token",
              "deleting needs a token with role write or admin; this connection has role read");
  EXPECT_EQ(Names(), std::vector<std::string>{"linear-tunnel"});
  EXPECT_TRUE(changed_.empty());
}

TEST_F(WriteTest, DefaultContextReadsButDoesNotWrite) {
  v1::Envelope list;
  list.mutable_list_experiments_request();
  EXPECT_TRUE(service_->Handle(list).has_list_experiments_reply());
  v1::Envelope begin;
  begin.mutable_begin_upload_request()->set_total_bytes(10);
  ExpectError(service_->Handle(begin), v1::ERROR_CODE_PERMISSION_DENIED, "token",
              "uploading needs a token with role write or admin; this connection has role read");
}

TEST_F(WriteTest, ConnectionWithoutRoleCannotRead) {
  v1::Envelope list;
  list.mutable_list_experiments_request();
  ExpectError(Call(list, As(auth::Role::kNone, "")), v1::ERROR_CODE_PERMISSION_DENIED, "token",
              "reading needs a token with role read, write or admin; this connection has no token");
  v1::Envelope metadata;
  metadata.mutable_get_metadata_request()->set_experiment("linear-tunnel");
  EXPECT_EQ(Call(metadata, As(auth::Role::kNone, "")).error().code(), v1::ERROR_CODE_PERMISSION_DENIED);
}

TEST_F(WriteTest, WriteRoleUploadsAndImportsABundle) {
  const std::string id = Upload(Bundle(LinearExperiment("second-tunnel")), As(auth::Role::kWrite), 700);
  const v1::Envelope reply = Import(id, false, As(auth::Role::kWrite));
  ASSERT_TRUE(reply.has_import_reply()) << reply.DebugString();
  EXPECT_EQ(reply.import_reply().experiment().name(), "second-tunnel");
  EXPECT_EQ(reply.import_reply().experiment().sensor_count(), 11);
  EXPECT_EQ(reply.import_reply().experiment().end_time_s(), 30.0);
  EXPECT_EQ(Names(), (std::vector<std::string>{"linear-tunnel", "second-tunnel"}));
  EXPECT_TRUE(Metadata("second-tunnel").has_get_metadata_reply());
  EXPECT_EQ(changed_, std::vector<std::string>{"second-tunnel"});
  EXPECT_EQ(service_->uploads()->size(), 0u);
}

TEST_F(WriteTest, UploadContinuesOnAnyConnectionOfTheSameToken) {
  const fs::path dir = Bundle(LinearExperiment("second-tunnel"));
  const std::string id = Upload(dir, RequestContext{auth::Role::kWrite, "127.0.0.1:5", "line4"});
  EXPECT_TRUE(Import(id, false, RequestContext{auth::Role::kWrite, "127.0.0.1:6", "line4"}).has_import_reply());
}

TEST_F(WriteTest, UploadOfAnotherTokenIsNotFound) {
  const std::string id = Upload(Bundle(LinearExperiment("second-tunnel")), As(auth::Role::kWrite, "line2"));
  const v1::Envelope reply = Import(id, false, As(auth::Role::kAdmin, "line3"));
  ASSERT_TRUE(reply.has_error());
  EXPECT_EQ(reply.error().code(), v1::ERROR_CODE_NOT_FOUND);
  EXPECT_EQ(reply.error().field(), "upload_id");
  EXPECT_EQ(Names(), std::vector<std::string>{"linear-tunnel"});
}

TEST_F(WriteTest, BadBundleGetsTheImportersErrorAndChangesNothing) {
  const fs::path dir = Bundle(LinearExperiment("second-tunnel"));
  std::string readings = ::ts::testing::ReadAll(dir / "readings.csv");
  const std::size_t line3 = readings.find('\n', readings.find('\n') + 1) + 1;
  const std::size_t cell = readings.find(',', line3) + 1;
  readings.replace(cell, readings.find(',', cell) - cell, "abc");
  ::ts::testing::WriteAll(dir / "readings.csv", readings);

  const v1::Envelope reply = Import(Upload(dir, As(auth::Role::kWrite)), false, As(auth::Role::kWrite));
  ASSERT_TRUE(reply.has_error()) << reply.DebugString();
  EXPECT_EQ(reply.error().code(), v1::ERROR_CODE_INVALID_ARGUMENT);
  EXPECT_EQ(reply.error().field(), "upload_id");
  EXPECT_TRUE(reply.error().message().starts_with("readings.csv:3: column ")) << reply.error().message();
  EXPECT_NE(reply.error().message().find("'abc' is not a number"), std::string::npos) << reply.error().message();
  EXPECT_EQ(reply.error().message().find(dir_.path().string()), std::string::npos) << reply.error().message();
  EXPECT_EQ(Names(), std::vector<std::string>{"linear-tunnel"});
  EXPECT_TRUE(changed_.empty());
  EXPECT_EQ(service_->uploads()->size(), 0u);
}

TEST_F(WriteTest, MissingBundleFileIsNamed) {
  const fs::path dir = Bundle(LinearExperiment("second-tunnel"));
  fs::remove(dir / "sensors.csv");
  const v1::Envelope reply = Import(Upload(dir, As(auth::Role::kWrite)), false, As(auth::Role::kWrite));
  ASSERT_TRUE(reply.has_error());
  EXPECT_TRUE(reply.error().message().starts_with("sensors.csv: ")) << reply.error().message();
}

TEST_F(WriteTest, EveryFailedImportRemovesItsUploadedFiles) {
  // What is left in the upload folder: its owner mark only.
  const auto left = [this] {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(service_->uploads()->root()))
      names.push_back(entry.path().filename().string());
    return names;
  };
  const std::vector<std::string> nothing{".owner"};
  // Refused when the bundle is opened (sensors.csv), while it is streamed (a signal's cell, the
  // last file read), and by the store (a taken name).
  fs::path dir = Bundle(LinearExperiment("third-tunnel"));
  ::ts::testing::WriteAll(dir / "sensors.csv", "id,kind\n");
  EXPECT_TRUE(Import(Upload(dir, As(auth::Role::kWrite)), false, As(auth::Role::kWrite)).has_error());
  EXPECT_EQ(left(), nothing);

  dir = Bundle(LinearExperiment("third-tunnel"));
  ::ts::testing::WriteAll(dir / "signals.csv", "time_s,hrr_kw\n0,1\n1,x\n");
  const v1::Envelope streamed = Import(Upload(dir, As(auth::Role::kWrite)), false, As(auth::Role::kWrite));
  ExpectError(streamed, v1::ERROR_CODE_INVALID_ARGUMENT, "upload_id", "signals.csv:3: column hrr_kw: 'x' is not a number");
  EXPECT_EQ(left(), nothing);

  EXPECT_TRUE(Import(Upload(Bundle(LinearExperiment()), As(auth::Role::kWrite)), false, As(auth::Role::kWrite))
                  .has_error());
  EXPECT_EQ(left(), nothing);
  EXPECT_EQ(Names(), std::vector<std::string>{"linear-tunnel"});
  EXPECT_TRUE(changed_.empty());
}

TEST_F(WriteTest, IncompleteUploadIsRefusedAndCanBeFinished) {
  v1::Envelope begin;
  begin.mutable_begin_upload_request()->set_total_bytes(5);
  const std::string id = Call(begin, As(auth::Role::kWrite)).begin_upload_reply().upload_id();
  ExpectError(Import(id, false, As(auth::Role::kWrite)), v1::ERROR_CODE_INVALID_ARGUMENT, "upload_id",
              "the upload is incomplete: 0 of 5 bytes received");
  EXPECT_EQ(service_->uploads()->size(), 1u);
}

TEST_F(WriteTest, ExistingNameNeedsReplace) {
  const std::string id = Upload(Bundle(LinearExperiment()), As(auth::Role::kAdmin));
  const v1::Envelope reply = Import(id, false, As(auth::Role::kAdmin));
  ASSERT_TRUE(reply.has_error());
  EXPECT_EQ(reply.error().code(), v1::ERROR_CODE_ALREADY_EXISTS);
  EXPECT_EQ(reply.error().field(), "replace");
  EXPECT_NE(reply.error().message().find("import with replace"), std::string::npos);
}

TEST_F(WriteTest, ReplaceNeedsAdmin) {
  core::Experiment changed = LinearExperiment();
  changed.info.title = "Replaced";
  const std::string id = Upload(Bundle(changed), As(auth::Role::kWrite));
  ExpectError(Import(id, true, As(auth::Role::kWrite)), v1::ERROR_CODE_PERMISSION_DENIED, "token",
              "replacing an experiment needs a token with role admin; this connection has role write");
  EXPECT_EQ(Metadata("linear-tunnel").get_metadata_reply().title(), "Linear test tunnel");
}

TEST_F(WriteTest, AdminReplaceServesTheNewDataNotCachedOldData) {
  const double before = ProbeTemperature("linear-tunnel");
  EXPECT_EQ(Metadata("linear-tunnel").get_metadata_reply().title(), "Linear test tunnel");
  core::Experiment changed = LinearExperiment();
  changed.info.title = "Replaced";
  for (auto& s : changed.sensors) {
    for (float& v : s.series.values) v += 100.0f;
  }
  const std::string id = Upload(Bundle(changed), As(auth::Role::kAdmin));
  const v1::Envelope reply = Import(id, true, As(auth::Role::kAdmin));
  ASSERT_TRUE(reply.has_import_reply()) << reply.DebugString();
  ASSERT_EQ(reply.import_reply().notes_size(), 1);
  EXPECT_EQ(Metadata("linear-tunnel").get_metadata_reply().title(), "Replaced");
  EXPECT_NEAR(ProbeTemperature("linear-tunnel"), before + 100.0, 1e-3);
  EXPECT_EQ(changed_, std::vector<std::string>{"linear-tunnel"});
}

TEST_F(WriteTest, DeleteRemovesTheExperimentAndItsCachedCopies) {
  EXPECT_GT(ProbeTemperature("linear-tunnel"), 0.0);
  EXPECT_EQ(service_->cache().size(), 1u);
  const v1::Envelope reply = Delete("linear-tunnel", As(auth::Role::kWrite));
  EXPECT_TRUE(reply.has_delete_reply()) << reply.DebugString();
  EXPECT_TRUE(Names().empty());
  EXPECT_EQ(service_->cache().size(), 0u);
  EXPECT_EQ(service_->models().size(), 0u);
  ExpectError(Metadata("linear-tunnel"), v1::ERROR_CODE_NOT_FOUND, "experiment", "no experiment named 'linear-tunnel'");
  EXPECT_EQ(changed_, std::vector<std::string>{"linear-tunnel"});
}

TEST_F(WriteTest, DeleteOfAnUnknownExperimentIsNotFound) {
  ExpectError(Delete("nothing-here", As(auth::Role::kWrite)), v1::ERROR_CODE_NOT_FOUND, "experiment",
              "no experiment named 'nothing-here'");
  ExpectError(Delete("", As(auth::Role::kWrite)), v1::ERROR_CODE_INVALID_ARGUMENT, "experiment",
              "the request names no experiment");
}

TEST_F(WriteTest, UploadsGoUnderTheConfiguredDirectory) {
  ASSERT_NE(service_->uploads(), nullptr);
  EXPECT_EQ(service_->uploads()->root().parent_path(), dir_.path());
}

}  // namespace
}  // namespace ts::service

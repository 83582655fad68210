// Remote import and delete against a real tunnelsight-server started with --tokens: writes without
// a token, or with a token of too low a role, are refused with a clear error and leave the store as
// it was; a write token imports the sample bundle (what `info` then shows is byte for byte what a
// local import shows) and deletes it; a bad bundle gets the importer's error; a wrong token is
// refused at the handshake; --require-read-token refuses reads without a token; a token file
// others can read keeps the server from starting.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include "cli_process.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

const std::string kReadToken = "read-token-0123456789abcdef";
const std::string kWriteToken = "write-token-0123456789abcdef";
const std::string kAdminToken = "admin-token-0123456789abcdef";

std::string Sample() { return std::string(TS_SAMPLES_DIR) + "/memorial-615b"; }

class RemoteWritesCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A token in the developer's environment must not leak into the tests that send none.
    ::unsetenv("TUNNELSIGHT_TOKEN");
    db_ = (dir_.path() / "experiments.db").string();
    ASSERT_EQ(RunCli({"--db", db_, "list"}, dir_.path()).exit_code, 0);  // creates the empty database
    tokens_ = dir_.path() / "tokens";
    WriteAll(tokens_, "# roles for the tests\n" + kReadToken + " read\n" + kWriteToken + " write\n" + kAdminToken +
                          " admin\n");
    ASSERT_EQ(::chmod(tokens_.c_str(), 0600), 0);
    Start({});
  }

  void Start(std::vector<std::string> extra) {
    server_.reset();
    std::vector<std::string> args = {"--db", db_, "--threads", "2", "--tokens", tokens_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    auto server = StartServer(TS_SERVER_BIN, args, dir_.path() / "server-stderr");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::make_unique<ServerChild>(std::move(*server));
  }

  CliOutcome Remote(std::vector<std::string> args, const std::string& token = "") {
    std::vector<std::string> full = {"--server", server_->Address()};
    if (!token.empty()) full.insert(full.end(), {"--token", token});
    full.insert(full.end(), args.begin(), args.end());
    return RunCli(full, scratch_.path());
  }
  CliOutcome Local(const std::vector<std::string>& args, const std::string& db) {
    std::vector<std::string> full = {"--db", db};
    full.insert(full.end(), args.begin(), args.end());
    return RunCli(full, scratch_.path());
  }
  void ExpectNothingStored() {
    const CliOutcome list = Remote({"list"});
    ASSERT_EQ(list.exit_code, 0) << list.err;
    EXPECT_EQ(list.out, "no experiments on " + server_->Address() + "\n");
  }
  void ImportSample() {
    const CliOutcome imported = Remote({"import", Sample()}, kWriteToken);
    ASSERT_EQ(imported.exit_code, 0) << imported.err;
  }
  // A copy of the sample whose readings.csv has 'abc' in the first sensor's cell on line 3.
  fs::path BadBundle() {
    const fs::path bad = dir_.path() / "bad-bundle";
    fs::copy(Sample(), bad, fs::copy_options::recursive);
    std::string readings = ReadAll(bad / "readings.csv");
    const std::size_t line3 = readings.find('\n', readings.find('\n') + 1) + 1;
    const std::size_t cell = readings.find(',', line3) + 1;
    readings.replace(cell, readings.find(',', cell) - cell, "abc");
    WriteAll(bad / "readings.csv", readings);
    return bad;
  }

  TempDir dir_{"remote-writes"};
  TempDir scratch_{"remote-writes-run"};
  std::string db_;
  fs::path tokens_;
  std::unique_ptr<ServerChild> server_;
};

TEST_F(RemoteWritesCliTest, ImportWithoutTokenIsRefusedAndNothingChanges) {
  const CliOutcome r = Remote({"import", Sample()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "tunnelsight: error: uploading needs a token with role write or admin; this connection has role read "
            "(give one with --token TOKEN or TUNNELSIGHT_TOKEN)\n");
  ExpectNothingStored();
}

TEST_F(RemoteWritesCliTest, ImportWithReadTokenIsRefused) {
  const CliOutcome r = Remote({"import", Sample()}, kReadToken);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "tunnelsight: error: uploading needs a token with role write or admin; this connection has role read\n");
  ExpectNothingStored();
}

TEST_F(RemoteWritesCliTest, WriteTokenImportsTheSampleWithAProgressLine) {
  const CliOutcome r = Remote({"import", Sample()}, kWriteToken);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "imported memorial-615b: 214 sensors, t = 0.0 .. 2507.0 s, on " + server_->Address() + "\n");
  EXPECT_NE(r.err.find("uploading memorial-615b: 0.0 / "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" kB (100 %)\n"), std::string::npos) << r.err;

  const CliOutcome list = Remote({"list"});
  ASSERT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("memorial-615b"), std::string::npos) << list.out;
  const CliOutcome info = Remote({"info", "memorial-615b", "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  // The server stored what a local import stores.
  const std::string local_db = (dir_.path() / "local.db").string();
  ASSERT_EQ(Local({"import", Sample()}, local_db).exit_code, 0);
  const CliOutcome local_info = Local({"info", "memorial-615b", "--json"}, local_db);
  EXPECT_EQ(info.out, local_info.out);
}

TEST_F(RemoteWritesCliTest, TokenFromTheEnvironmentIsUsed) {
  ::setenv("TUNNELSIGHT_TOKEN", kWriteToken.c_str(), 1);
  const CliOutcome r = Remote({"import", Sample(), "--json"});
  ::unsetenv("TUNNELSIGHT_TOKEN");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.starts_with("{\"imported\":{\"name\":\"memorial-615b\",\"title\":\"Memorial Tunnel, test 615B"))
      << r.out;
  EXPECT_NE(r.out.find("\"sensor_count\":214,\"start_time_s\":0,\"end_time_s\":2507,"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.ends_with(",\"notes\":[]}\n")) << r.out;
}

TEST_F(RemoteWritesCliTest, BadBundleGetsTheImportersErrorAndNothingChanges) {
  const CliOutcome r = Remote({"import", BadBundle().string()}, kWriteToken);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(r.err.ends_with("tunnelsight: error: readings.csv:3: column TC_214_A: 'abc' is not a number\n")) << r.err;
  ExpectNothingStored();
}

TEST_F(RemoteWritesCliTest, ExistingNameNeedsReplaceAndReplaceNeedsAdmin) {
  ImportSample();
  const CliOutcome again = Remote({"import", Sample()}, kWriteToken);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("import with replace (a token of role admin) to replace it"), std::string::npos)
      << again.err;
  const CliOutcome as_writer = Remote({"import", Sample(), "--replace"}, kWriteToken);
  EXPECT_EQ(as_writer.exit_code, 1);
  EXPECT_NE(as_writer.err.find("replacing an experiment needs a token with role admin; this connection has role "
                               "write"),
            std::string::npos)
      << as_writer.err;
  const CliOutcome as_admin = Remote({"import", Sample(), "--replace"}, kAdminToken);
  ASSERT_EQ(as_admin.exit_code, 0) << as_admin.err;
  EXPECT_TRUE(as_admin.out.starts_with("note: replaced the experiment 'memorial-615b' stored before\nimported "))
      << as_admin.out;
}

TEST_F(RemoteWritesCliTest, DeleteIsRefusedWithReadAndWorksWithWrite) {
  ImportSample();
  const CliOutcome refused = Remote({"delete", "memorial-615b"}, kReadToken);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_EQ(refused.err,
            "tunnelsight: error: deleting needs a token with role write or admin; this connection has role read\n");
  EXPECT_EQ(Remote({"info", "memorial-615b"}).exit_code, 0);

  const CliOutcome deleted = Remote({"delete", "memorial-615b"}, kWriteToken);
  ASSERT_EQ(deleted.exit_code, 0) << deleted.err;
  EXPECT_EQ(deleted.out, "deleted memorial-615b\n");
  const CliOutcome info = Remote({"info", "memorial-615b"});
  EXPECT_EQ(info.exit_code, 1);
  EXPECT_EQ(info.err, "tunnelsight: error: no experiment named 'memorial-615b'\n");
  ExpectNothingStored();
}

TEST_F(RemoteWritesCliTest, DeleteOfAnUnknownNameIsAUserError) {
  const CliOutcome r = Remote({"delete", "nothing-here", "--json"}, kAdminToken);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tunnelsight: error: no experiment named 'nothing-here'\n");
}

TEST_F(RemoteWritesCliTest, DeleteJsonNamesTheExperiment) {
  ImportSample();
  const CliOutcome r = Remote({"delete", "memorial-615b", "--json"}, kWriteToken);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "{\"deleted\":\"memorial-615b\"}\n");
}

TEST_F(RemoteWritesCliTest, LocalImportAndDeleteSpeakTheSameJson) {
  const std::string local_db = (dir_.path() / "local.db").string();
  const CliOutcome local = Local({"import", Sample(), "--json"}, local_db);
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const CliOutcome remote = Remote({"import", Sample(), "--json"}, kWriteToken);
  ASSERT_EQ(remote.exit_code, 0) << remote.err;
  // Equal up to the import time.
  const auto without_time = [](const std::string& json) { return json.substr(0, json.find("\"imported_at_unix_s\"")); };
  EXPECT_EQ(without_time(local.out), without_time(remote.out));
  EXPECT_TRUE(local.out.ends_with("},\"notes\":[]}\n")) << local.out;
  EXPECT_EQ(Local({"delete", "memorial-615b", "--json"}, local_db).out, "{\"deleted\":\"memorial-615b\"}\n");
}

TEST_F(RemoteWritesCliTest, WrongTokenIsRefusedAtTheHandshake) {
  const CliOutcome r = Remote({"list"}, "not-a-valid-token-0123456789");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tunnelsight: error: the token is not valid on this server\n");
}

TEST_F(RemoteWritesCliTest, RequireReadTokenRefusesReadsWithoutOne) {
  Start({"--require-read-token"});
  const CliOutcome refused = Remote({"list"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_EQ(refused.err,
            "tunnelsight: error: reading needs a token with role read, write or admin; this connection has no token "
            "(give one with --token TOKEN or TUNNELSIGHT_TOKEN)\n");
  const CliOutcome allowed = Remote({"list"}, kReadToken);
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
  EXPECT_EQ(allowed.out, "no experiments on " + server_->Address() + "\n");
}

TEST_F(RemoteWritesCliTest, TokenOptionsThatCannotApplyAreUsageErrors) {
  EXPECT_EQ(Local({"--token", kWriteToken, "list"}, db_).exit_code, 2);
  EXPECT_EQ(Local({"import", Sample(), "--replace"}, db_).exit_code, 2);
  const CliOutcome fds = Remote({"import", "--fds", "a.fds", "a_devc.csv"}, kWriteToken);
  EXPECT_EQ(fds.exit_code, 2);
  EXPECT_NE(fds.err.find("import --fds works on a database file only"), std::string::npos) << fds.err;
  EXPECT_EQ(Remote({"export", "memorial-615b", "out"}, kWriteToken).exit_code, 2);
}

TEST_F(RemoteWritesCliTest, TokenFileOthersCanReadKeepsTheServerFromStarting) {
  server_.reset();
  ASSERT_EQ(::chmod(tokens_.c_str(), 0644), 0);
  auto child = ChildProcess::Start({TS_SERVER_BIN, "--db", db_, "--tokens", tokens_.string(), "--listen", "127.0.0.1:0"},
                                   SpawnOptions{std::nullopt, dir_.path() / "refused-stderr"});
  ASSERT_TRUE(child.ok()) << child.status().ToString();
  auto code = (*child)->Wait(std::chrono::seconds(10));
  ASSERT_TRUE(code.ok());
  EXPECT_EQ(*code, 1);
  const std::string err = ReadAll(dir_.path() / "refused-stderr");
  EXPECT_NE(
      err.find(" level=error msg=\"--tokens: token file '" + tokens_.string() +
               "' is open to group or others (mode 0644); make it private: chmod 600 " + tokens_.string() + "\"\n"),
      std::string::npos)
      << err;
}

}  // namespace
}  // namespace ts::testing

// The real tunnelsight-server binary: flags, the "listening on" line, serving the client library,
// and a clean exit on SIGTERM.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <sstream>
#include <thread>

#include "test_support.h"
#include "ts/client/client.h"
#include "ts/testing/child_process.h"

namespace ts::testing {
namespace {

using namespace std::chrono_literals;

// tunnelsight-server with `args`, stderr into `stderr_file`.
// Whether `text` appears in `file` within 10 s.
bool WaitForLog(const std::filesystem::path& file, const std::string& text) {
  for (int i = 0; i < 200; ++i) {
    if (ReadAll(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

Result<std::unique_ptr<ChildProcess>> StartBinary(std::vector<std::string> args,
                                                  const std::filesystem::path& stderr_file) {
  args.insert(args.begin(), TS_SERVER_BIN);
  return ChildProcess::Start(args, {.env = std::nullopt, .stderr_file = stderr_file});
}

TEST(ServerBinaryTest, ServesTheClientAndExitsCleanlyOnSigterm) {
  TempDir dir("binary");
  const auto db = dir.path() / "experiments.db";
  ASSERT_TRUE(MakeSampleDatabase(db).ok());
  // StartServer requires the first stdout line to be "listening on 127.0.0.1:PORT", PORT digits only.
  auto server = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  ASSERT_NE(server->port, 0);

  auto c = client::Client::Connect("127.0.0.1", server->port);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  auto list = (*c)->ListExperiments();
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ASSERT_EQ(list->size(), 1u);
  auto meta = (*c)->GetMetadata((*list)[0].name);
  ASSERT_TRUE(meta.ok()) << meta.status().ToString();
  client::FrameRequest request;
  request.experiment = meta->name;
  request.time_s = meta->keyframe_times_s.at(meta->keyframe_times_s.size() / 2);
  auto frame = (*c)->GetFrame(request);
  ASSERT_TRUE(frame.ok()) << frame.status().ToString();
  EXPECT_EQ(frame->fields.at("temperature").size(), static_cast<std::size_t>(request.nx * request.ny * request.nz));

  const auto code = server->process->Terminate(10s);
  ASSERT_TRUE(code.ok()) << code.status().ToString();
  EXPECT_EQ(*code, 0);
  const std::string log = ReadAll(dir.path() / "stderr.txt");
  EXPECT_NE(log.find("kind=get_frame experiment=memorial-615b"), std::string::npos) << log;
  EXPECT_NE(log.find("outcome=ok"), std::string::npos) << log;
}

void WritePrivate(const std::filesystem::path& file, const std::string& text) {
  WriteAll(file, text);
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
}

Status Reads(std::uint16_t port, const std::string& token) {
  client::ConnectOptions options;
  options.token = token;
  auto c = client::Client::Connect("127.0.0.1", port, options);
  if (!c.ok()) return c.status();
  auto list = (*c)->ListExperiments();
  return list.ok() ? Status::Ok() : list.status();
}

// The service's command line: everything from the config file, and SIGHUP rotating the tokens.
TEST(ServerBinaryTest, ServesFromAConfigFileAndRereadsTheTokensOnSighup) {
  TempDir dir("binary-config");
  ASSERT_TRUE(MakeSampleDatabase(dir.path() / "experiments.db").ok());
  WritePrivate(dir.path() / "tokens", "old-token-0123456789abcdef read\n");
  WriteAll(dir.path() / "server.toml",
           "db = \"experiments.db\"\nlisten = \"127.0.0.1:0\"\ntokens = \"tokens\"\nrequire-read-token = true\n"
           "threads = 2\n");
  auto server =
      StartServer(TS_SERVER_BIN, {"--config", (dir.path() / "server.toml").string()}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  EXPECT_TRUE(Reads(server->port, "old-token-0123456789abcdef").ok());
  EXPECT_EQ(Reads(server->port, "").code(), StatusCode::kPermissionDenied);
  // A connection open across the rotation, with the token about to be withdrawn.
  client::ConnectOptions old_options;
  old_options.token = "old-token-0123456789abcdef";
  auto open = client::Client::Connect("127.0.0.1", server->port, old_options);
  ASSERT_TRUE(open.ok()) << open.status().ToString();
  ASSERT_TRUE((*open)->ListExperiments().ok());

  // A refused file keeps the tokens in force; a good one replaces them for new connections.
  WriteAll(dir.path() / "tokens", "new-token-0123456789abcdef read\n");
  ASSERT_EQ(::chmod((dir.path() / "tokens").c_str(), 0644), 0);
  ASSERT_EQ(::kill(server->process->pid(), SIGHUP), 0);
  ASSERT_TRUE(WaitForLog(dir.path() / "stderr.txt", "the previous tokens stay in force"));
  EXPECT_TRUE(Reads(server->port, "old-token-0123456789abcdef").ok());
  ASSERT_EQ(::chmod((dir.path() / "tokens").c_str(), 0600), 0);
  ASSERT_EQ(::kill(server->process->pid(), SIGHUP), 0);
  ASSERT_TRUE(WaitForLog(dir.path() / "stderr.txt", "1 tokens; new connections use them"));
  EXPECT_EQ(Reads(server->port, "old-token-0123456789abcdef").code(), StatusCode::kPermissionDenied);
  EXPECT_TRUE(Reads(server->port, "new-token-0123456789abcdef").ok());
  // The connection opened with the withdrawn token was told and closed.
  ASSERT_TRUE(
      WaitForLog(dir.path() / "stderr.txt", "kind=token experiment=- duration_ms=0.0 outcome=permission_denied"));
  EXPECT_FALSE((*open)->ListExperiments().ok());

  const auto code = server->process->Terminate(10s);
  ASSERT_TRUE(code.ok()) << code.status().ToString();
  EXPECT_EQ(*code, 0);
  // Every line of the log is one event with its time and level.
  std::istringstream log(ReadAll(dir.path() / "stderr.txt"));
  for (std::string line; std::getline(log, line);) {
    EXPECT_EQ(line.rfind("ts=", 0), 0u) << line;
    EXPECT_NE(line.find(" level="), std::string::npos) << line;
  }
}

TEST(ServerBinaryTest, LogsTheBackupItTakesBeforeMigratingAnOlderDatabase) {
  TempDir dir("binary-upgrade");
  const auto db = dir.path() / "old.db";
  std::filesystem::copy_file(std::filesystem::path(TS_TEST_DATA_DIR) / "db/schema-1.db", db);
  auto server = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  EXPECT_TRUE(Reads(server->port, "").ok());
  ASSERT_EQ(*server->process->Terminate(10s), 0);
  EXPECT_TRUE(std::filesystem::exists(db.string() + ".schema-1.bak"));
  const std::string log = ReadAll(dir.path() / "stderr.txt");
  EXPECT_NE(log.find("level=info msg=\"database '" + db.string() + "' was backed up to '" + db.string() +
                     ".schema-1.bak' before its migration from schema 1 to "),
            std::string::npos)
      << log;
}

TEST(ServerBinaryTest, UnknownFlagPrintsUsageAndExitsTwo) {
  TempDir dir("binary-flags");
  auto server = StartBinary({"--db", "x.db", "--frobnicate"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  const auto code = (*server)->Wait(10s);
  ASSERT_TRUE(code.ok()) << code.status().ToString();
  EXPECT_EQ(*code, 2);
  const std::string err = ReadAll(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("unknown flag '--frobnicate'"), std::string::npos) << err;
  EXPECT_NE(err.find("usage: tunnelsight-server"), std::string::npos) << err;
}

TEST(ServerBinaryTest, BadDatabaseIsAOneLineErrorAndExitsOne) {
  TempDir dir("binary-baddb");
  const auto bad = dir.path() / "not-a-db.txt";
  WriteAll(bad, "this is not SQLite\n");
  auto server = StartBinary({"--db", bad.string(), "--listen", "127.0.0.1:0"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  const auto code = (*server)->Wait(10s);
  ASSERT_TRUE(code.ok()) << code.status().ToString();
  EXPECT_EQ(*code, 1);
  const std::string err = ReadAll(dir.path() / "stderr.txt");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(bad.string()), std::string::npos) << err;
}

}  // namespace
}  // namespace ts::testing

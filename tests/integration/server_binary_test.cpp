// The real tunnelsight-server binary: flags, the "listening on" line, serving the client library,
// and a clean exit on SIGTERM.
#include <gtest/gtest.h>

#include <algorithm>

#include "test_support.h"
#include "ts/client/client.h"
#include "ts/testing/child_process.h"

namespace ts::testing {
namespace {

using namespace std::chrono_literals;

// tunnelsight-server with `args`, stderr into `stderr_file`.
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

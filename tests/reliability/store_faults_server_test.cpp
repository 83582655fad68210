// Store faults against the real tunnelsight-server (issue 15, finding 6): a second server on a
// database another one serves is refused (while the CLI's local mode still reads it), and a 0-byte
// database file is refused unless --create-db is given.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "test_support.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(StoreFaultsServerTest, ASecondServerOnTheSameDatabaseIsRefusedAndTheCliStillReads) {
  TempDir dir("two-servers");
  const fs::path db = dir.path() / "served.db";
  ASSERT_TRUE(MakeSampleDatabase(db).ok());
  auto first = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "first.txt");
  ASSERT_TRUE(first.ok()) << first.status().ToString();

  auto second = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "second.txt");
  ASSERT_FALSE(second.ok()) << "a second server started on a database another one serves";
  const std::string said = ReadAll(dir.path() / "second.txt");
  EXPECT_TRUE(Contains(said, "'" + db.string() + "' is already served by another tunnelsight-server")) << said;
  EXPECT_TRUE(Contains(said, std::to_string(first->process->pid()))) << said;

  // The CLI's local mode reads beside the running server.
  auto cli = ChildProcess::Start({TS_CLI_BIN, "--db", db.string(), "list"});
  ASSERT_TRUE(cli.ok()) << cli.status().ToString();
  auto code = (*cli)->Wait(30s);
  ASSERT_TRUE(code.ok()) << code.status().ToString();
  EXPECT_EQ(*code, 0) << (*cli)->output();
  EXPECT_TRUE(Contains((*cli)->output(), "memorial-615b")) << (*cli)->output();

  // Once the first has stopped, another may serve the file; a killed one holds nothing either.
  ASSERT_TRUE(first->process->Terminate(10s).ok());
  auto third = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "third.txt");
  ASSERT_TRUE(third.ok()) << third.status().ToString();
  ::kill(third->process->pid(), SIGKILL);
  (void)third->process->Wait(10s);
  auto fourth = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "fourth.txt");
  EXPECT_TRUE(fourth.ok()) << fourth.status().ToString();
}

TEST(StoreFaultsServerTest, AZeroByteDatabaseIsRefusedUnlessCreateDbIsGiven) {
  TempDir dir("empty-db");
  const fs::path db = dir.path() / "empty.db";
  WriteAll(db, "");
  auto refused = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "refused.txt");
  ASSERT_FALSE(refused.ok()) << "the server adopted a 0-byte file as its database";
  const std::string said = ReadAll(dir.path() / "refused.txt");
  EXPECT_TRUE(Contains(said, "database '" + db.string() + "' is an empty file")) << said;
  EXPECT_TRUE(Contains(said, "--create-db")) << said;
  EXPECT_EQ(fs::file_size(db), 0u);

  auto made = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2", "--create-db"},
                          dir.path() / "made.txt");
  ASSERT_TRUE(made.ok()) << made.status().ToString();
  ASSERT_TRUE(made->process->Terminate(10s).ok());
  EXPECT_GT(fs::file_size(db), 0u);

  // --create-db also makes a missing file; without it a missing file is still refused.
  const fs::path missing = dir.path() / "missing.db";
  EXPECT_FALSE(StartServer(TS_SERVER_BIN, {"--db", missing.string()}, dir.path() / "missing.txt").ok());
  EXPECT_FALSE(fs::exists(missing));
  auto created = StartServer(TS_SERVER_BIN, {"--db", missing.string(), "--create-db"}, dir.path() / "created.txt");
  EXPECT_TRUE(created.ok()) << created.status().ToString();
  EXPECT_TRUE(fs::exists(missing));
}

}  // namespace
}  // namespace ts::testing

// The real tunnelsight-server binary: flags, the "listening on" line, serving the client library,
// and a clean exit on SIGTERM.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include "test_support.h"
#include "ts/client/client.h"

extern char** environ;

namespace ts::testing {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// A child process running tunnelsight-server with stdout on a pipe and stderr in a file.
class ServerProcess {
 public:
  ServerProcess(const std::vector<std::string>& args, const std::filesystem::path& stderr_file) {
    int out[2];
    if (pipe(out) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> argv_storage{TS_SERVER_BIN};
    argv_storage.insert(argv_storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_storage) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, TS_SERVER_BIN, &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    stdout_fd_ = out[0];
  }
  ~ServerProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (stdout_fd_ >= 0) close(stdout_fd_);
  }

  // The first line on stdout, waiting at most `timeout`.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    std::string line;
    while (Clock::now() < deadline) {
      pollfd p{stdout_fd_, POLLIN, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (poll(&p, 1, static_cast<int>(std::max<long>(1, left.count()))) <= 0) continue;
      char c;
      if (read(stdout_fd_, &c, 1) != 1) return std::nullopt;
      if (c == '\n') return line;
      line += c;
    }
    return std::nullopt;
  }

  // The exit status once the process ends within `timeout`; nullopt when it does not (or crashes).
  std::optional<int> Wait(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exited_ = true;
        if (WIFEXITED(status)) return WEXITSTATUS(status);
        return std::nullopt;
      }
      std::this_thread::sleep_for(10ms);
    }
    return std::nullopt;
  }

  bool Signal(int sig) { return kill(pid_, sig) == 0; }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  bool exited_ = false;
};

TEST(ServerBinaryTest, ServesTheClientAndExitsCleanlyOnSigterm) {
  TempDir dir("binary");
  const auto db = dir.path() / "experiments.db";
  ASSERT_TRUE(MakeSampleDatabase(db).ok());
  ServerProcess server({"--db", db.string(), "--listen", "127.0.0.1:0", "--threads", "2"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.started());
  const auto line = server.ReadLine(10s);
  ASSERT_TRUE(line.has_value()) << ReadAll(dir.path() / "stderr.txt");
  const std::string prefix = "listening on 127.0.0.1:";
  ASSERT_EQ(line->rfind(prefix, 0), 0u) << *line;
  const std::string digits = line->substr(prefix.size());
  ASSERT_FALSE(digits.empty());
  ASSERT_EQ(digits.find_first_not_of("0123456789"), std::string::npos) << *line;
  const auto port = static_cast<std::uint16_t>(std::stoi(digits));
  ASSERT_NE(port, 0);

  auto c = client::Client::Connect("127.0.0.1", port);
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

  ASSERT_TRUE(server.Signal(SIGTERM));
  EXPECT_EQ(server.Wait(10s), std::optional<int>(0));
  const std::string log = ReadAll(dir.path() / "stderr.txt");
  EXPECT_NE(log.find("kind=get_frame experiment=memorial-615b"), std::string::npos) << log;
  EXPECT_NE(log.find("outcome=ok"), std::string::npos) << log;
}

TEST(ServerBinaryTest, UnknownFlagPrintsUsageAndExitsTwo) {
  TempDir dir("binary-flags");
  ServerProcess server({"--db", "x.db", "--frobnicate"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.started());
  EXPECT_EQ(server.Wait(10s), std::optional<int>(2));
  const std::string err = ReadAll(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("unknown flag '--frobnicate'"), std::string::npos) << err;
  EXPECT_NE(err.find("usage: tunnelsight-server"), std::string::npos) << err;
}

TEST(ServerBinaryTest, BadDatabaseIsAOneLineErrorAndExitsOne) {
  TempDir dir("binary-baddb");
  const auto bad = dir.path() / "not-a-db.txt";
  WriteAll(bad, "this is not SQLite\n");
  ServerProcess server({"--db", bad.string(), "--listen", "127.0.0.1:0"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.started());
  EXPECT_EQ(server.Wait(10s), std::optional<int>(1));
  const std::string err = ReadAll(dir.path() / "stderr.txt");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(bad.string()), std::string::npos) << err;
}

}  // namespace
}  // namespace ts::testing

#include "server_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

extern char** environ;

namespace ts::bench {
namespace {

using Clock = std::chrono::steady_clock;

std::string FileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The first line of `fd` within `timeout`; what was read so far (no newline) when none came.
std::string FirstLine(int fd, std::chrono::milliseconds timeout, bool& complete) {
  const auto deadline = Clock::now() + timeout;
  std::string text;
  complete = false;
  char c = 0;
  while (Clock::now() < deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(std::max<long long>(1, left.count()))) <= 0) continue;
    // One byte at a time: nothing after the first line is taken from the pipe here.
    const ssize_t n = read(fd, &c, 1);
    if (n <= 0) break;
    if (c == '\n') {
      complete = true;
      break;
    }
    text.push_back(c);
  }
  return text;
}

}  // namespace

Result<std::unique_ptr<ServerProcess>> ServerProcess::Start(const std::filesystem::path& binary,
                                                            const std::vector<std::string>& args,
                                                            const std::vector<std::string>& env,
                                                            const std::filesystem::path& stderr_file,
                                                            std::chrono::milliseconds timeout) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return Status::IoError(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> argv{binary.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> pointers;
  for (auto& a : argv) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('=') + 1);
    const bool replaced =
        std::any_of(env.begin(), env.end(), [&](const std::string& extra) { return extra.starts_with(name); });
    if (!replaced) environment.push_back(entry);
  }
  environment.insert(environment.end(), env.begin(), env.end());
  std::vector<char*> env_pointers;
  for (auto& e : environment) env_pointers.push_back(e.data());
  env_pointers.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, pointers[0], &actions, nullptr, pointers.data(), env_pointers.data());
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    return Status::IoError("cannot start " + binary.string() + ": " + std::strerror(rc));
  }
  std::unique_ptr<ServerProcess> server(new ServerProcess(pid, fds[0]));
  bool complete = false;
  const std::string line = FirstLine(fds[0], timeout, complete);
  const std::string prefix = "listening on 127.0.0.1:";
  unsigned port = 0;
  if (complete && line.starts_with(prefix)) {
    const char* begin = line.data() + prefix.size();
    const char* end = line.data() + line.size();
    const auto [stop, ec] = std::from_chars(begin, end, port);
    if (ec != std::errc() || stop != end || port == 0 || port > 65535) port = 0;
  }
  if (port == 0) {
    (void)server->Stop(std::chrono::seconds(2));
    return Status::Unavailable("the server's first line is not '" + prefix + "PORT' but '" + line +
                               "'; stderr: " + FileText(stderr_file));
  }
  server->port_ = static_cast<std::uint16_t>(port);
  server->drain_ = std::thread([fd = fds[0]] {
    char buffer[4096];
    while (read(fd, buffer, sizeof buffer) > 0) {
    }
  });
  return server;
}

ServerProcess::~ServerProcess() {
  if (!exited_) (void)Stop(std::chrono::seconds(5));
  if (drain_.joinable()) drain_.join();
  if (out_fd_ >= 0) close(out_fd_);
}

Result<ProcessMemory> ServerProcess::Memory() const {
  std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
  if (!in) return Status::IoError("cannot read /proc/" + std::to_string(pid_) + "/status");
  ProcessMemory memory;
  bool rss = false, hwm = false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    std::uint64_t kib = 0;
    fields >> name >> kib;
    if (name == "VmRSS:") {
      memory.rss_kib = kib;
      rss = true;
    } else if (name == "VmHWM:") {
      memory.hwm_kib = kib;
      hwm = true;
    }
  }
  if (!rss || !hwm) return Status::IoError("/proc/" + std::to_string(pid_) + "/status has no VmRSS or VmHWM");
  return memory;
}

Result<int> ServerProcess::Stop(std::chrono::milliseconds grace) {
  if (exited_) return exit_code_;
  kill(pid_, SIGTERM);
  const auto deadline = Clock::now() + grace;
  int status = 0;
  while (waitpid(pid_, &status, WNOHANG) != pid_) {
    if (Clock::now() >= deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      exited_ = true;
      exit_code_ = 128 + SIGKILL;
      return Status::Unavailable("the server did not stop within " + std::to_string(grace.count()) + " ms");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  exited_ = true;
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return exit_code_;
}

}  // namespace ts::bench

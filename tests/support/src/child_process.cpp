#include "ts/testing/child_process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

#include "ts/testing/temp_dir.h"

extern char** environ;

namespace ts::testing {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::vector<char*> Pointers(const std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (const auto& s : strings) out.push_back(const_cast<char*>(s.c_str()));
  out.push_back(nullptr);
  return out;
}

milliseconds Left(Clock::time_point deadline) {
  return std::max(milliseconds(0), std::chrono::duration_cast<milliseconds>(deadline - Clock::now()));
}

// The whole file, "" when it cannot be read: only ever part of a failure message.
std::string FileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::vector<std::string> ChildProcess::Environment(const std::vector<std::string>& drop) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    if (std::find(drop.begin(), drop.end(), name) == drop.end()) env.push_back(std::move(entry));
  }
  return env;
}

Result<std::unique_ptr<ChildProcess>> ChildProcess::Start(const std::vector<std::string>& argv,
                                                          const SpawnOptions& options) {
  if (argv.empty()) return Status::InvalidArgument("no program to start");
  // Close-on-exec, so that no other child (a later spawn, std::system) inherits this pipe.
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return Status::IoError(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  if (options.stderr_file.empty()) {
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, options.stderr_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args = Pointers(argv);
  std::vector<char*> envp;
  if (options.env) envp = Pointers(*options.env);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), options.env ? envp.data() : environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    return Status::IoError("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  return std::unique_ptr<ChildProcess>(new ChildProcess(pid, fds[0]));
}

ChildProcess::~ChildProcess() {
  if (!exited_) (void)Terminate(std::chrono::seconds(5));
  if (out_fd_ >= 0) close(out_fd_);
}

bool ChildProcess::Read(milliseconds timeout) {
  if (out_fd_ < 0) return false;
  pollfd p{out_fd_, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return true;
  char buffer[4096];
  const ssize_t n = read(out_fd_, buffer, sizeof buffer);
  if (n <= 0) {
    close(out_fd_);
    out_fd_ = -1;
    return false;
  }
  output_.append(buffer, static_cast<std::size_t>(n));
  return true;
}

Result<std::string> ChildProcess::ReadLine(milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    const std::size_t end = output_.find('\n', consumed_);
    if (end != std::string::npos) {
      std::string line = output_.substr(consumed_, end - consumed_);
      consumed_ = end + 1;
      return line;
    }
    if (Clock::now() >= deadline) return Status::Unavailable("no whole line within the timeout; output: " + output_);
    if (!Read(std::min(Left(deadline), milliseconds(50)))) {
      return Status::Unavailable("output ended without a whole line: " + output_);
    }
  }
}

Result<std::string> ChildProcess::WaitForLine(std::string_view prefix, milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    auto line = ReadLine(Left(deadline));
    if (!line.ok()) {
      return Status::Unavailable("no line starting '" + std::string(prefix) + "': " + line.status().message());
    }
    if (line->starts_with(prefix)) return line->substr(prefix.size());
  }
}

Result<int> ChildProcess::Wait(milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!exited_) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (Clock::now() >= deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      exited_ = true;
      return Status::Unavailable("did not exit within the timeout; output: " + output_);
    }
    // Keep draining, so that a chatty child never blocks on a full pipe.
    if (!Read(milliseconds(20))) std::this_thread::sleep_for(milliseconds(20));
  }
  // What the child wrote just before exiting; bounded, in case it handed the pipe to someone else.
  const auto drain_deadline = Clock::now() + std::chrono::seconds(2);
  while (out_fd_ >= 0 && Clock::now() < drain_deadline) Read(milliseconds(50));
  return exit_code_;
}

Result<int> ChildProcess::Terminate(milliseconds timeout) {
  if (!exited_) kill(pid_, SIGTERM);
  return Wait(timeout);
}

Result<ServerChild> StartServer(const std::filesystem::path& server_binary, std::vector<std::string> args,
                                const std::filesystem::path& stderr_file, milliseconds timeout) {
  args.insert(args.begin(), server_binary.string());
  args.insert(args.end(), {"--listen", "127.0.0.1:0"});
  auto process = ChildProcess::Start(args, {.env = std::nullopt, .stderr_file = stderr_file});
  if (!process.ok()) return process.status();
  ServerChild server{std::move(*process), 0};
  auto line = server.process->ReadLine(timeout);
  if (!line.ok()) return Status::Unavailable(line.status().message() + "; stderr: " + FileText(stderr_file));
  const std::string prefix = "listening on 127.0.0.1:";
  const std::string digits = line->starts_with(prefix) ? line->substr(prefix.size()) : std::string();
  const bool numeric = !digits.empty() && digits.size() <= 5 && digits.find_first_not_of("0123456789") == std::string::npos;
  const int port = numeric ? std::stoi(digits) : 0;
  if (port <= 0 || port > 65535) {
    return Status::Unavailable("first line is not '" + prefix + "PORT': '" + *line + "'; stderr: " + FileText(stderr_file));
  }
  server.port = static_cast<std::uint16_t>(port);
  return server;
}

std::uint16_t UnusedPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return 0;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  std::uint16_t port = 0;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    port = ntohs(addr.sin_port);
  }
  ::close(fd);
  return port;
}

ProgramRun RunToEnd(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file,
                    std::chrono::milliseconds timeout) {
  ProgramRun run;
  auto child = ChildProcess::Start(argv, {.env = std::nullopt, .stderr_file = stderr_file});
  if (!child.ok()) {
    run.err = child.status().ToString();
    return run;
  }
  auto code = (*child)->Wait(timeout);
  run.exit_code = code.ok() ? *code : -1;
  run.out = (*child)->output();
  run.err = ReadAll(stderr_file);
  return run;
}

}  // namespace ts::testing

#include "child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

extern char** environ;

namespace ts::testing {
namespace {

std::vector<char*> Pointers(const std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (const auto& s : strings) out.push_back(const_cast<char*>(s.c_str()));
  out.push_back(nullptr);
  return out;
}

}  // namespace

std::vector<std::string> ChildProcess::Environment(const std::vector<std::string>& drop) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    bool dropped = false;
    for (const auto& d : drop) dropped = dropped || d == name;
    if (!dropped) env.push_back(std::move(entry));
  }
  return env;
}

Result<std::unique_ptr<ChildProcess>> ChildProcess::Start(const std::vector<std::string>& argv,
                                                          const std::vector<std::string>& env) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return Status::IoError(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args = Pointers(argv);
  std::vector<char*> envp = Pointers(env);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    return Status::IoError("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  return std::unique_ptr<ChildProcess>(new ChildProcess(pid, fds[0]));
}

ChildProcess::~ChildProcess() {
  if (!exited_) (void)Stop(std::chrono::seconds(5));
  if (out_fd_ >= 0) close(out_fd_);
}

bool ChildProcess::Read(std::chrono::milliseconds timeout) {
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

Result<std::string> ChildProcess::WaitForLine(std::string_view prefix, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    for (std::size_t end; (end = output_.find('\n', scanned_)) != std::string::npos; scanned_ = end + 1) {
      std::string_view line(output_.data() + scanned_, end - scanned_);
      if (line.starts_with(prefix)) {
        scanned_ = end + 1;
        return std::string(line.substr(prefix.size()));
      }
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      return Status::Unavailable("no line starting '" + std::string(prefix) + "' in: " + output_);
    }
    if (!Read(std::chrono::milliseconds(50))) {
      return Status::Unavailable("output ended without '" + std::string(prefix) + "': " + output_);
    }
  }
}

Result<int> ChildProcess::Wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!exited_) {
    int status = 0;
    const pid_t done = waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      exited_ = true;
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      exited_ = true;
      return Status::Unavailable("timed out; output: " + output_);
    }
    // Keep draining, so that a chatty child never blocks on a full pipe.
    if (!Read(std::chrono::milliseconds(20))) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // What the child wrote just before exiting; bounded, in case it handed the pipe to someone else.
  const auto drain_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (out_fd_ >= 0 && std::chrono::steady_clock::now() < drain_deadline) Read(std::chrono::milliseconds(50));
  return exit_code_;
}

Result<int> ChildProcess::Stop(std::chrono::milliseconds timeout) {
  if (!exited_) kill(pid_, SIGTERM);
  return Wait(timeout);
}

}  // namespace ts::testing

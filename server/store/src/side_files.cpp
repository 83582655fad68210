#include "side_files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace ts::store {
namespace {

namespace fs = std::filesystem;

// The process id written in the lock file by its holder, or "" when it cannot be read.
std::string HolderOf(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string pid(buf, static_cast<std::size_t>(n));
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

fs::path WithSuffix(const fs::path& file, const char* suffix) {
  fs::path out = file;
  out += suffix;
  return out;
}

Result<ExclusiveLock> ExclusiveLock::Take(const fs::path& db_file) {
  const fs::path lock_file = WithSuffix(db_file, ".lock");
  const int fd = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) {
    return Status::IoError("cannot make the lock file '" + lock_file.string() + "' of database '" + db_file.string() +
                           "': " + std::strerror(errno));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = HolderOf(fd);
    ::close(fd);
    if (error == EWOULDBLOCK) {
      return Status::Unavailable("database '" + db_file.string() + "' is already served by another tunnelsight-server" +
                                 (holder.empty() ? std::string() : " (process " + holder + ")") + ", which holds '" +
                                 lock_file.string() + "': stop it, or give this one another database");
    }
    return Status::IoError("cannot lock '" + lock_file.string() + "': " + std::strerror(error));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock is held all the same; only the message a second server prints loses the pid.
  }
  return ExclusiveLock(fd);
}

ExclusiveLock& ExclusiveLock::operator=(ExclusiveLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

ExclusiveLock::~ExclusiveLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor drops the flock
}

fs::path ReservePath(const fs::path& db_file) { return WithSuffix(db_file, ".reserve"); }

bool EnsureReserve(const fs::path& db_file, std::uint64_t bytes) {
  if (bytes == 0) return true;
  const fs::path reserve = ReservePath(db_file);
  const int fd = ::open(reserve.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) return false;
  struct stat st {};
  // st_blocks counts what is allocated: a sparse or short reserve is made whole.
  const bool whole = ::fstat(fd, &st) == 0 && static_cast<std::uint64_t>(st.st_size) >= bytes &&
                     static_cast<std::uint64_t>(st.st_blocks) * 512 >= bytes;
  const bool ok = whole || ::posix_fallocate(fd, 0, static_cast<off_t>(bytes)) == 0;
  ::close(fd);
  if (!ok) {
    std::error_code ignored;
    fs::remove(reserve, ignored);
  }
  return ok;
}

bool ReleaseReserve(const fs::path& db_file) {
  std::error_code ec;
  return fs::remove(ReservePath(db_file), ec) && !ec;
}

}  // namespace ts::store

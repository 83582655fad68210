#include "ts/service/upload_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <system_error>

namespace ts::service {
namespace {

namespace fs = std::filesystem;

std::string RandomId() {
  // random_device reads the kernel's entropy (getrandom) on Linux: ids are not guessable, so an
  // upload cannot be continued by someone who merely counts.
  std::random_device device;
  static const char kHex[] = "0123456789abcdef";
  std::string id;
  for (int i = 0; i < 4; ++i) {
    std::uint32_t word = device();
    for (int j = 0; j < 8; ++j, word >>= 4) id += kHex[word & 0xfu];
  }
  return id;
}

constexpr std::string_view kDirPrefix = "tunnelsight-uploads-";
constexpr const char* kOwnerFile = ".owner";
constexpr auto kUnmarkedStaleAfter = std::chrono::hours(1);

fs::path TempBase(const fs::path& parent, std::error_code& ec) {
  return parent.empty() ? fs::temp_directory_path(ec) : parent;
}

// Whether upload directory `dir` belongs to no live store: its ".owner" can be locked (its store
// died, and the kernel dropped the lock), or it has none and has not changed for an hour.
bool IsStale(const fs::path& dir, const struct stat& st) {
  const fs::path owner = dir / kOwnerFile;
  const int fd = ::open(owner.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) {
    if (errno != ENOENT) return false;
    const auto age = std::chrono::system_clock::now() - std::chrono::system_clock::from_time_t(st.st_mtime);
    return age > kUnmarkedStaleAfter;
  }
  const bool unlocked = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // drops the lock again, if taken
  return unlocked;
}

std::string MiB(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// Whether one of `a` and `b` is a folder of the other ("x" and "x/y"): they cannot both be files.
bool Nested(std::string_view a, std::string_view b) {
  if (a.size() == b.size()) return false;
  const std::string_view shorter = a.size() < b.size() ? a : b;
  const std::string_view longer = a.size() < b.size() ? b : a;
  return longer.starts_with(shorter) && longer[shorter.size()] == '/';
}

// Appends `data` to `file` (created when absent). On failure the file is cut back to `size_before`,
// so that what the store counts is what is on disk.
Status AppendToFile(const fs::path& file, std::uint64_t size_before, std::string_view data) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) return Status::IoError(std::string("storing the upload failed: ") + std::strerror(errno));
  std::size_t done = 0;
  int error = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (error != 0) {
    (void)::ftruncate(fd, static_cast<off_t>(size_before));
    ::close(fd);
    return Status::IoError(std::string("storing the upload failed: ") + std::strerror(error));
  }
  if (::close(fd) != 0) return Status::IoError(std::string("storing the upload failed: ") + std::strerror(errno));
  return Status::Ok();
}

}  // namespace

struct UploadStore::Upload {
  // Set once at Begin.
  std::string owner;
  std::uint64_t total_bytes = 0;
  fs::path dir;
  Time last_used;  // guarded by the store's mu_

  ts::Mutex mu;  // serialises the chunks of this upload
  bool closed GUARDED_BY(mu) = false;                                 // taken or dropped
  std::uint64_t received GUARDED_BY(mu) = 0;
  std::map<std::string, std::uint64_t, std::less<>> files GUARDED_BY(mu);  // path -> bytes held
};

FinishedUpload::~FinishedUpload() {
  if (dir_.empty()) return;
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

UploadStore::UploadStore(fs::path root, int owner_fd, UploadLimits limits, Clock now)
    : root_(std::move(root)), owner_fd_(owner_fd), limits_(limits), now_(std::move(now)) {}

std::size_t UploadStore::RemoveStale(const fs::path& parent) {
  std::error_code ec;
  const fs::path base = TempBase(parent, ec);
  if (ec) return 0;
  std::size_t removed = 0;
  for (fs::directory_iterator it(base, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path dir = it->path();
    if (!dir.filename().string().starts_with(kDirPrefix)) continue;
    struct stat st {};
    // lstat: a link is never followed; only this user's own directories are candidates.
    if (::lstat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid()) continue;
    if (!IsStale(dir, st)) continue;
    std::error_code ignored;
    if (fs::remove_all(dir, ignored) > 0) ++removed;
  }
  return removed;
}

Result<std::unique_ptr<UploadStore>> UploadStore::Create(const fs::path& parent, UploadLimits limits, Clock now) {
  std::error_code ec;
  const fs::path base = TempBase(parent, ec);
  if (ec) return Status::IoError("no temporary directory for uploads: " + ec.message());
  (void)RemoveStale(base);
  std::string pattern = (base / (std::string(kDirPrefix) + "XXXXXX")).string();
  // mkdtemp makes the directory 0700 and never reuses an existing one.
  if (::mkdtemp(pattern.data()) == nullptr) {
    return Status::IoError("cannot make a directory for uploads in '" + base.string() + "': " + std::strerror(errno));
  }
  const fs::path root(pattern);
  const fs::path owner = root / kOwnerFile;
  const int fd = ::open(owner.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const std::string error = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    std::error_code ignored;
    fs::remove_all(root, ignored);
    return Status::IoError("cannot mark the directory for uploads in '" + base.string() + "': " + error);
  }
  if (!now) now = [] { return std::chrono::steady_clock::now(); };
  return std::unique_ptr<UploadStore>(new UploadStore(root, fd, limits, std::move(now)));
}

UploadStore::~UploadStore() {
  std::error_code ignored;
  fs::remove_all(root_, ignored);
  ::close(owner_fd_);
}

Status UploadStore::Unknown(std::string_view id) const {
  std::string shown(id.substr(0, 64));
  for (char& c : shown) c = (c >= 0x20 && c < 0x7f) ? c : '?';
  return Status::NotFound("no upload '" + shown +
                              "' (never begun with this token, imported already, or dropped after " +
                              std::to_string(limits_.idle_timeout.count()) + " minutes idle)",
                          "upload_id");
}

void UploadStore::Close(Upload& upload) {
  ts::MutexLock lock(upload.mu);
  upload.closed = true;
  std::error_code ignored;
  fs::remove_all(upload.dir, ignored);
}

std::vector<std::shared_ptr<UploadStore::Upload>> UploadStore::TakeIdleLocked(Time now) {
  std::vector<std::shared_ptr<Upload>> idle;
  for (auto it = uploads_.begin(); it != uploads_.end();) {
    if (now - it->second->last_used >= limits_.idle_timeout) {
      idle.push_back(std::move(it->second));
      it = uploads_.erase(it);
    } else {
      ++it;
    }
  }
  return idle;
}

std::shared_ptr<UploadStore::Upload> UploadStore::Find(std::string_view owner, std::string_view id) {
  std::shared_ptr<Upload> found;
  std::vector<std::shared_ptr<Upload>> idle;
  {
    ts::MutexLock lock(mu_);
    const Time now = now_();
    idle = TakeIdleLocked(now);
    if (auto it = uploads_.find(id); it != uploads_.end() && it->second->owner == owner) {
      found = it->second;
      found->last_used = now;
    }
  }
  for (auto& u : idle) Close(*u);
  return found;
}

std::size_t UploadStore::size() {
  std::vector<std::shared_ptr<Upload>> idle;
  std::size_t n = 0;
  {
    ts::MutexLock lock(mu_);
    idle = TakeIdleLocked(now_());
    n = uploads_.size();
  }
  for (auto& u : idle) Close(*u);
  return n;
}

Result<std::string> UploadStore::Begin(std::string_view owner, std::uint64_t total_bytes) {
  if (total_bytes == 0) {
    return Status::InvalidArgument("total_bytes is 0: a bundle has at least experiment.toml", "total_bytes");
  }
  if (total_bytes > limits_.max_upload_bytes) {
    return Status::ResourceExhausted("a bundle of " + std::to_string(total_bytes) +
                                         " bytes is larger than the server accepts (" + MiB(limits_.max_upload_bytes) +
                                         ")",
                                     "total_bytes");
  }
  auto upload = std::make_shared<Upload>();
  upload->owner = std::string(owner);
  upload->total_bytes = total_bytes;
  std::vector<std::shared_ptr<Upload>> idle;
  std::string id;
  Result<std::string> result = std::string();
  {
    ts::MutexLock lock(mu_);
    const Time now = now_();
    idle = TakeIdleLocked(now);
    std::size_t mine = 0;
    for (const auto& [_, u] : uploads_) mine += u->owner == owner ? 1 : 0;
    if (mine >= limits_.max_uploads_per_token) {
      result = Status::ResourceExhausted("this token has " + std::to_string(mine) +
                                             " uploads in progress, the most it may have; import them or "
                                             "wait until they are dropped (" +
                                             std::to_string(limits_.idle_timeout.count()) + " minutes idle)",
                                         "total_bytes");
    } else if (uploads_.size() >= limits_.max_uploads) {
      result = Status::ResourceExhausted("the server has " + std::to_string(uploads_.size()) +
                                             " uploads in progress, the most it takes; try again later",
                                         "total_bytes");
    } else {
      do {
        id = RandomId();
      } while (uploads_.count(id) != 0);
      upload->dir = root_ / id;
      upload->last_used = now;
      uploads_.emplace(id, upload);
      result = id;
    }
  }
  for (auto& u : idle) Close(*u);
  if (!result.ok()) return result;
  std::error_code ec;
  fs::create_directory(upload->dir, ec);
  if (ec) {
    ts::MutexLock lock(mu_);
    uploads_.erase(id);
    return Status::IoError("the server cannot store the upload: " + ec.message());
  }
  return result;
}

Result<std::uint64_t> UploadStore::Append(std::string_view owner, std::string_view upload_id, std::string_view path,
                                          std::uint64_t offset, std::string_view data) {
  if (data.size() > limits_.max_chunk_bytes) {
    return Status::ResourceExhausted("a chunk of " + std::to_string(data.size()) +
                                         " bytes is larger than the server accepts (" + MiB(limits_.max_chunk_bytes) +
                                         ")",
                                     "data");
  }
  if (Status p = CheckUploadPath(path); !p.ok()) return p.WithField("path");
  auto upload = Find(owner, upload_id);
  if (!upload) return Unknown(upload_id);

  ts::MutexLock lock(upload->mu);
  if (upload->closed) return Unknown(upload_id);
  auto file = upload->files.find(path);
  const std::uint64_t held = file == upload->files.end() ? 0 : file->second;
  if (offset != held) {
    return Status::InvalidArgument("offset " + std::to_string(offset) + " of '" + std::string(path) +
                                       "' does not follow the " + std::to_string(held) +
                                       " bytes the server holds of it",
                                   "offset");
  }
  if (data.size() > upload->total_bytes - upload->received) {
    return Status::ResourceExhausted("this chunk would take the upload past the " +
                                         std::to_string(upload->total_bytes) + " bytes announced in total_bytes",
                                     "data");
  }
  if (file == upload->files.end()) {
    if (upload->files.size() >= limits_.max_files) {
      return Status::ResourceExhausted("an upload holds at most " + std::to_string(limits_.max_files) + " files",
                                       "path");
    }
    for (const auto& [other, _] : upload->files) {
      if (Nested(other, path)) {
        return Status::InvalidArgument("path '" + std::string(path) + "' and '" + other + "' cannot both be files",
                                       "path");
      }
    }
    const fs::path parent = (upload->dir / std::string(path)).parent_path();
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) return Status::IoError("the server cannot store the upload: " + ec.message());
  }
  if (Status s = AppendToFile(upload->dir / std::string(path), held, data); !s.ok()) return s;
  if (file == upload->files.end()) {
    upload->files.emplace(std::string(path), data.size());
  } else {
    file->second += data.size();
  }
  upload->received += data.size();
  return upload->received;
}

Result<FinishedUpload> UploadStore::Take(std::string_view owner, std::string_view upload_id) {
  auto upload = Find(owner, upload_id);
  if (!upload) return Unknown(upload_id);
  ts::MutexLock lock(upload->mu);
  if (upload->closed) return Unknown(upload_id);
  if (upload->received != upload->total_bytes) {
    return Status::InvalidArgument("the upload is incomplete: " + std::to_string(upload->received) + " of " +
                                       std::to_string(upload->total_bytes) + " bytes received",
                                   "upload_id");
  }
  upload->closed = true;
  {
    ts::MutexLock map_lock(mu_);
    if (auto it = uploads_.find(upload_id); it != uploads_.end() && it->second == upload) uploads_.erase(it);
  }
  return FinishedUpload(upload->dir);
}

}  // namespace ts::service

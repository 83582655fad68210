// Files the store keeps beside its database: "<db>.lock", the lock an exclusive opener (the
// server) holds, and "<db>.reserve", disk space held back for a Delete on a full disk
// (docs/store.md, "Processes" and "A full disk"). Internal to ts_store.
//
// Ownership: an ExclusiveLock holds its descriptor, and so the lock, until destroyed; the kernel
// drops the lock when the process dies, so a killed server never blocks the next one.
// Thread-safety: none of their own; the store calls them under its mutex or while opening.
#pragma once

#include <cstdint>
#include <filesystem>
#include <utility>

#include "ts/status.h"

namespace ts::store {

class ExclusiveLock {
 public:
  ExclusiveLock() = default;
  // Takes flock(LOCK_EX) on "<db_file>.lock" without waiting and writes this process's id into it.
  // kUnavailable naming the database (and the holder's process id) when another holder has it;
  // kIoError naming the lock file when it cannot be made.
  static Result<ExclusiveLock> Take(const std::filesystem::path& db_file);

  ExclusiveLock(ExclusiveLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  ExclusiveLock& operator=(ExclusiveLock&& other) noexcept;
  ExclusiveLock(const ExclusiveLock&) = delete;
  ExclusiveLock& operator=(const ExclusiveLock&) = delete;
  ~ExclusiveLock();

 private:
  explicit ExclusiveLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// `file` with `suffix` appended to its name ("x.db" + ".lock": "x.db.lock").
std::filesystem::path WithSuffix(const std::filesystem::path& file, const char* suffix);
// "<db_file>.reserve".
std::filesystem::path ReservePath(const std::filesystem::path& db_file);
// Makes the reserve `bytes` long (allocated, not sparse) unless it already is. Best effort: false
// when the space is not there (the disk is full); a partly made reserve is removed again.
bool EnsureReserve(const std::filesystem::path& db_file, std::uint64_t bytes);
// Removes the reserve, handing its space back to the file system; false when there was none.
bool ReleaseReserve(const std::filesystem::path& db_file);

}  // namespace ts::store

// The upload store: bundles on their way in, one file at a time in chunks, kept on disk in a private
// directory (mode 0700) until imported (proto/README.md, "Writes"). An upload belongs to one owner
// (the token id of the connection that began it); any connection of that owner may continue it,
// every other owner is told it does not exist. Limits (upload_limits.h): size announced up front
// and never exceeded, chunk size, file count, uploads per owner and in all, and an idle time after
// which an upload is dropped (checked on every call, so a dropped upload's files go at the next
// call, or with the store). A server killed mid-upload cannot remove its directory: each directory
// is named "tunnelsight-uploads-XXXXXX" and holds ".owner", a file its store keeps locked (flock)
// while it lives; RemoveStale, run when a server starts and before a store is made, removes the
// directories whose lock nobody holds (docs/store.md, "Upload folders").
//
// Thread-safety: every method may be called from any thread; chunks of different uploads are
// written in parallel, chunks of one upload one after another.
// Failure: every refusal is a Status naming the request field (upload_id, path, offset,
// data, total_bytes) and leaves the upload as it was.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ts/mutex.h"
#include "ts/status.h"
#include "ts/service/upload_limits.h"
#include "ts/status.h"

namespace ts::service {

// A complete upload taken out of the store: its directory, removed with everything in it when
// this object dies. Move-only.
class FinishedUpload {
 public:
  explicit FinishedUpload(std::filesystem::path dir) : dir_(std::move(dir)) {}
  ~FinishedUpload();
  FinishedUpload(FinishedUpload&& other) noexcept : dir_(std::move(other.dir_)) { other.dir_.clear(); }
  FinishedUpload& operator=(FinishedUpload&&) = delete;
  FinishedUpload(const FinishedUpload&) = delete;
  FinishedUpload& operator=(const FinishedUpload&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

class UploadStore {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  // Makes a fresh private directory under `parent` (std::filesystem::temp_directory_path() when
  // empty). `now` is the clock idle times are measured on (steady_clock::now when empty).
  // kIoError naming the parent when the directory cannot be made.
  static Result<std::unique_ptr<UploadStore>> Create(const std::filesystem::path& parent, UploadLimits limits,
                                                     Clock now = {});
  // Removes the upload directories under `parent` (temp_directory_path() when empty) left by dead
  // stores: this user's "tunnelsight-uploads-*" directories whose ".owner" no live store locks, and
  // those without ".owner" (made by an older tunnelsight, or killed while being made) untouched
  // for an hour. A live store's directory is never touched. Returns how many went; best effort.
  static std::size_t RemoveStale(const std::filesystem::path& parent);
  // Removes the directory and every upload still in it.
  ~UploadStore();
  UploadStore(const UploadStore&) = delete;
  UploadStore& operator=(const UploadStore&) = delete;

  // A new, empty upload of `total_bytes` for `owner`; its id (32 random hex digits). Refused:
  // total_bytes 0 or over the limit (total_bytes), `owner` or everyone at their upload limit.
  Result<std::string> Begin(std::string_view owner, std::uint64_t total_bytes);

  // Writes `data` at `offset` of file `path` of upload `upload_id`; the bytes of the whole upload
  // held afterwards. Refused: an unknown id or another owner's (upload_id), a bad path or one too
  // many files (path), an offset other than the file's size so far (offset), a chunk over the limit
  // or one that would take the upload past its announced size (data); a failed write (kIoError).
  Result<std::uint64_t> Append(std::string_view owner, std::string_view upload_id, std::string_view path,
                               std::uint64_t offset, std::string_view data);

  // Removes the complete upload `upload_id` from the store and hands its files to the caller.
  // Refused: unknown id or another owner's (upload_id); fewer bytes held than announced (upload_id;
  // the upload stays, to be finished).
  Result<FinishedUpload> Take(std::string_view owner, std::string_view upload_id);

  // Uploads in progress (begun and neither taken nor dropped), after dropping idle ones.
  std::size_t size();
  // The private directory the uploads live in.
  const std::filesystem::path& root() const { return root_; }
  const UploadLimits& limits() const { return limits_; }

 private:
  struct Upload;
  using Time = std::chrono::steady_clock::time_point;

  UploadStore(std::filesystem::path root, int owner_fd, UploadLimits limits, Clock now);
  // The upload `id` of `owner`, marked used now; also drops idle uploads. nullptr when unknown.
  std::shared_ptr<Upload> Find(std::string_view owner, std::string_view id);
  // Removes idle uploads from the map; the caller closes them after unlocking.
  std::vector<std::shared_ptr<Upload>> TakeIdleLocked(Time now) REQUIRES(mu_);
  static void Close(Upload& upload);
  Status Unknown(std::string_view id) const;

  const std::filesystem::path root_;
  const int owner_fd_;  // root_/.owner, flock'ed while the store lives
  const UploadLimits limits_;
  const Clock now_;
  ts::Mutex mu_;
  std::map<std::string, std::shared_ptr<Upload>, std::less<>> uploads_ GUARDED_BY(mu_);
};

}  // namespace ts::service

// The frame cache shared by every connection: one field's values for (experiment copy, method,
// field, grid, keyframe time) are computed once, even when many connections ask at the same moment
// (later askers wait for the computation in flight rather than starting their own), and encoded
// once per encoding; what connections then send is the shared encoded record.
//
// - Computation runs on the worker threads given as `post`, never on the caller's thread: Get only
//   books the request and returns. A request for several fields computes the missing ones in one
//   core::FieldModel::OnGridInto call (they share the temperature interpolation).
// - What a Get waits for is computed before what a Prefetch guessed at (and a Get for a frame a
//   Prefetch booked moves that computation up): under more demand than the workers can compute,
//   the frames players need now come out in time, rather than behind guesses that go stale.
// - Bounded by bytes (values plus encodings), least recently used first out. An entry in use stays
//   valid for its holders after eviction. An entry keeps its field model (and so its experiment)
//   alive, so a key's model address is never reused while the key exists.
// - An instant at which the model cannot compute (no live temperature sensor) gives all-NaN
//   values: the field is unknown there.
// - computed() counts field frames computed (the misses): ServerStatusReply.frames_computed.
// - lookups() counts field frames asked for: by each Get and Prefetch, and by each TryGet that found
//   them (one that did not is followed by a Get). Every computation is one of these lookups, so
//   hits = lookups - computed: ServerStatusReply.frame_cache_lookups.
//
// Thread-safety: every method may be called from any thread. `post` must run each task once, on
// some thread, and may be called with the cache's internal lock released only.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ts/core/field_model.h"
#include "ts/core/grid.h"
#include "ts/mutex.h"
#include "ts/service/field_model_cache.h"
#include "ts/stream/scene_spec.h"

namespace ts::stream {

class FrameCache {
 public:
  using Post = std::function<void(std::function<void()>)>;
  // One record per field of the request (keyframe_wire.h), then nearest_sensor_m when asked for.
  using Records = std::vector<std::shared_ptr<const std::string>>;
  using Ready = std::function<void(Result<Records>)>;

  struct Request {
    service::FieldModelCache::Entry model;  // the experiment and method; REQUIRES: not null
    std::vector<core::Field> fields;
    bool nearest_sensor = false;
    core::GridSpec grid;
    double time_s = 0;
    Encoding encoding = Encoding::kFloat32;
  };

  FrameCache(Post post, std::size_t max_bytes);
  FrameCache(const FrameCache&) = delete;
  FrameCache& operator=(const FrameCache&) = delete;

  // Calls `ready` once, from a task given to `post` (never from inside Get), with the records of
  // `request`, or kInternal when encoding failed.
  void Get(const Request& request, Ready ready);

  // The records of `request` when every one of its fields is cached and already encoded in its
  // encoding (the common case of a keyframe many viewers play); nullopt otherwise, and then Get.
  // Computes, encodes and calls back nothing, so it may be called under the caller's own locks;
  // counts as a use for the LRU order.
  std::optional<Records> TryGet(const Request& request);

  // Starts computing the fields of `request` that are neither cached nor being computed, so that a
  // Get soon after finds them; encodes nothing and calls nothing back.
  void Prefetch(const Request& request);

  // Drops the cached frames of experiment `name` (after it was replaced, deleted, or grew: a live
  // experiment's new copy). Frames of it being computed then are handed to their waiters but not
  // kept, and guesses (Prefetch) booked for it before are not computed: no frame of an older copy
  // stays behind to keep that copy alive.
  void Forget(std::string_view name);

  std::uint64_t computed() const { return computed_.load(); }
  std::uint64_t lookups() const { return lookups_.load(); }
  std::size_t bytes() const;
  std::size_t entries() const;

 private:
  // One field at one instant on one grid.
  struct Key {
    const void* model;
    int field;  // core::Field, or kNearestSensor
    double ox, oy, oz, sx, sy, sz;
    int nx, ny, nz;
    double time_s;
    auto operator<=>(const Key&) const = default;
  };
  // One field's values, and its records per encoding made on first use.
  struct Entry {
    service::FieldModelCache::Entry model;  // keeps the key's model address taken
    std::string name, unit;
    std::vector<float> values;
    ts::Mutex mu;
    std::array<std::shared_ptr<const std::string>, 3> records GUARDED_BY(mu);  // by Encoding
    std::size_t bytes = 0;                                      // under the cache's mu_
    bool cached = false;                                        // under the cache's mu_
  };
  struct Slot {
    std::shared_ptr<Entry> entry;  // null while being computed
    std::vector<std::function<void(const std::shared_ptr<Entry>&)>> waiters;
    std::list<Key>::iterator lru;  // valid while entry is set
    std::uint64_t speculative_job = 0;  // the queued Prefetch job that will compute it; 0: none
  };
  // The fields of one request still to compute, booked and waiting for a worker.
  struct Job {
    std::uint64_t id = 0;
    Request request;
    std::vector<std::pair<int, Key>> claimed;
    std::uint64_t epoch = 0;  // its experiment's Forget count when booked
  };
  struct Gather;
  static constexpr int kNearestSensor = -1;

  static std::vector<int> FieldsOf(const Request& request);
  static Key KeyOf(const Request& request, int field);
  // Books a job (urgent: a Get waits for it); the caller then posts RunNextJob once, with mu_
  // released.
  void BookLocked(const Request& request, std::vector<std::pair<int, Key>> claimed, bool urgent) REQUIRES(mu_);
  // Moves the speculative job `id` among the urgent ones, if it is still queued.
  void PromoteLocked(std::uint64_t id) REQUIRES(mu_);
  // Computes the most urgent booked job (one per RunNextJob posted).
  void RunNextJob();
  void Compute(Request request, std::vector<std::pair<int, Key>> claimed, std::uint64_t epoch);
  // Hands `entry` to the key's waiters and caches it, unless its experiment was forgotten since
  // `epoch` (then the slot goes).
  void Insert(const Key& key, const std::shared_ptr<Entry>& entry, std::uint64_t epoch);
  // How often the experiment `name` was forgotten.
  std::uint64_t EpochLocked(std::string_view name) const REQUIRES(mu_);
  void Finish(const std::shared_ptr<Gather>& gather);
  void EvictLocked() REQUIRES(mu_);

  Post post_;
  const std::size_t max_bytes_;
  std::atomic<std::uint64_t> computed_{0};
  std::atomic<std::uint64_t> lookups_{0};
  mutable ts::Mutex mu_;
  std::map<Key, Slot> slots_ GUARDED_BY(mu_);
  std::list<Key> lru_ GUARDED_BY(mu_);  // ready keys, most recently used first
  std::size_t bytes_ GUARDED_BY(mu_) = 0;
  std::deque<Job> urgent_ GUARDED_BY(mu_), speculative_ GUARDED_BY(mu_);  // booked jobs, oldest first
  std::uint64_t next_job_ GUARDED_BY(mu_) = 1;
  std::map<std::string, std::uint64_t, std::less<>> epochs_ GUARDED_BY(mu_);  // Forget counts by experiment
};

}  // namespace ts::stream

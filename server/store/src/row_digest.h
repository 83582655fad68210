// Reading a table of rows (a RowSource) in batches of bounded size, and what the store learns of
// it by reading it through once before it writes anything: the row count, the CRC-32 of the times'
// and of each series' blob as they will be stored, and the first and last time. Internal to
// ts_store; pure functions and single-owner buffers, thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "ts/status.h"
#include "ts/store/experiment_source.h"

namespace ts::store {

// The most bytes of times and values one batch holds (docs/store.md, "Imports in bounded memory").
inline constexpr std::size_t kBatchBytes = std::size_t{8} << 20;

struct TableDigest {
  std::size_t rows = 0;
  std::uint32_t times_crc = 0;
  std::vector<std::uint32_t> series_crc;  // one per series
  double first_time_s = 0, last_time_s = 0;
};

// An empty batch for a table of `series` series of about `rows_hint` rows: as many rows as fit in
// kBatchBytes (at least one), and no more than the table holds.
RowBatch MakeBatch(std::size_t series, std::size_t rows_hint);

// The stored bytes (series_blob.h) of a batch's times, or of one series in it, in a buffer of its own,
// valid until the next call.
class BatchBytes {
 public:
  explicit BatchBytes(std::size_t capacity) : buffer_(8 * capacity) {}
  std::span<const std::byte> Times(const RowBatch& batch);
  std::span<const std::byte> Series(const RowBatch& batch, std::size_t series);

 private:
  std::vector<std::byte> buffer_;
};

// The next batch of `rows` into `batch`: its row count (0 at the end). kInternal when the source
// fills more rows than the batch holds.
Result<std::size_t> NextBatch(RowSource& rows, RowBatch& batch);

// Reads `rows` (of `series` series) through from its first row.
Result<TableDigest> DigestRows(RowSource& rows, std::size_t series);

}  // namespace ts::store

#include "row_digest.h"

#include <algorithm>

#include "series_blob.h"

namespace ts::store {

RowBatch MakeBatch(std::size_t series, std::size_t rows_hint) {
  const std::size_t per_row = sizeof(double) + series * sizeof(float);
  RowBatch batch;
  batch.capacity = std::max<std::size_t>(1, std::min(kBatchBytes / per_row, rows_hint));
  batch.times_s.resize(batch.capacity);
  batch.values.resize(batch.capacity * series);
  return batch;
}

std::span<const std::byte> BatchBytes::Times(const RowBatch& batch) {
  std::span<std::byte> out(buffer_.data(), batch.rows * sizeof(double));
  EncodeTimesInto(std::span<const double>(batch.times_s.data(), batch.rows), out);
  return out;
}

std::span<const std::byte> BatchBytes::Series(const RowBatch& batch, std::size_t series) {
  std::span<std::byte> out(buffer_.data(), batch.rows * sizeof(float));
  EncodeValuesInto(std::span<const float>(batch.values.data() + series * batch.capacity, batch.rows), out);
  return out;
}

Result<std::size_t> NextBatch(RowSource& rows, RowBatch& batch) {
  batch.rows = 0;
  TS_RETURN_IF_ERROR(rows.Next(batch));
  if (batch.rows > batch.capacity)
    return Status::Internal("a row source filled " + std::to_string(batch.rows) + " rows of a batch of " +
                            std::to_string(batch.capacity));
  return batch.rows;
}

Result<TableDigest> DigestRows(RowSource& rows, std::size_t series) {
  RowBatch batch = MakeBatch(series, rows.row_count_hint());
  BatchBytes bytes(batch.capacity);
  TableDigest digest;
  digest.series_crc.assign(series, 0);
  TS_RETURN_IF_ERROR(rows.Rewind());
  for (;;) {
    Result<std::size_t> n = NextBatch(rows, batch);
    if (!n.ok()) return n.status();
    if (*n == 0) break;
    if (digest.rows == 0) digest.first_time_s = batch.times_s.front();
    digest.last_time_s = batch.times_s[*n - 1];
    digest.times_crc = Crc32(bytes.Times(batch), digest.times_crc);
    for (std::size_t s = 0; s < series; ++s) digest.series_crc[s] = Crc32(bytes.Series(batch, s), digest.series_crc[s]);
    digest.rows += *n;
  }
  return digest;
}

}  // namespace ts::store

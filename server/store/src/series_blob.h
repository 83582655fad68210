// The stored form of a series: times as little-endian IEEE-754 float64, values as little-endian
// float32, one after another with no header, NaN kept bit for bit (docs/store.md), each blob with
// its CRC-32 beside it in the row. Pure functions, thread-safe; the byte order is fixed, whatever
// the host's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace ts::store {

std::vector<std::byte> EncodeTimes(std::span<const double> times_s);
std::vector<std::byte> EncodeValues(std::span<const float> values);
// The same bytes into `out`, for a series written in pieces. REQUIRES: out.size() is 8 (times) or
// 4 (values) bytes per sample.
void EncodeTimesInto(std::span<const double> times_s, std::span<std::byte> out);
void EncodeValuesInto(std::span<const float> values, std::span<std::byte> out);

// The decoded series, or nullopt when `bytes` is not exactly `count` samples long.
std::optional<std::vector<double>> DecodeTimes(std::span<const std::byte> bytes, std::size_t count);
std::optional<std::vector<float>> DecodeValues(std::span<const std::byte> bytes, std::size_t count);

// The CRC-32 of `bytes` (IEEE 802.3, reflected, polynomial 0xEDB88320, as zlib's crc32): the
// checksum stored beside every series blob, verified when the blob is read. As zlib's, it goes on
// from `crc`, the CRC-32 of the bytes before: Crc32(b, Crc32(a)) is the CRC-32 of a then b.
std::uint32_t Crc32(std::span<const std::byte> bytes, std::uint32_t crc = 0);

}  // namespace ts::store

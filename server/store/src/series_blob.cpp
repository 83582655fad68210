#include "series_blob.h"

#include <array>
#include <bit>
#include <cstdint>

namespace ts::store {
namespace {

// Byte by byte through the integer's bits, so the format does not depend on the host's byte order;
// the compiler folds the loops into plain loads and stores on a little-endian host.
template <typename Float, typename Bits>
void EncodeInto(std::span<const Float> samples, std::byte* p) {
  for (Float f : samples) {
    const auto bits = std::bit_cast<Bits>(f);
    for (std::size_t b = 0; b < sizeof(Bits); ++b) *p++ = static_cast<std::byte>((bits >> (8 * b)) & 0xffu);
  }
}

template <typename Float, typename Bits>
std::vector<std::byte> Encode(std::span<const Float> samples) {
  std::vector<std::byte> out(samples.size() * sizeof(Bits));
  EncodeInto<Float, Bits>(samples, out.data());
  return out;
}

template <typename Float, typename Bits>
std::optional<std::vector<Float>> Decode(std::span<const std::byte> bytes, std::size_t count) {
  if (bytes.size() / sizeof(Bits) != count || bytes.size() % sizeof(Bits) != 0) return std::nullopt;
  std::vector<Float> out(count);
  const std::byte* p = bytes.data();
  for (Float& f : out) {
    Bits bits = 0;
    for (std::size_t b = 0; b < sizeof(Bits); ++b) bits |= static_cast<Bits>(std::to_integer<Bits>(*p++) << (8 * b));
    f = std::bit_cast<Float>(bits);
  }
  return out;
}

constexpr std::array<std::uint32_t, 256> MakeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kCrcTable = MakeCrcTable();

}  // namespace

std::uint32_t Crc32(std::span<const std::byte> bytes, std::uint32_t crc) {
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (std::byte b : bytes) c = kCrcTable[(c ^ std::to_integer<std::uint32_t>(b)) & 0xffu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::vector<std::byte> EncodeTimes(std::span<const double> times_s) { return Encode<double, std::uint64_t>(times_s); }

std::vector<std::byte> EncodeValues(std::span<const float> values) { return Encode<float, std::uint32_t>(values); }

void EncodeTimesInto(std::span<const double> times_s, std::span<std::byte> out) {
  EncodeInto<double, std::uint64_t>(times_s, out.data());
}

void EncodeValuesInto(std::span<const float> values, std::span<std::byte> out) {
  EncodeInto<float, std::uint32_t>(values, out.data());
}

std::optional<std::vector<double>> DecodeTimes(std::span<const std::byte> bytes, std::size_t count) {
  return Decode<double, std::uint64_t>(bytes, count);
}

std::optional<std::vector<float>> DecodeValues(std::span<const std::byte> bytes, std::size_t count) {
  return Decode<float, std::uint32_t>(bytes, count);
}

}  // namespace ts::store

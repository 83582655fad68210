#include "ts/proto/framing.h"

#include <algorithm>
#include <limits>

namespace ts::proto {
namespace {

constexpr std::size_t kKeepCapacityBytes = std::size_t{1} << 20;

}  // namespace

std::string EncodeLength(std::size_t n) {
  return {static_cast<char>((n >> 24) & 0xff), static_cast<char>((n >> 16) & 0xff), static_cast<char>((n >> 8) & 0xff),
          static_cast<char>(n & 0xff)};
}

Result<std::string> EncodeFrame(const v1::Envelope& envelope, std::size_t max_message_bytes) {
  const std::size_t n = envelope.ByteSizeLong();
  if (n > max_message_bytes || n > std::numeric_limits<std::uint32_t>::max()) {
    return Status::ResourceExhausted("message of " + std::to_string(n) + " bytes exceeds the limit of " +
                                     std::to_string(max_message_bytes) + " bytes");
  }
  // An empty Envelope serializes to zero bytes, a frame the decoder rejects: refuse it here already.
  if (n == 0) return Status::InvalidArgument("an empty Envelope cannot be framed (zero length)");
  std::string out = EncodeLength(n);
  out.resize(kFrameHeaderBytes + n);
  if (!envelope.SerializeToArray(out.data() + kFrameHeaderBytes, static_cast<int>(n))) {
    return Status::Internal("failed to serialize an Envelope");
  }
  return out;
}

FrameDecoder::FrameDecoder(std::size_t max_message_bytes) : max_message_bytes_(max_message_bytes) {}

Status FrameDecoder::Fail(Status status) {
  status_ = std::move(status);
  header_fill_ = 0;
  payload_length_.reset();
  payload_ = {};
  return status_;
}

Status FrameDecoder::Feed(std::string_view bytes) {
  if (failed()) return status_;
  while (!bytes.empty()) {
    if (!payload_length_) {
      // Byte by byte: at most four, and the bound stays visible to the compiler.
      while (header_fill_ < kFrameHeaderBytes && !bytes.empty()) {
        header_[header_fill_++] = static_cast<unsigned char>(bytes.front());
        bytes.remove_prefix(1);
      }
      if (header_fill_ < kFrameHeaderBytes) break;
      const std::size_t n = (std::size_t{header_[0]} << 24) | (std::size_t{header_[1]} << 16) |
                            (std::size_t{header_[2]} << 8) | std::size_t{header_[3]};
      if (n == 0) return Fail(Status::InvalidArgument("framing error: zero-length message"));
      if (n > max_message_bytes_) {
        return Fail(Status::ResourceExhausted("framing error: message of " + std::to_string(n) +
                                              " bytes exceeds the limit of " + std::to_string(max_message_bytes_) +
                                              " bytes"));
      }
      payload_length_ = n;
      continue;
    }
    // Grow with what has arrived rather than reserving the announced length: a peer that announces
    // 64 MiB and sends nothing more costs nothing.
    const std::size_t take = std::min(*payload_length_ - payload_.size(), bytes.size());
    payload_.append(bytes.substr(0, take));
    bytes.remove_prefix(take);
    if (payload_.size() < *payload_length_) break;
    v1::Envelope envelope;
    if (!envelope.ParseFromArray(payload_.data(), static_cast<int>(payload_.size()))) {
      return Fail(Status::InvalidArgument("framing error: a message of " + std::to_string(payload_.size()) +
                                          " bytes is not a valid tunnelsight.v1.Envelope"));
    }
    ready_.push_back(std::move(envelope));
    header_fill_ = 0;
    payload_length_.reset();
    payload_.clear();
    // Keep a small buffer for the next message, but do not pin one big frame's worth per peer.
    if (payload_.capacity() > kKeepCapacityBytes) std::string().swap(payload_);
  }
  return Status::Ok();
}

std::optional<v1::Envelope> FrameDecoder::Next() {
  if (ready_.empty()) return std::nullopt;
  v1::Envelope out = std::move(ready_.front());
  ready_.pop_front();
  return out;
}

}  // namespace ts::proto

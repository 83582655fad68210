#include "skim_decoder.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>

#include <algorithm>
#include <bit>
#include <cstdint>

#include "ts/proto/framing.h"

namespace ts::bench {
namespace {

using google::protobuf::io::CodedInputStream;
using WireFormat = google::protobuf::internal::WireFormatLite;

constexpr int kEnvelopeKeyframe = v1::Envelope::kKeyframeFieldNumber;

// The Keyframe head fields (everything but the records) from `in`, which is positioned at the
// start of a Keyframe of `length` bytes of which only some may be present. False when the index
// is not among the bytes present.
bool ReadKeyframeHead(CodedInputStream& in, v1::Keyframe& out) {
  bool have_index = false;
  for (;;) {
    const std::uint32_t tag = in.ReadTag();
    if (tag == 0) return have_index;  // the end of what is present
    const int number = WireFormat::GetTagFieldNumber(tag);
    std::uint32_t u32 = 0;
    std::uint64_t u64 = 0;
    switch (number) {
      case v1::Keyframe::kSceneIdFieldNumber:
        if (!in.ReadVarint32(&u32)) return false;
        out.set_scene_id(u32);
        break;
      case v1::Keyframe::kSpecVersionFieldNumber:
        if (!in.ReadVarint64(&u64)) return false;
        out.set_spec_version(u64);
        break;
      case v1::Keyframe::kIndexFieldNumber:
        if (!in.ReadVarint32(&u32)) return false;
        out.set_index(u32);
        have_index = true;
        break;
      case v1::Keyframe::kTimeSFieldNumber:
        if (!in.ReadLittleEndian64(&u64)) return false;
        out.set_time_s(std::bit_cast<double>(u64));
        break;
      default:
        // The records and the rest: once the index is known nothing more is needed.
        if (have_index) return true;
        if (!WireFormat::SkipField(&in, tag)) return false;
    }
  }
}

}  // namespace

Status SkimDecoder::Fail(Status s) {
  status_ = std::move(s);
  return status_;
}

Status SkimDecoder::Feed(std::string_view bytes) {
  if (failed()) return status_;
  while (!bytes.empty()) {
    switch (mode_) {
      case Mode::kHeader: {
        while (!bytes.empty() && header_fill_ < 4) {
          header_[header_fill_++] = static_cast<unsigned char>(bytes.front());
          bytes.remove_prefix(1);
        }
        if (header_fill_ < 4) return status_;
        header_fill_ = 0;
        length_ = (std::size_t{header_[0]} << 24) | (std::size_t{header_[1]} << 16) | (std::size_t{header_[2]} << 8) |
                  std::size_t{header_[3]};
        if (length_ == 0 || length_ > proto::kMaxMessageBytes) {
          return Fail(Status::InvalidArgument("a frame of " + std::to_string(length_) + " bytes"));
        }
        consumed_ = 0;
        buffer_.clear();
        mode_ = length_ <= kSkimWholeBytes ? Mode::kWhole : Mode::kPrefix;
        break;
      }
      case Mode::kWhole:
      case Mode::kPrefix: {
        const std::size_t want = (mode_ == Mode::kWhole ? length_ : std::min(length_, kSkimPrefixBytes)) - buffer_.size();
        const std::size_t take = std::min(want, bytes.size());
        buffer_.append(bytes.data(), take);
        bytes.remove_prefix(take);
        consumed_ += take;
        if (take < want) return status_;
        const Status s = mode_ == Mode::kWhole ? FinishWhole() : FinishPrefix();
        if (!s.ok()) return Fail(s);
        break;
      }
      case Mode::kSkip: {
        const std::size_t take = std::min(length_ - consumed_, bytes.size());
        bytes.remove_prefix(take);
        consumed_ += take;
        if (consumed_ == length_) {
          ready_.push_back(std::move(skimmed_));
          skimmed_.Clear();
          mode_ = Mode::kHeader;
        }
        break;
      }
    }
  }
  return status_;
}

Status SkimDecoder::FinishWhole() {
  v1::Envelope e;
  if (!e.ParseFromString(buffer_)) return Status::InvalidArgument("a frame of " + std::to_string(length_) + " bytes is not an Envelope");
  ready_.push_back(std::move(e));
  buffer_.clear();
  mode_ = Mode::kHeader;
  return Status::Ok();
}

Status SkimDecoder::FinishPrefix() {
  CodedInputStream in(reinterpret_cast<const std::uint8_t*>(buffer_.data()), static_cast<int>(buffer_.size()));
  skimmed_.Clear();
  bool keyframe = false;
  for (;;) {
    const std::uint32_t tag = in.ReadTag();
    if (tag == 0) break;
    const int number = WireFormat::GetTagFieldNumber(tag);
    if (number == kEnvelopeKeyframe &&
        WireFormat::GetTagWireType(tag) == WireFormat::WIRETYPE_LENGTH_DELIMITED) {
      std::uint32_t ignored_length = 0;
      if (!in.ReadVarint32(&ignored_length)) break;
      keyframe = ReadKeyframeHead(in, *skimmed_.mutable_keyframe());
      break;
    }
    if (number == v1::Envelope::kRequestIdFieldNumber) {
      std::uint64_t id = 0;
      if (!in.ReadVarint64(&id)) break;
      skimmed_.set_request_id(id);
      continue;
    }
    break;  // another large message: parsed whole below
  }
  if (keyframe) {
    mode_ = consumed_ == length_ ? Mode::kHeader : Mode::kSkip;
    if (mode_ == Mode::kHeader) {
      ready_.push_back(std::move(skimmed_));
      skimmed_.Clear();
    }
    buffer_.clear();
    return Status::Ok();
  }
  skimmed_.Clear();
  mode_ = Mode::kWhole;
  if (buffer_.size() == length_) return FinishWhole();
  buffer_.reserve(length_);
  return Status::Ok();
}

std::optional<v1::Envelope> SkimDecoder::Next() {
  if (ready_.empty()) return std::nullopt;
  v1::Envelope e = std::move(ready_.front());
  ready_.pop_front();
  return e;
}

}  // namespace ts::bench

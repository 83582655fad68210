// Fuzzes the wire framing (proto::FrameDecoder, ts/proto/framing.h) with the byte stream a peer
// might send. Input: byte 0 picks the chunk sizes the stream is fed in (1 to 16 bytes, or all at
// once) and byte 1 the message limit (small limits reach the over-limit path); the rest is the
// stream. Checks beyond "no crash": feeding in chunks and feeding at once agree (same messages,
// same error), the decoder never holds more than a header and one payload, a failed decoder stays
// failed with the same error, and every decoded message frames again and decodes to itself.
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.h"
#include "ts/proto/framing.h"

namespace {

namespace v1 = ::tunnelsight::v1;
using ts::fuzz::Require;
using ts::proto::FrameDecoder;

// The message's bytes with map entries in key order: equal messages give equal bytes (NaN included,
// which a field-by-field comparison would call unequal to itself).
std::string Canonical(const v1::Envelope& message) {
  std::string out;
  {
    google::protobuf::io::StringOutputStream stream(&out);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    message.SerializeToCodedStream(&coded);
  }
  return out;
}

std::vector<v1::Envelope> Drain(FrameDecoder& decoder) {
  std::vector<v1::Envelope> out;
  while (auto m = decoder.Next()) out.push_back(std::move(*m));
  return out;
}

void CheckReframes(const v1::Envelope& message, std::size_t limit) {
  auto frame = ts::proto::EncodeFrame(message, limit);
  // An Envelope whose fields all hold defaults serializes to nothing, which cannot be framed; and a
  // payload in a non-canonical encoding may re-serialize longer than the limit.
  const std::size_t n = message.ByteSizeLong();
  if (n == 0 || n > limit) {
    Require(!frame.ok(), "an empty or over-limit message was framed");
    return;
  }
  Require(frame.ok(), "a decoded message does not frame again: " + frame.status().ToString());
  FrameDecoder again(limit);
  Require(again.Feed(*frame).ok(), "a framed message does not decode");
  auto back = again.Next();
  Require(back && !again.has_message() && again.buffered_bytes() == 0, "a frame decodes to other than one message");
  Require(Canonical(message) == Canonical(*back), "a message framed and decoded is not the same message");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t chunk = data[0] % 17;  // 0: the whole stream in one call
  const std::size_t limit = data[1] < 128 ? ts::proto::kMaxMessageBytes : std::size_t{data[1]} - 127;
  const std::string_view stream(reinterpret_cast<const char*>(data + 2), size - 2);

  FrameDecoder chunked(limit);
  std::vector<v1::Envelope> chunked_messages;
  for (std::size_t at = 0; at < stream.size();) {
    const std::size_t n = chunk == 0 ? stream.size() : std::min(chunk, stream.size() - at);
    const bool was_failed = chunked.failed();
    const ts::Status before = chunked.status();
    const ts::Status fed = chunked.Feed(stream.substr(at, n));
    at += n;
    Require(fed.code() == chunked.status().code() && fed.message() == chunked.status().message(),
            "Feed returned other than the decoder's status");
    if (was_failed) {
      Require(fed.code() == before.code() && fed.message() == before.message(), "a failed decoder changed its error");
    }
    Require(chunked.buffered_bytes() <= ts::proto::kFrameHeaderBytes + limit, "the decoder holds more than a frame");
    for (auto& m : Drain(chunked)) chunked_messages.push_back(std::move(m));
  }

  FrameDecoder whole(limit);
  const ts::Status fed = whole.Feed(stream);
  const std::vector<v1::Envelope> whole_messages = Drain(whole);
  Require(fed.code() == chunked.status().code() && fed.message() == chunked.status().message(),
          "chunked and whole feeding end in different states");
  Require(whole_messages.size() == chunked_messages.size(), "chunked and whole feeding decode different counts");
  Require(whole.buffered_bytes() == chunked.buffered_bytes(), "chunked and whole feeding buffer different amounts");
  for (std::size_t i = 0; i < whole_messages.size(); ++i) {
    Require(Canonical(whole_messages[i]) == Canonical(chunked_messages[i]),
            "chunked and whole feeding decode different messages");
    CheckReframes(whole_messages[i], limit);
  }
  return 0;
}

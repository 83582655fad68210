#include "ts/proto/framing.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ts::proto {
namespace {

v1::Envelope FrameRequest(std::uint64_t id, const std::string& experiment) {
  v1::Envelope e;
  e.set_request_id(id);
  auto* r = e.mutable_get_frame_request();
  r->set_experiment(experiment);
  r->set_time_s(12.5);
  r->add_fields("temperature");
  r->set_nx(4);
  r->set_ny(2);
  r->set_nz(3);
  return e;
}

std::string Framed(const v1::Envelope& e) { return EncodeFrame(e).value(); }

class FrameDecoderTest : public ::testing::Test {
 protected:
  // Feeds `bytes` in pieces split at `cuts` (sorted offsets), checking each Feed succeeds.
  void FeedSplit(const std::string& bytes, const std::vector<std::size_t>& cuts) {
    std::size_t at = 0;
    for (std::size_t cut : cuts) {
      ASSERT_TRUE(decoder_.Feed(std::string_view(bytes).substr(at, cut - at)).ok());
      at = cut;
    }
    ASSERT_TRUE(decoder_.Feed(std::string_view(bytes).substr(at)).ok());
  }
  std::vector<v1::Envelope> Drain() {
    std::vector<v1::Envelope> out;
    while (auto m = decoder_.Next()) out.push_back(*m);
    return out;
  }
  FrameDecoder decoder_;
};

TEST(EncodeFrameTest, HeaderIsBigEndianPayloadLength) {
  const v1::Envelope e = FrameRequest(7, "memorial-615b");
  const std::string frame = Framed(e);
  const std::size_t n = e.ByteSizeLong();
  ASSERT_EQ(frame.size(), 4 + n);
  EXPECT_EQ(static_cast<unsigned char>(frame[0]), (n >> 24) & 0xff);
  EXPECT_EQ(static_cast<unsigned char>(frame[1]), (n >> 16) & 0xff);
  EXPECT_EQ(static_cast<unsigned char>(frame[2]), (n >> 8) & 0xff);
  EXPECT_EQ(static_cast<unsigned char>(frame[3]), n & 0xff);
  EXPECT_EQ(EncodeLength(0x01020304), std::string("\x01\x02\x03\x04", 4));
}

TEST(EncodeFrameTest, RefusesMessagesOverTheLimit) {
  const auto r = EncodeFrame(FrameRequest(1, std::string(100, 'x')), 50);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
}

TEST(EncodeFrameTest, RefusesAnEmptyEnvelope) { EXPECT_FALSE(EncodeFrame(v1::Envelope()).ok()); }

TEST_F(FrameDecoderTest, DecodesAMessageSplitAtEveryOffset) {
  const v1::Envelope e = FrameRequest(42, "memorial-615b");
  const std::string frame = Framed(e);
  for (std::size_t cut = 0; cut <= frame.size(); ++cut) {
    decoder_ = FrameDecoder();
    FeedSplit(frame, {cut});
    auto got = Drain();
    ASSERT_EQ(got.size(), 1u) << "cut at " << cut;
    EXPECT_EQ(got[0].SerializeAsString(), e.SerializeAsString());
    EXPECT_EQ(decoder_.buffered_bytes(), 0u);
  }
}

TEST_F(FrameDecoderTest, DecodesTwoMessagesFedOneByteAtATime) {
  const std::string bytes = Framed(FrameRequest(1, "a")) + Framed(FrameRequest(2, "bb"));
  for (char c : bytes) {
    ASSERT_TRUE(decoder_.Feed(std::string_view(&c, 1)).ok());
  }
  auto got = Drain();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].request_id(), 1u);
  EXPECT_EQ(got[1].get_frame_request().experiment(), "bb");
}

TEST_F(FrameDecoderTest, HoldsAPartialMessageUntilItCompletes) {
  const std::string frame = Framed(FrameRequest(3, "x"));
  ASSERT_TRUE(decoder_.Feed(std::string_view(frame).substr(0, frame.size() - 1)).ok());
  EXPECT_FALSE(decoder_.has_message());
  EXPECT_EQ(decoder_.buffered_bytes(), frame.size() - 1);
  ASSERT_TRUE(decoder_.Feed(std::string_view(frame).substr(frame.size() - 1)).ok());
  EXPECT_TRUE(decoder_.has_message());
}

TEST_F(FrameDecoderTest, RejectsZeroLength) {
  const Status s = decoder_.Feed(std::string("\0\0\0\0", 4));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("zero-length"), std::string::npos);
  EXPECT_TRUE(decoder_.failed());
}

TEST_F(FrameDecoderTest, RejectsOversizeFromTheHeaderAloneBeforeBuffering) {
  FrameDecoder small(1000);
  const Status s = small.Feed(EncodeLength(1001));
  EXPECT_EQ(s.code(), StatusCode::kResourceExhausted);
  EXPECT_NE(s.message().find("1001"), std::string::npos);
  EXPECT_EQ(small.buffered_bytes(), 0u);
}

TEST_F(FrameDecoderTest, RejectsTheLargestLengthWithTheDefaultLimit) {
  EXPECT_EQ(decoder_.Feed("\xff\xff\xff\xff").code(), StatusCode::kResourceExhausted);
  EXPECT_EQ(decoder_.buffered_bytes(), 0u);
}

TEST_F(FrameDecoderTest, AcceptsAMessageExactlyAtTheLimit) {
  const v1::Envelope e = FrameRequest(9, "limit");
  FrameDecoder exact(e.ByteSizeLong());
  ASSERT_TRUE(exact.Feed(Framed(e)).ok());
  EXPECT_TRUE(exact.has_message());
}

TEST_F(FrameDecoderTest, RejectsGarbagePayload) {
  // A varint tag of eleven 0xff bytes is malformed in any protobuf message.
  const std::string garbage(11, '\xff');
  const Status s = decoder_.Feed(EncodeLength(garbage.size()) + garbage);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(decoder_.has_message());
}

TEST_F(FrameDecoderTest, StaysFailedAndKeepsMessagesDecodedBeforeTheError) {
  const std::string bytes = Framed(FrameRequest(5, "ok")) + std::string("\0\0\0\0", 4) + Framed(FrameRequest(6, "no"));
  EXPECT_FALSE(decoder_.Feed(bytes).ok());
  EXPECT_FALSE(decoder_.Feed(Framed(FrameRequest(7, "later"))).ok());
  auto got = Drain();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].request_id(), 5u);
}

}  // namespace
}  // namespace ts::proto

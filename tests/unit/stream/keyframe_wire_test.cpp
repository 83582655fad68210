#include "ts/stream/keyframe_wire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ts/proto/framing.h"

namespace ts::stream {
namespace {

std::shared_ptr<const std::string> Record(std::string_view name, const std::vector<float>& values, Encoding e) {
  auto r = EncodeFieldRecord(name, "C", values, e);
  EXPECT_TRUE(r.ok());
  return std::make_shared<const std::string>(r.ok() ? std::move(r).value() : std::string());
}

v1::Keyframe Head() {
  v1::Keyframe head;
  head.set_scene_id(3);
  head.set_spec_version(2);
  head.set_index(7);
  head.set_time_s(210.5);
  head.mutable_grid()->set_nx(2);
  head.mutable_grid()->set_ny(1);
  head.mutable_grid()->set_nz(2);
  head.mutable_playback()->set_version(9);
  return head;
}

v1::Envelope Decode(const std::string& frame) {
  proto::FrameDecoder decoder;
  EXPECT_TRUE(decoder.Feed(frame).ok());
  auto message = decoder.Next();
  EXPECT_TRUE(message.has_value());
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
  return message.value_or(v1::Envelope{});
}

TEST(KeyframeWireTest, AComposedKeyframeParsesAsOneEnvelope) {
  const std::vector<float> a{1.5f, 2.5f, std::numeric_limits<float>::quiet_NaN(), -4};
  const std::vector<float> b{10, 20, 30, 40};
  const std::vector<std::shared_ptr<const std::string>> records{Record("temperature", a, Encoding::kFloat32),
                                                                Record("co", b, Encoding::kQuant8)};
  auto frame = ComposeKeyframe(Head(), records, proto::kMaxMessageBytes);
  ASSERT_TRUE(frame.ok());
  const v1::Envelope e = Decode(*frame);
  ASSERT_TRUE(e.has_keyframe());
  EXPECT_EQ(e.request_id(), 0u);
  const v1::Keyframe& k = e.keyframe();
  EXPECT_EQ(k.scene_id(), 3u);
  EXPECT_EQ(k.index(), 7u);
  EXPECT_EQ(k.playback().version(), 9u);
  ASSERT_EQ(k.fields_size(), 2);
  EXPECT_EQ(k.fields(0).name(), "temperature");
  EXPECT_EQ(k.fields(0).encoding(), v1::ENCODING_FLOAT32);
  EXPECT_EQ(k.fields(0).values().size(), 16u);
  EXPECT_EQ(k.fields(0).max_abs_error(), 0);
  EXPECT_EQ(k.fields(1).name(), "co");
  EXPECT_EQ(k.fields(1).encoding(), v1::ENCODING_QUANT8);
  EXPECT_EQ(k.fields(1).values().size(), 4u);
}

TEST(KeyframeWireTest, TheHeadFollowedByTheRecordsIsTheComposedFrame) {
  const std::vector<std::shared_ptr<const std::string>> records{
      Record("temperature", {1, 2, 3, 4}, Encoding::kFloat32), Record("o2", {20.9f, 20, 19, 18}, Encoding::kQuant16)};
  auto head = KeyframeFrameHead(Head(), records, proto::kMaxMessageBytes);
  auto whole = ComposeKeyframe(Head(), records, proto::kMaxMessageBytes);
  ASSERT_TRUE(head.ok());
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(*head + *records[0] + *records[1], *whole);
  EXPECT_LT(head->size(), 100u);  // the per-send part stays small: the values are shared
}

TEST(KeyframeWireTest, Float32IsLittleEndianIeee) {
  const v1::Envelope e = Decode(
      ComposeKeyframe(Head(), std::vector{Record("t", {1.0f}, Encoding::kFloat32)}, proto::kMaxMessageBytes).value());
  const std::string& bytes = e.keyframe().fields(0).values();
  ASSERT_EQ(bytes.size(), 4u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[3]), 0x3f);  // 1.0f = 0x3f800000
  EXPECT_EQ(static_cast<unsigned char>(bytes[2]), 0x80);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x00);
}

TEST(KeyframeWireTest, QuantizedNanUsesTheReservedCode) {
  const std::vector<float> v{0, std::numeric_limits<float>::quiet_NaN(), 100};
  const v1::Envelope e =
      Decode(ComposeKeyframe(Head(), std::vector{Record("t", v, Encoding::kQuant16)}, proto::kMaxMessageBytes).value());
  const std::string& bytes = e.keyframe().fields(0).values();
  ASSERT_EQ(bytes.size(), 6u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[2]), 0xff);
  EXPECT_EQ(static_cast<unsigned char>(bytes[3]), 0xff);
}

TEST(KeyframeWireTest, InfinitiesStillEncode) {
  const std::vector<float> v{0, std::numeric_limits<float>::infinity()};
  EXPECT_TRUE(EncodeFieldRecord("t", "C", v, Encoding::kQuant8).ok());
}

TEST(KeyframeWireTest, AKeyframeOverTheLimitIsRefused) {
  const std::vector<float> v(1000, 1.0f);
  auto frame = ComposeKeyframe(Head(), std::vector{Record("t", v, Encoding::kFloat32)}, 2000);
  ASSERT_FALSE(frame.ok());
  EXPECT_EQ(frame.status().code(), StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace ts::stream

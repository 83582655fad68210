#include "ts/proto/envelope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "ts/proto/framing.h"

namespace ts::proto {
namespace {

// Frames and decodes `e`, as one side of a connection would send it to the other.
v1::Envelope RoundTrip(const v1::Envelope& e) {
  FrameDecoder decoder;
  EXPECT_TRUE(decoder.Feed(EncodeFrame(e).value()).ok());
  auto got = decoder.Next();
  EXPECT_TRUE(got.has_value());
  return got.value_or(v1::Envelope());
}

TEST(EnvelopeTest, FrameReplyRoundTripsWithItsFloatBytes) {
  v1::Envelope e;
  e.set_request_id(99);
  auto* f = e.mutable_get_frame_reply();
  f->set_time_s(300);
  f->mutable_origin_m()->set_x(1.5);
  f->mutable_spacing_m()->set_z(0.25);
  f->set_nx(2);
  f->set_ny(1);
  f->set_nz(1);
  const float values[2] = {21.5f, std::numeric_limits<float>::quiet_NaN()};
  auto* field = f->add_fields();
  field->set_name("temperature");
  field->set_values(std::string(reinterpret_cast<const char*>(values), sizeof values));

  const v1::Envelope got = RoundTrip(e);
  ASSERT_TRUE(got.has_get_frame_reply());
  EXPECT_EQ(got.request_id(), 99u);
  EXPECT_EQ(got.get_frame_reply().origin_m().x(), 1.5);
  float back[2];
  ASSERT_EQ(got.get_frame_reply().fields(0).values().size(), sizeof back);
  std::memcpy(back, got.get_frame_reply().fields(0).values().data(), sizeof back);
  EXPECT_EQ(back[0], 21.5f);
  EXPECT_TRUE(std::isnan(back[1]));
}

TEST(EnvelopeTest, MetadataReplyKeepsOptionalPresence) {
  v1::Envelope e;
  e.set_request_id(1);
  auto* m = e.mutable_get_metadata_reply();
  m->set_name("x");
  m->mutable_fire()->set_peak_hrr_kw(0.0);
  (*m->mutable_ranges())["temperature_c"].set_max(1100);
  const v1::Envelope got = RoundTrip(e);
  EXPECT_TRUE(got.get_metadata_reply().fire().has_peak_hrr_kw());
  EXPECT_FALSE(got.get_metadata_reply().ventilation().has_velocity_m_s());
  EXPECT_EQ(got.get_metadata_reply().ranges().at("temperature_c").max(), 1100);
}

TEST(EnvelopeTest, ErrorReplyCarriesCodeMessageAndField) {
  const v1::Envelope e = MakeErrorReply(12, Status::NotFound("no experiment named 'x'"), "experiment");
  const v1::Envelope got = RoundTrip(e);
  ASSERT_TRUE(got.has_error());
  EXPECT_EQ(got.request_id(), 12u);
  EXPECT_EQ(got.error().field(), "experiment");
  const Status s = StatusFromError(got.error());
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_EQ(s.message(), "no experiment named 'x'");
}

TEST(EnvelopeTest, EveryStatusCodeSurvivesTheWire) {
  for (StatusCode c :
       {StatusCode::kInvalidArgument, StatusCode::kNotFound, StatusCode::kAlreadyExists, StatusCode::kPermissionDenied,
        StatusCode::kResourceExhausted, StatusCode::kUnavailable, StatusCode::kIoError, StatusCode::kInternal}) {
    EXPECT_EQ(FromErrorCode(ToErrorCode(c)), c);
    EXPECT_EQ(static_cast<int>(ToErrorCode(c)), static_cast<int>(c));
  }
  EXPECT_EQ(FromErrorCode(v1::ERROR_CODE_UNSPECIFIED), StatusCode::kInternal);
}

TEST(EnvelopeTest, KindNamesAndExperimentForLogs) {
  v1::Envelope e;
  EXPECT_EQ(KindName(e), "empty");
  e.mutable_get_metadata_request()->set_experiment("memorial-615b");
  EXPECT_EQ(KindName(e), "get_metadata");
  EXPECT_EQ(ExperimentOf(e), "memorial-615b");
  e.mutable_list_experiments_request();
  EXPECT_EQ(KindName(e), "list_experiments");
  EXPECT_EQ(ExperimentOf(e), "");
}

}  // namespace
}  // namespace ts::proto

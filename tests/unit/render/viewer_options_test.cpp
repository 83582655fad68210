#include "options.h"

#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

Result<ViewerOptions> Parse(std::vector<std::string_view> args) { return ParseViewerOptions(args); }

TEST(ViewerOptionsTest, OffscreenFrameFlagsAreRead) {
  auto o = Parse({"--server", "127.0.0.1:7000", "--offscreen", "--size", "640x360", "--time", "1200", "--out",
                  "tmp.png", "--camera", "586.65,0,1.7", "--look-at", "700,0,1.7", "--experiment", "memorial-615b"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->server, "127.0.0.1:7000");
  EXPECT_TRUE(o->offscreen);
  EXPECT_EQ(o->width, 640);
  EXPECT_EQ(o->height, 360);
  EXPECT_EQ(o->time_s, 1200.0);
  EXPECT_EQ(o->out, "tmp.png");
  EXPECT_EQ(o->camera, glm::vec3(586.65f, 0, 1.7f));
  EXPECT_EQ(o->look_at, glm::vec3(700, 0, 1.7f));
  EXPECT_EQ(o->experiment, "memorial-615b");
}

TEST(ViewerOptionsTest, DefaultsNeedOnlyTheServer) {
  auto o = Parse({"--server", "localhost:1"});
  ASSERT_TRUE(o.ok());
  EXPECT_FALSE(o->offscreen);
  EXPECT_FALSE(o->experiment.has_value());
  EXPECT_FALSE(o->time_s.has_value());
  EXPECT_EQ(o->width, 1280);
}

TEST(ViewerOptionsTest, QualityMarkersAndPassesAreRead) {
  auto o = Parse({"--server", "h:1", "--quality", "full", "--markers", "--benchmark", "--passes", "--volume-scale", "3",
                  "--pixel-light"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->quality, render::Quality::kFull);
  EXPECT_TRUE(o->markers);
  EXPECT_TRUE(o->passes);
  EXPECT_EQ(o->volume_scale, 3);
  EXPECT_FALSE(RenderOptionsOf(*o).vertex_light);
  auto d = Parse({"--server", "h:1"});
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->quality, render::Quality::kFast);
  EXPECT_FALSE(d->markers);
  EXPECT_EQ(d->volume_scale, 2);
  EXPECT_TRUE(RenderOptionsOf(*d).vertex_light);
}

TEST(ViewerOptionsTest, BadQualityOrVolumeScaleIsNamed) {
  auto q = Parse({"--server", "h:1", "--quality", "best"});
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("--quality"), std::string::npos);
  auto v = Parse({"--server", "h:1", "--volume-scale", "8"});
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.status().message().find("--volume-scale"), std::string::npos);
}

TEST(ViewerOptionsTest, UnknownFlagIsNamed) {
  auto o = Parse({"--server", "h:1", "--frobnicate"});
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.status().message().find("--frobnicate"), std::string::npos);
}

TEST(ViewerOptionsTest, MissingServerIsRejected) { EXPECT_FALSE(Parse({"--offscreen"}).ok()); }

TEST(ViewerOptionsTest, AServerThatIsNotHostPortIsNamed) {
  auto o = Parse({"--server", "nowhere"});
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.status().message(), "--server: 'nowhere' is not HOST:PORT (e.g. 127.0.0.1:7420)");
}

TEST(ViewerOptionsTest, SectionNamesPlanePositionAndField) {
  auto o = Parse({"--server", "h:1", "--section", "z=1.7,co"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  ASSERT_TRUE(o->section);
  EXPECT_EQ(o->section->axis, 2);
  EXPECT_DOUBLE_EQ(o->section->position_m, 1.7);
  EXPECT_EQ(o->section->field, "co");
  auto x = Parse({"--server", "h:1", "--section", "x=600"});
  ASSERT_TRUE(x.ok());
  EXPECT_EQ(x->section->axis, 0);
  EXPECT_EQ(x->section->field, "temperature");
}

TEST(ViewerOptionsTest, SectionWithAnUnknownPlaneOrFieldIsNamed) {
  auto plane = Parse({"--server", "h:1", "--section", "w=3"});
  ASSERT_FALSE(plane.ok());
  EXPECT_NE(plane.status().message().find("--section"), std::string::npos);
  EXPECT_FALSE(Parse({"--server", "h:1", "--section", "x=3,smell"}).ok());
  EXPECT_FALSE(Parse({"--server", "h:1", "--section", "x=far"}).ok());
}

TEST(ViewerOptionsTest, UncertaintyIsOffByDefaultItsThresholdInPercent) {
  auto plain = Parse({"--server", "h:1"});
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->uncertainty.on);
  EXPECT_DOUBLE_EQ(plain->uncertainty.threshold_fraction, 0.10);
  auto on = Parse({"--server", "h:1", "--uncertainty"});
  ASSERT_TRUE(on.ok());
  EXPECT_TRUE(on->uncertainty.on);
  auto pct = Parse({"--server", "h:1", "--uncertainty-threshold", "25"});
  ASSERT_TRUE(pct.ok()) << pct.status().ToString();
  EXPECT_TRUE(pct->uncertainty.on);
  EXPECT_DOUBLE_EQ(pct->uncertainty.threshold_fraction, 0.25);
  for (const char* bad : {"0", "-5", "101", "lots"}) {
    auto refused = Parse({"--server", "h:1", "--uncertainty-threshold", bad});
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_NE(refused.status().message().find("--uncertainty-threshold"), std::string::npos);
  }
}

TEST(ViewerOptionsTest, HelpNeedsNoServer) {
  auto o = Parse({"--help"});
  ASSERT_TRUE(o.ok());
  EXPECT_TRUE(o->help);
}

TEST(ViewerOptionsTest, MalformedValuesAreRejected) {
  for (auto bad : std::vector<std::vector<std::string_view>>{{"--server", "h:1", "--size", "640"},
                                                             {"--server", "h:1", "--size", "0x10"},
                                                             {"--server", "h:1", "--size", "64x"},
                                                             {"--server", "h:1", "--time", "soon"},
                                                             {"--server", "h:1", "--time", "nan"},
                                                             {"--server", "h:1", "--camera", "1,2"},
                                                             {"--server", "h:1", "--camera", "1,2,3,4"},
                                                             {"--server", "h:1", "--look-at", "1,x,3"},
                                                             {"--server", "h:1", "--time"}}) {
    EXPECT_FALSE(Parse(bad).ok()) << bad.back();
  }
}

TEST(ViewerOptionsTest, CameraAtItsTargetIsRejected) {
  EXPECT_FALSE(Parse({"--server", "h:1", "--camera", "1,2,3", "--look-at", "1,2,3"}).ok());
}

TEST(ViewerOptionsTest, SensorMarksDefaultToShownOnlyForFewSensors) {
  auto d = Parse({"--server", "h:1"});
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->sensor_marks, SensorMarks::kAuto);
  EXPECT_TRUE(SensorMarksShown(d->sensor_marks, 130));      // Memorial 615B's instruments
  EXPECT_TRUE(SensorMarksShown(d->sensor_marks, kAutoSensorMarksMax));
  EXPECT_FALSE(SensorMarksShown(d->sensor_marks, 3808));    // the FDS model tunnel's devices
  auto on = Parse({"--server", "h:1", "--sensor-marks", "on"});
  ASSERT_TRUE(on.ok());
  EXPECT_TRUE(SensorMarksShown(on->sensor_marks, 3808));
  auto off = Parse({"--server", "h:1", "--sensor-marks", "off"});
  ASSERT_TRUE(off.ok());
  EXPECT_FALSE(SensorMarksShown(off->sensor_marks, 3));
  auto bad = Parse({"--server", "h:1", "--sensor-marks", "some"});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "--sensor-marks: 'some' is not auto, on or off");
}

TEST(ViewerOptionsTest, EveryRangeErrorIsOneLineNamingTheOptionAndTheRange) {
  struct Case {
    std::vector<std::string_view> args;
    std::string_view names;
  };
  const std::vector<Case> cases = {
      {{"--server", "h:1", "--offscreen", "--size", "640x360", "--click", "700,10"}, "PX from 0 to 640, PY from 0 to 360"},
      {{"--server", "h:1", "--size", "0x10"}, "sides from 1 to 16384"},
      {{"--server", "h:1", "--volume-scale", "9"}, "1, 2, 3 or 4"},
      {{"--server", "h:1", "--uncertainty-threshold", "0"}, "above 0, at most 100"},
      {{"--server", "h:1", "--offscreen", "--panels", "--ui-scale", "9"}, "from 0.5 to 4"},
      {{"--server", "h:1", "--section", "z=1,smoke"}, "temperature, optical_density, extinction, visibility, o2, co, co2"},
  };
  for (const Case& c : cases) {
    auto o = Parse(c.args);
    ASSERT_FALSE(o.ok()) << c.names;
    const std::string m = o.status().message();
    EXPECT_NE(m.find(c.names), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("--", 0), 0u) << "names its option first: " << m;
  }
}

TEST(ViewerOptionsTest, PanelsAreForOffscreenFrames) {
  auto o = Parse({"--server", "h:1", "--offscreen", "--panels", "--ui-scale", "2"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_TRUE(o->panels);
  EXPECT_EQ(o->ui_scale, 2.0f);
  EXPECT_FALSE(Parse({"--server", "h:1", "--panels"}).ok());
}

TEST(ViewerOptionsTest, TheSectionListsEveryFieldTheServerColours) {
  std::vector<std::string_view> names(SectionFieldNames().begin(), SectionFieldNames().end());
  EXPECT_EQ(names, (std::vector<std::string_view>{"temperature", "optical_density", "extinction", "visibility", "o2",
                                                   "co", "co2"}));
  for (std::string_view name : names) EXPECT_TRUE(IsSectionField(name)) << name;
  auto o = Parse({"--server", "h:1", "--section", "x=3,extinction"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->section->field, "extinction");
}

TEST(ViewerOptionsTest, TimeIsKeptWithLead) {
  auto o = Parse({"--server", "h:1", "--session", "s", "--lead", "--time", "600"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_TRUE(o->lead);
  EXPECT_EQ(o->time_s, 600.0);
}

}  // namespace
}  // namespace ts::viewer

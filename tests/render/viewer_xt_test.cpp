// The analysis panels' pictures and files (issue 18) from hand-made server answers, no server, no
// GL: the x–t panel's image, front curves, marks and clicks; a point's history plot; the CSVs; the
// --front value.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <tuple>

#include "history_plot.h"
#include "png_writer.h"
#include "xt_font.h"
#include "xt_option.h"
#include "xt_place.h"
#include "xt_plot.h"

namespace ts::viewer {
namespace {

// A front that leaves the fire at x = 50 m at t = 0: downstream at 1 m/s, back-layering upstream at
// 0.2 m/s; 900 °C behind it, 20 °C ahead, on 11 x 11 points 10 m and 10 s apart.
client::FrontResult MovingFront() {
  client::FrontResult f;
  f.field = "temperature";
  f.unit = "C";
  f.level = 50;
  f.z_m = 7.1;
  f.fire_x_m = 50;
  f.downstream = "+x";
  for (int i = 0; i <= 10; ++i) f.x_m.push_back(10.0 * i), f.times_s.push_back(10.0 * i);
  for (double t : f.times_s) {
    for (double x : f.x_m) f.values.push_back(x >= 50 - 0.2 * t && x <= 50 + t ? 900.0f : 20.0f);
    f.fronts.push_back({t, 50 - 0.2 * t, std::min(100.0, 50 + t)});
  }
  for (double x : f.x_m) {
    std::optional<double> arrival;
    if (x >= 50) arrival = x - 50;
    f.arrivals.push_back({x, arrival});
  }
  f.downstream_speed_m_s = 1.0;
  f.upstream_speed_m_s = 0.2;
  return f;
}

struct Drawn {
  XtLayout layout;
  render::PlotCanvas canvas;
};
Drawn DrawMovingFront(const XtMarks& marks = {}) {
  static const render::BitmapFont font = PanelFont(1);
  const client::FrontResult f = MovingFront();
  const XtLayout layout = LayoutXtPanel(f, 640, 360, font);
  return {layout,
          render::PlotCanvas(MarkXtPanel(DrawXtPanel(f, layout, XtFieldScale(f, std::nullopt), font), layout, marks))};
}

render::Rgba At(const Drawn& d, double x_m, double t_s) {
  return d.canvas.Pixel(static_cast<int>(d.layout.plot.PixelX(x_m)), static_cast<int>(d.layout.plot.PixelY(t_s)));
}

TEST(XtPanelTest, TitleNamesTheFieldTheLevelAndItsUnit) {
  EXPECT_EQ(XtTitle(MovingFront()), "temperature 50 °C front");
  client::FrontResult fed;
  fed.field = "fed", fed.level = 0.3;
  EXPECT_EQ(XtTitle(fed), "fed 0.3 front");
}

TEST(XtPanelTest, HotGasIsRedAndColdAirBlueWithTimeUpward) {
  const Drawn d = DrawMovingFront();
  // At t = 90 s the gas at x = 75 m is behind the front (hot); at t = 10 s it is ahead (cold).
  const render::Rgba hot = At(d, 75, 90), cold = At(d, 75, 10);
  EXPECT_GT(hot.r, 150) << int(hot.r) << "," << int(hot.g) << "," << int(hot.b);
  EXPECT_LT(hot.b, 60);
  EXPECT_GT(cold.b, 150);
  EXPECT_LT(cold.r, 60);
  // Later times are higher up.
  EXPECT_LT(d.layout.plot.PixelY(90), d.layout.plot.PixelY(10));
}

TEST(XtPanelTest, FrontCurvesRunThroughTheFrontsPositions) {
  const client::FrontResult f = MovingFront();
  const Drawn d = DrawMovingFront();
  const auto downstream = FrontCurves(f, d.layout.plot, /*upstream=*/false);
  ASSERT_EQ(downstream.size(), 1u);
  EXPECT_EQ(downstream[0].size(), f.fronts.size());
  EXPECT_NEAR(downstream[0][3].x, d.layout.plot.PixelX(80), 1e-3);  // t = 30 s: 50 + 30 m
  const render::Rgba white = At(d, 80, 30);
  EXPECT_GT(white.r, 200);
  EXPECT_GT(white.g, 200);
  EXPECT_GT(white.b, 200);
  const render::Rgba magenta = At(d, 40, 50);  // upstream: 50 - 0.2 * 50 m
  EXPECT_GT(magenta.r, 200);
  EXPECT_LT(magenta.g, 130);
  EXPECT_GT(magenta.b, 200);
}

TEST(XtPanelTest, AMissingFrontBreaksItsCurve) {
  client::FrontResult f = MovingFront();
  f.fronts[4].upstream_x_m.reset();
  const Drawn d = DrawMovingFront();
  EXPECT_EQ(FrontCurves(f, d.layout.plot, /*upstream=*/true).size(), 2u);
}

TEST(XtPanelTest, PlayheadAndCameraAreMarkedWhereTheyAre) {
  const Drawn plain = DrawMovingFront();
  const Drawn marked = DrawMovingFront({65.0, 25.0});
  // The playhead: yellow across the plot at t = 65 s, away from the curves.
  const render::Rgba playhead = At(marked, 5, 65);
  EXPECT_GT(playhead.r, 200);
  EXPECT_GT(playhead.g, 180);
  EXPECT_LT(playhead.b, 100);
  EXPECT_GT(At(plain, 5, 65).b, 150);  // blue without it
  // The camera at x = 25 m: a dashed cyan line, so somewhere along it the pixel is cyan.
  int cyan = 0;
  for (double t = 1; t < 100; t += 1) {
    const render::Rgba c = At(marked, 25, t);
    if (c.g > 200 && c.b > 200 && c.r < 180) ++cyan;
  }
  EXPECT_GT(cyan, 20);
}

TEST(XtPanelTest, WritesAsAPngOfItsSize) {
  // Left in gtest's temp folder, to be looked at.
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) / "viewer_xt_panel.png";
  ASSERT_TRUE(WritePng(DrawMovingFront({65.0, 25.0}).canvas.image(), out).ok());
  EXPECT_GT(std::filesystem::file_size(out), 1000u);
}

TEST(XtPanelTest, AClickMapsBackToItsXAndTime) {
  const Drawn d = DrawMovingFront();
  const auto pick = PickXt(d.layout, {d.layout.plot.PixelX(62.5), d.layout.plot.PixelY(41)});
  ASSERT_TRUE(pick);
  EXPECT_NEAR(pick->x_m, 62.5, 1e-3);
  EXPECT_NEAR(pick->time_s, 41, 1e-3);
  EXPECT_FALSE(PickXt(d.layout, {2, 2}));  // the title, not the plot
}

TEST(XtPanelTest, PlotLeavesRoomForLabelsInsideThePicture) {
  const Drawn d = DrawMovingFront();
  const PlotBox& b = d.layout.plot.box;
  EXPECT_GT(b.x0, 20);
  EXPECT_GT(b.y0, 20);
  EXPECT_LT(b.y1, 360 - 40);
  EXPECT_LT(d.layout.bar.x1, 640 - 30);
}

client::HistoryResult RisingHistory() {
  client::HistoryResult h;
  h.times_s = {0, 60, 120, 180};
  h.fields = {{"temperature", "C", {20, 100, 300, NAN}},
              {"extinction", "1/m", {0, 0.5f, 1.5f, 2}},
              {"o2", "%", {21, 20, 18, 17}},
              {"fed", "", {0, 0.1f, 0.4f, 0.9f}}};
  return h;
}

TEST(HistoryPlotTest, CurveRisesAndThePlayheadIsMarked) {
  const render::BitmapFont font = PanelFont(1);
  const client::HistoryResult h = RisingHistory();
  const PlotFrame frame = LayoutHistoryPlot(h, 0, 400, 220, font);
  EXPECT_LT(frame.v_lo, 20);
  EXPECT_GT(frame.v_hi, 300);
  const render::PlotCanvas canvas(DrawHistoryPlot(h, 0, {615, 0, 5}, 90.0, 400, 220, font));
  // The line at t = 60 s, 100 °C is orange.
  const render::Rgba line = canvas.Pixel(static_cast<int>(frame.PixelX(60)), static_cast<int>(frame.PixelY(100)));
  EXPECT_GT(line.r, 200);
  EXPECT_GT(line.g, 100);
  EXPECT_LT(line.b, 120);
  // The playhead at 90 s, low in the plot where no curve is.
  const render::Rgba now = canvas.Pixel(static_cast<int>(frame.PixelX(90)), static_cast<int>(frame.PixelY(250)));
  EXPECT_GT(now.r, 200);
  EXPECT_GT(now.g, 180);
  EXPECT_LT(now.b, 100);
  EXPECT_EQ(HistoryValueLabel(h.fields[0]), "temperature, °C");
  ASSERT_TRUE(WritePng(canvas.image(), std::filesystem::path(::testing::TempDir()) / "viewer_history_plot.png").ok());
}

TEST(FrontOptionTest, ReadsFieldLevelAndHeight) {
  auto front = ParseFrontOption("temperature:50,5.4");
  ASSERT_TRUE(front.ok()) << front.status().ToString();
  EXPECT_EQ(front->field, "temperature");
  EXPECT_DOUBLE_EQ(front->level, 50);
  ASSERT_TRUE(front->z_m);
  EXPECT_DOUBLE_EQ(*front->z_m, 5.4);
  auto visibility = ParseFrontOption("visibility:10");
  ASSERT_TRUE(visibility.ok());
  EXPECT_FALSE(visibility->z_m);
  EXPECT_FALSE(ParseFrontOption("heat:50").ok());
  EXPECT_FALSE(ParseFrontOption("temperature").ok());
  EXPECT_FALSE(ParseFrontOption("temperature:hot").ok());
}

TEST(PlotCanvasTest, DecodesUtf8AndDrawsTheDegreeSign) {
  EXPECT_EQ(render::DecodeUtf8("°C"), (std::vector<char32_t>{0xB0, U'C'}));
  const render::BitmapFont font = PanelFont(1);
  EXPECT_TRUE(font.glyphs.contains(0xB0));
  render::PlotCanvas canvas(40, 20, {0, 0, 0, 255});
  canvas.Text(font, {2, 2}, "°C", {255, 255, 255, 255});
  int lit = 0;
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 40; ++x) lit += canvas.Pixel(x, y).r > 128 ? 1 : 0;
  }
  EXPECT_GT(lit, 10);
}

TEST(XtPanelTest, AClickMovesTheCameraAlongTheTunnelOnly) {
  render::Camera camera = render::Camera::LookingAt({560, -2, 2}, {615, 0, 3});
  camera.set_clip(0.2f, 900);
  const render::Camera moved = CameraMovedToX(camera, 300);
  EXPECT_FLOAT_EQ(moved.position().x, 300);
  EXPECT_FLOAT_EQ(moved.position().y, -2);
  EXPECT_FLOAT_EQ(moved.position().z, 2);
  EXPECT_NEAR(glm::length(moved.Forward() - camera.Forward()), 0, 1e-5);
  EXPECT_FLOAT_EQ(moved.far_m(), 900);
}

TEST(AnalysisPlaceTest, PanelsStayInTheMiddleClearOfTheOthers) {
  for (auto [w, h, s] : {std::tuple{800.0f, 450.0f, 1.0f}, {1280, 720, 1}, {1920, 1080, 1}, {3840, 2160, 2}}) {
    const PanelLayout layout = LayoutPanels(w, h, s);
    const AnalysisBoxes boxes = PlaceAnalysisPanels(layout, true, true, s);
    for (const PanelBox& box : {boxes.front, boxes.history}) {
      EXPECT_GT(box.h, 0) << w << "x" << h;
      EXPECT_TRUE(Inside(box, w, h));
      EXPECT_FALSE(Overlaps(box, layout.status));
      EXPECT_FALSE(Overlaps(box, layout.right));
      EXPECT_FALSE(Overlaps(box, layout.timeline));
    }
    EXPECT_FALSE(Overlaps(boxes.front, boxes.history)) << w << "x" << h;
  }
}

}  // namespace
}  // namespace ts::viewer

#include "panel_layout.h"

#include <vector>

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

struct Screen {
  float width, height, scale;
};

constexpr Screen kScreens[] = {{800, 450, 1}, {1280, 720, 1}, {1920, 1080, 1}, {3840, 2160, 1}, {3840, 2160, 2},
                               {800, 450, 2}};

TEST(PanelLayoutTest, NoPanelOverlapsAnotherOrLeavesTheWindow) {
  for (const Screen& s : kScreens) {
    SCOPED_TRACE(std::to_string(s.width) + "x" + std::to_string(s.height) + " at scale " + std::to_string(s.scale));
    const PanelLayout layout = LayoutPanels(s.width, s.height, s.scale);
    // The right column's panels and the F1 list are never shown at once.
    const std::vector<PanelBox> with_panels = {layout.status, layout.timeline, layout.right};
    const std::vector<PanelBox> with_keys = {layout.status, layout.timeline, layout.keys};
    for (const auto& boxes : {with_panels, with_keys}) {
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        EXPECT_TRUE(Inside(boxes[i], s.width, s.height)) << "box " << i;
        EXPECT_GT(boxes[i].w, 0) << "box " << i;
        EXPECT_GT(boxes[i].h, 0) << "box " << i;
        for (std::size_t j = i + 1; j < boxes.size(); ++j) EXPECT_FALSE(Overlaps(boxes[i], boxes[j])) << i << " " << j;
      }
    }
  }
}

TEST(PanelLayoutTest, ThePictureKeepsItsMiddle) {
  for (const Screen& s : kScreens) {
    const PanelLayout layout = LayoutPanels(s.width, s.height, s.scale);
    const float middle = layout.right.x - (layout.status.x + layout.status.w);
    EXPECT_GE(middle, 0.25f * s.width) << s.width << "x" << s.height << " at " << s.scale;
  }
}

TEST(PanelLayoutTest, TheKeyListIsWideEnoughForItsLines) {
  // 60-odd characters of the 13 px font (7 px each) wrap, but no more than into two lines.
  for (const Screen& s : kScreens) {
    const PanelLayout layout = LayoutPanels(s.width, s.height, s.scale);
    EXPECT_GE(layout.keys.w, 0.5f * 60 * 7 * s.scale) << s.width << "x" << s.height << " at " << s.scale;
  }
}

TEST(PanelLayoutTest, StackedPanelsFollowEachOtherInsideTheColumn) {
  const PanelBox column{500, 10, 200, 300};
  const std::vector<float> heights = {120, 0, 80, 90};  // the second not drawn yet
  const auto boxes = StackPanels(column, heights, 8, 19);
  ASSERT_EQ(boxes.size(), 4u);
  EXPECT_EQ(boxes[0].y, 10);
  EXPECT_EQ(boxes[0].h, 300);  // may grow to the bottom
  EXPECT_EQ(boxes[1].y, 10 + 120 + 8);
  // The one not drawn yet takes the rest: no room for the others this frame.
  EXPECT_EQ(boxes[2].h, 0);
  EXPECT_EQ(boxes[3].h, 0);
}

TEST(PanelLayoutTest, PanelsAtTheirDrawnHeightsNeverOverlap) {
  const PanelBox column{600, 8, 240, 350};
  const std::vector<float> heights = {140, 110, 19, 19};
  const auto boxes = StackPanels(column, heights, 8, 19);
  std::vector<PanelBox> drawn;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].h <= 0) continue;
    PanelBox at = boxes[i];
    at.h = std::min(heights[i], boxes[i].h);
    EXPECT_TRUE(Inside(at, 840, 450)) << i;
    EXPECT_LE(at.y + at.h, column.y + column.h) << i;
    drawn.push_back(at);
  }
  EXPECT_EQ(drawn.size(), 4u);
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    for (std::size_t j = i + 1; j < drawn.size(); ++j) EXPECT_FALSE(Overlaps(drawn[i], drawn[j])) << i << " " << j;
  }
}

TEST(PanelLayoutTest, APanelWithoutRoomForItsTitleIsNotDrawn) {
  const PanelBox column{0, 0, 100, 50};
  const auto boxes = StackPanels(column, std::vector<float>{40, 40}, 8, 19);
  EXPECT_EQ(boxes[1].h, 0);  // 2 px left under the first
}

}  // namespace
}  // namespace ts::viewer

#include "compare_hud.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>

#include "difference_panel.h"

namespace ts::viewer {
namespace {

std::string NameLine(char which, const client::ExperimentMetadata& m) {
  return fmt::format("{}  {}{}{}", which, m.name, m.title.empty() ? "" : ": ", m.title);
}

// B's mapping onto A's clock and tunnel, when it is not the plain one.
std::string MappingLine(const CompareClock& clock, const CompareOptions& compare) {
  std::string line;
  if (compare.froude)
    line = fmt::format("Froude: B's times x {:.3g}, lengths x {:.3g}", clock.time_scale,
                       clock.time_scale * clock.time_scale);
  if (clock.time_shift_s != 0) {
    line += fmt::format("{}B later by {:g} s", line.empty() ? "" : "; ", clock.time_shift_s);
  }
  return line;
}

// A label of a few lines in a dark box centred at the top of `box` within [free_left, free_right],
// wrapped at that width. Returns its bottom edge.
float Label(const HalfBox& box, float top, float free_left, float free_right,
            const std::vector<std::pair<std::string, ImU32>>& lines) {
  // Over everything: which half is which must always show (the panels keep clear of it).
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const float left = std::max(static_cast<float>(box.x), free_left);
  const float right = std::max(left + 60, std::min(static_cast<float>(box.x + box.width), free_right));
  const float pad = 6, max_w = right - left - 24;
  float w = 0, h = 0;
  std::vector<ImVec2> sizes;
  for (const auto& [text, colour] : lines) {
    const ImVec2 s = ImGui::CalcTextSize(text.c_str(), nullptr, false, max_w);
    sizes.push_back(s);
    w = std::max(w, s.x), h += s.y + 2;
  }
  const float x = left + 0.5f * (right - left - w);
  const float y = static_cast<float>(box.y) + top;
  draw->AddRectFilled(ImVec2(x - pad, y - pad), ImVec2(x + w + pad, y + h + pad), IM_COL32(10, 12, 16, 200), 4.0f);
  float at = y;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    draw->AddText(nullptr, 0.0f, ImVec2(x, at), lines[i].second, lines[i].first.c_str(), nullptr, max_w);
    at += sizes[i].y + 2;
  }
  return y + h + pad;
}

}  // namespace

void DrawCompareHud(const CompareHudView& v) {
  const ImU32 white = IM_COL32(240, 240, 240, 255), dim = IM_COL32(170, 200, 230, 255),
              warn = IM_COL32(255, 170, 60, 255), bad = IM_COL32(255, 110, 90, 255);
  const CompareClock& clock = *v.clock;
  const double t_b = clock.ShownTimeB(v.t_a_s);
  const float top = v.label_top;
  const float a_bottom = Label(v.boxes.a, top, v.free_left, v.free_right,
                               {{NameLine('A', *v.a), white}, {SinceIgnitionLine(v.t_a_s, v.a->ignition_s), white}});
  std::vector<std::pair<std::string, ImU32>> b_lines = {{NameLine('B', *v.b), white},
                                                        {SinceIgnitionLine(t_b, v.b->ignition_s), white}};
  if (const std::string mapping = MappingLine(clock, *v.compare); !mapping.empty()) b_lines.push_back({mapping, dim});
  if (const std::string note = clock.OutsideNote(v.t_a_s); !note.empty()) {
    b_lines.push_back({note + ": its " + (clock.TimeB(v.t_a_s) < clock.start_b_s ? "first" : "last") + " frame", warn});
  }
  if (!v.error.empty()) b_lines.push_back({"B: " + v.error, bad});
  const float b_bottom = Label(v.boxes.b, top, v.free_left, v.free_right, b_lines);
  // The seam between the halves.
  ImDrawList* draw = ImGui::GetBackgroundDrawList();  // under the panels
  const ImVec2 from(static_cast<float>(v.boxes.b.x), static_cast<float>(v.boxes.b.y));
  const ImVec2 to = v.compare->split == CompareSplit::kSide
                        ? ImVec2(from.x, from.y + static_cast<float>(v.boxes.b.height))
                        : ImVec2(from.x + static_cast<float>(v.boxes.b.width), from.y);
  draw->AddLine(from, to, IM_COL32(0, 0, 0, 255), 3.0f);
  draw->AddLine(from, to, IM_COL32(200, 200, 200, 255), 1.0f);
  if (v.difference_on) {
    DifferencePanelView panel;
    panel.section = v.section;
    panel.answer = v.difference;
    panel.since_ignition_s = clock.SinceIgnitionA(v.t_a_s);
    panel.width = v.width;
    panel.bottom = v.difference_bottom;
    panel.ui_scale = v.ui_scale;
    panel.movable = v.movable;
    // Under the labels: stacked, B's is in the middle of the picture.
    panel.max_height = v.difference_bottom - std::max(a_bottom, b_bottom) - 8;
    DrawDifferencePanel(panel);
  }
}

}  // namespace ts::viewer

#include "difference_panel.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "difference_scale.h"
#include "ts/render/colour_map.h"

namespace ts::viewer {
namespace {

ImU32 Colour(const glm::vec3& c) {
  const glm::vec3 b = glm::clamp(c, 0.0f, 1.0f) * 255.0f;
  return IM_COL32(static_cast<int>(b.r), static_cast<int>(b.g), static_cast<int>(b.b), 255);
}

// The Greek capital delta, drawn: Dear ImGui's default font has Latin-1 only.
float Delta(ImDrawList* draw, ImVec2 at, float size, ImU32 colour) {
  const float w = 0.8f * size;
  draw->AddTriangle(ImVec2(at.x + 0.5f * w, at.y + 0.1f * size), ImVec2(at.x, at.y + 0.9f * size),
                    ImVec2(at.x + w, at.y + 0.9f * size), colour, 1.3f);
  return w + 2;
}

// Round metres along one free axis, under (horizontal) or beside (vertical) the map.
void AxisTicks(ImDrawList* draw, ImVec2 at, float length, bool horizontal, double lo, double hi, char axis) {
  const ImU32 colour = IM_COL32(220, 220, 220, 255);
  const std::vector<float> ticks =
      render::NiceTicks(static_cast<float>(lo), static_cast<float>(hi), horizontal ? 6 : 3);
  for (float t : ticks) {
    const float f = hi > lo ? static_cast<float>((t - lo) / (hi - lo)) : 0.0f;
    const std::string label = fmt::format("{:g}", static_cast<double>(t));
    if (horizontal) {
      const float x = at.x + f * length;
      draw->AddLine(ImVec2(x, at.y), ImVec2(x, at.y + 4), colour);
      const float w = ImGui::CalcTextSize(label.c_str()).x;
      draw->AddText(ImVec2(std::clamp(x - 0.5f * w, at.x - 10, at.x + length - w + 10), at.y + 5), colour,
                    label.c_str());
    } else {
      const float y = at.y + (1 - f) * length;  // up the map
      draw->AddLine(ImVec2(at.x - 4, y), ImVec2(at.x, y), colour);
      const ImVec2 s = ImGui::CalcTextSize(label.c_str());
      draw->AddText(ImVec2(at.x - 6 - s.x, y - 0.5f * s.y), colour, label.c_str());
    }
  }
  const std::string name = fmt::format("{} (m)", axis);
  if (horizontal) {
    draw->AddText(ImVec2(at.x + length + 12, at.y + 5), colour, name.c_str());
  } else {
    draw->AddText(ImVec2(at.x - 6 - ImGui::CalcTextSize(name.c_str()).x, at.y - ImGui::GetTextLineHeight() - 2), colour,
                  name.c_str());
  }
}

void DrawMap(const DifferencePlane& plane, double limit, ImVec2 at, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float cw = size.x / static_cast<float>(plane.nu), ch = size.y / static_cast<float>(plane.nv);
  for (int v = 0; v < plane.nv; ++v) {
    for (int u = 0; u < plane.nu; ++u) {
      const float value =
          plane.values[static_cast<std::size_t>(v) * static_cast<std::size_t>(plane.nu) + static_cast<std::size_t>(u)];
      const float x = at.x + cw * static_cast<float>(u), y = at.y + size.y - ch * static_cast<float>(v + 1);  // v up
      draw->AddRectFilled(ImVec2(x, y), ImVec2(x + cw + 0.5f, y + ch + 0.5f),
                          Colour(DivergingColour(static_cast<float>(value / limit))));
    }
  }
  draw->AddRect(at, ImVec2(at.x + size.x, at.y + size.y), IM_COL32(200, 200, 200, 255));
  const double u1 = plane.u0_m + plane.du_m * (plane.nu - 1), v1 = plane.v0_m + plane.dv_m * (plane.nv - 1);
  AxisTicks(draw, ImVec2(at.x, at.y + size.y), size.x, true, plane.u0_m, u1, plane.u_axis);
  AxisTicks(draw, at, size.y, false, plane.v0_m, v1, plane.v_axis);
}

void DrawScaleBar(const DifferenceLabel& label, double limit, float width, float ui_scale) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 white = IM_COL32(240, 240, 240, 255);
  ImVec2 at = ImGui::GetCursorScreenPos();
  const float line = ImGui::GetTextLineHeight();
  float x = at.x + Delta(draw, at, line, white);
  const std::string title =
      fmt::format("{}, {}   A - B: red where A is higher, blue where B is", label.symbol, label.unit);
  draw->AddText(ImVec2(x, at.y), white, title.c_str());
  ImGui::Dummy(ImVec2(width, line + 2));
  at = ImGui::GetCursorScreenPos();
  const float h = 12 * ui_scale;
  constexpr int kSwatches = 48;
  for (int i = 0; i < kSwatches; ++i) {
    const float t0 = static_cast<float>(i) / kSwatches, t1 = static_cast<float>(i + 1) / kSwatches;
    draw->AddRectFilled(ImVec2(at.x + t0 * width, at.y), ImVec2(at.x + t1 * width + 0.5f, at.y + h),
                        Colour(DivergingColour(2 * (t0 + t1) / 2 - 1)));
  }
  for (double tick : DifferenceTicks(limit)) {
    const float px = at.x + static_cast<float>((tick / limit + 1) / 2) * width;
    draw->AddLine(ImVec2(px, at.y + h), ImVec2(px, at.y + h + 4), white);
    const std::string text = TickText(tick);
    const float w = ImGui::CalcTextSize(text.c_str()).x;
    draw->AddText(ImVec2(std::clamp(px - 0.5f * w, at.x, at.x + width - w), at.y + h + 5), white, text.c_str());
  }
  ImGui::Dummy(ImVec2(width, h + 5 + ImGui::GetTextLineHeightWithSpacing()));
}

}  // namespace

void DrawDifferencePanel(const DifferencePanelView& v) {
  const float s = v.ui_scale;
  const float width = std::min(0.62f * static_cast<float>(v.width), 760 * s);
  const bool across = v.section && v.section->axis == 0;  // an x plane: a tunnel's cross-section, drawn to scale
  // The panel's rest (title bar, two lines, axes, scale bar) is about 175 px at scale 1.
  const float map_h = std::clamp(v.max_height - 175 * s, 60 * s, (across ? 150 : 90) * s);
  // Anchored at its bottom centre, as tall as its content.
  ImGui::SetNextWindowPos(ImVec2(0.5f * static_cast<float>(v.width), v.bottom),
                          v.movable ? ImGuiCond_FirstUseEver : ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, 1e6f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  ImGui::Begin("difference A - B (computed by the server)", nullptr,
               ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoScrollbar |
                   ImGuiWindowFlags_NoFocusOnAppearing |
                   (v.movable ? ImGuiWindowFlags_None : ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse));
  ImGui::PushTextWrapPos(width - 2 * ImGui::GetStyle().WindowPadding.x);
  if (!v.section) {
    ImGui::TextUnformatted("choose a cross-section (panel or --section): the difference is taken on its plane");
  } else if (!v.answer) {
    ImGui::TextUnformatted("asking the server for the difference ...");
  } else if (!v.answer->status.ok()) {
    ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "difference: %s", v.answer->status.message().c_str());
  } else {
    const auto& r = v.answer->result;
    auto plane = ToDifferencePlane(r, v.answer->request.axis);
    if (!plane.ok()) {
      ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "difference: %s", plane.status().message().c_str());
    } else {
      const DifferenceLabel label = LabelOf(r.field, r.unit);
      const double limit = DifferenceLimit(r.max_abs_difference);
      ImGui::Text("%s on the plane %c = %.2f m at %.1f s since ignition (A at t = %.1f s, B at t = %.1f s)",
                  r.field.c_str(), v.answer->request.axis, v.answer->request.position_m,
                  v.answer->request.since_ignition_s, r.time_a_s, r.time_b_s);
      ImGui::Text("largest |A - B| %.3g %s; scale \u00b1%g %s%s", r.max_abs_difference, label.unit.c_str(), limit,
                  label.unit.c_str(), across ? "" : "; the plane stretched to fit (axes in metres)");
      const float left = 46 * s, right = 40 * s;
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const float extent =
          static_cast<float>(plane->du_m * plane->nu) / static_cast<float>(std::max(1e-9, plane->dv_m * plane->nv));
      const float map_w = across ? std::min(width - left - right, map_h * extent) : width - left - right - 20 * s;
      DrawMap(*plane, limit, ImVec2(at.x + left, at.y + 14 * s), ImVec2(map_w, map_h));
      ImGui::Dummy(ImVec2(width - 2 * ImGui::GetStyle().WindowPadding.x, map_h + 14 * s + 22 * s));
      ImGui::SetCursorScreenPos(ImVec2(at.x + left, ImGui::GetCursorScreenPos().y));
      DrawScaleBar(label, limit, std::min(360 * s, width - left - right), s);
    }
  }
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace ts::viewer

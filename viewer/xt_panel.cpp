#include "xt_panel.h"

#include <fmt/format.h>
#include <imgui.h>

#include <cmath>
#include <cstdint>

#include "panel_place.h"
#include "window_capture.h"
#include "xt_font.h"
#include "xt_save.h"

namespace ts::viewer {
namespace {

constexpr const char* kTitle = "smoke front (x-t)";

}  // namespace

XtPanel::XtPanel(AnalysisWorker& worker, std::string experiment, double ignition_s,
                 const std::optional<FrontOption>& shown, std::optional<std::pair<double, double>> temperature_range,
                 float ui_scale)
    : worker_(worker),
      experiment_(std::move(experiment)),
      ignition_s_(ignition_s),
      temperature_range_(std::move(temperature_range)),
      font_(PanelFont(ui_scale)),
      option_(shown.value_or(FrontOption{})) {
  if (shown) Toggle();
}

void XtPanel::Toggle() {
  open_ = !open_;
  if (open_ && asked_ == 0) Ask();
}

void XtPanel::Ask() { asked_ = worker_.AskFront(FrontRequestOf(experiment_, option_)); }

Status XtPanel::Save() {
  if (!drawn_ || marked_.rgba.empty()) return Status::Unavailable("no front to save yet");
  const std::filesystem::path prefix =
      NextFreePrefix(kWindowOutputFolder, "front-" + experiment_ + "-" + option_.field, ".png");
  TS_RETURN_IF_ERROR(SaveFront(prefix, drawn_->result, ignition_s_, marked_));
  note_ = "saved " + prefix.string() + ".png, .csv, -arrivals.csv";
  return Status::Ok();
}

Status XtPanel::Refresh(const FrontAnswer& answer, int width, int height, const XtMarks& marks) {
  const bool new_picture = drawn_.get() != &answer || layout_.width != width || layout_.height != height;
  if (new_picture) {
    layout_ = LayoutXtPanel(answer.result, width, height, font_);
    base_ = DrawXtPanel(answer.result, layout_, XtFieldScale(answer.result, temperature_range_), font_);
  }
  const std::pair<int, int> px{
      marks.time_s ? static_cast<int>(std::lround(layout_.plot.PixelY(*marks.time_s))) : -1,
      marks.camera_x_m ? static_cast<int>(std::lround(layout_.plot.PixelX(*marks.camera_x_m))) : -1};
  if (!new_picture && px == marks_px_) return Status::Ok();
  marks_px_ = px;
  marked_ = MarkXtPanel(base_, layout_, marks);
  return texture_.Upload(marked_);
}

XtActions XtPanel::Draw(const PanelBox& box, double time_s, double camera_x_m) {
  XtActions actions;
  if (!open_ || box.h <= 0 || box.w <= 0) return actions;
  PlaceNextPanelExactly(box);
  ImGui::Begin(kTitle, &open_,
               ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoCollapse);
  // The question: field, level and height (blank: the server's line under the ceiling).
  const auto& names = HistoryFieldNames();
  ImGui::PushItemWidth(8 * ImGui::GetFontSize());
  if (ImGui::BeginCombo("##field", option_.field.c_str())) {
    for (const std::string& name : names) {
      if (ImGui::Selectable(name.c_str(), name == option_.field)) option_.field = name;
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::InputDouble("level", &option_.level, 0, 0, "%g");
  ImGui::PopItemWidth();
  ImGui::SameLine();
  if (ImGui::Button("ask")) Ask();
  ImGui::SameLine();
  if (ImGui::Button("save PNG + CSV")) {
    if (Status s = Save(); !s.ok()) note_ = s.message();
  }
  const std::shared_ptr<const FrontAnswer> answer = worker_.front();
  const bool pending = !answer || answer->serial < asked_;
  if (!note_.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", note_.c_str());
  }
  if (pending) ImGui::TextDisabled("asking the server for the front...");
  if (answer && !answer->status.ok()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "front: %s", answer->status.message().c_str());
  } else if (answer) {
    const ImVec2 room = ImGui::GetContentRegionAvail();
    const int w = static_cast<int>(room.x), h = static_cast<int>(room.y);
    if (w > 16 && h > 16) {
      if (Status s = Refresh(*answer, w, h, {time_s, camera_x_m}); !s.ok()) note_ = s.message();
      drawn_ = answer;
      const ImVec2 at = ImGui::GetCursorScreenPos();
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_.name())),
                   ImVec2(static_cast<float>(texture_.width()), static_cast<float>(texture_.height())));
      if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
        const ImVec2 mouse = ImGui::GetMousePos();
        if (auto pick = PickXt(layout_, {mouse.x - at.x, mouse.y - at.y})) {
          actions.seek_s = pick->time_s;
          actions.camera_x_m = pick->x_m;
        }
      }
    }
  }
  ImGui::End();
  return actions;
}

}  // namespace ts::viewer

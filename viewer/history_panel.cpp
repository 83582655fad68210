#include "history_panel.h"

#include <imgui.h>

#include <cmath>
#include <cstdint>

#include "history_plot.h"
#include "panel_place.h"
#include "png_writer.h"
#include "window_capture.h"
#include "xt_font.h"
#include "xt_option.h"
#include "xt_save.h"

namespace ts::viewer {

HistoryPanel::HistoryPanel(AnalysisWorker& worker, std::string experiment, double ignition_s, float ui_scale)
    : worker_(worker), experiment_(std::move(experiment)), ignition_s_(ignition_s), font_(PanelFont(ui_scale)) {}

void HistoryPanel::AskAt(const std::array<double, 3>& point_m) {
  asked_ = worker_.AskHistory(HistoryRequestAt(experiment_, point_m));
  open_ = true;
}

Status HistoryPanel::Save() {
  if (!drawn_ || picture_.rgba.empty()) return Status::Unavailable("no history to save yet");
  const std::filesystem::path prefix = NextFreePrefix(kWindowOutputFolder, "history-" + experiment_, ".csv");
  TS_RETURN_IF_ERROR(SaveHistoryCsv(WithSuffix(prefix, ".csv"), drawn_->result, ignition_s_));
  TS_RETURN_IF_ERROR(WritePng(picture_, WithSuffix(prefix, ".png")));
  note_ = "saved " + prefix.string() + ".csv, .png";
  return Status::Ok();
}

void HistoryPanel::Draw(const PanelBox& box, double time_s) {
  if (!open_ || box.h <= 0 || box.w <= 0) return;
  PlaceNextPanelExactly(box);
  ImGui::Begin("point history", &open_,
               ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoCollapse);
  const std::shared_ptr<const HistoryAnswer> answer = worker_.history();
  if (asked_ == 0) {
    ImGui::TextDisabled("click a point in the tunnel to plot its history");
  } else if (!answer || answer->serial < asked_) {
    ImGui::TextDisabled("asking the server for the point's history...");
  }
  if (answer && !answer->status.ok()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "history: %s", answer->status.message().c_str());
  } else if (answer && !answer->result.fields.empty()) {
    const auto& fields = answer->result.fields;
    if (field_ >= fields.size()) field_ = 0;
    ImGui::PushItemWidth(10 * ImGui::GetFontSize());
    if (ImGui::BeginCombo("field", fields[field_].name.c_str())) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (ImGui::Selectable(fields[i].name.c_str(), i == field_)) field_ = i;
      }
      ImGui::EndCombo();
    }
    ImGui::PopItemWidth();
    ImGui::SameLine();
    if (ImGui::Button("save CSV + PNG")) {
      if (Status s = Save(); !s.ok()) note_ = s.message();
    }
    if (!note_.empty()) {
      ImGui::SameLine();
      ImGui::TextDisabled("%s", note_.c_str());
    }
    const ImVec2 room = ImGui::GetContentRegionAvail();
    const int w = static_cast<int>(room.x), h = static_cast<int>(room.y);
    if (w > 16 && h > 16) {
      const std::array<double, 3> point =
          answer->request.points.empty() ? std::array<double, 3>{} : answer->request.points[0];
      const PlotFrame frame = LayoutHistoryPlot(answer->result, field_, w, h, font_);
      const int time_px = static_cast<int>(std::lround(frame.PixelX(time_s)));
      if (drawn_ != answer || drawn_field_ != field_ || drawn_w_ != w || drawn_h_ != h || drawn_time_px_ != time_px) {
        picture_ = DrawHistoryPlot(answer->result, field_, point, time_s, w, h, font_);
        if (Status s = texture_.Upload(picture_); !s.ok()) note_ = s.message();
        drawn_ = answer, drawn_field_ = field_, drawn_w_ = w, drawn_h_ = h, drawn_time_px_ = time_px;
      }
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_.name())),
                   ImVec2(static_cast<float>(texture_.width()), static_cast<float>(texture_.height())));
    }
  }
  ImGui::End();
}

}  // namespace ts::viewer

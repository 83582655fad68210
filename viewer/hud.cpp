#include "hud.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string_view>
#include <vector>

#include "calibration_text.h"
#include "live_hud.h"
#include "panel_place.h"
#include "playback.h"
#include "readout_text.h"
#include "scale_text.h"

namespace ts::viewer {
namespace {

constexpr ImGuiWindowFlags kPanel =
    ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;

// Where a point lands on the screen, or nullopt behind the camera.
std::optional<ImVec2> ToScreen(const HudView& v, const std::array<double, 3>& p) {
  const glm::vec4 clip = v.view_projection * glm::vec4(p[0], p[1], p[2], 1.0);
  if (clip.w <= 1e-3f) return std::nullopt;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return ImVec2((ndc.x * 0.5f + 0.5f) * static_cast<float>(v.width), (0.5f - ndc.y * 0.5f) * static_cast<float>(v.height));
}

// The ray of the last click, from half a metre ahead of where it started (the start itself is the
// eye, which projects nowhere useful) to its end, with the end marked.
void DrawRay(const HudView& v) {
  if (!v.visibility || !v.visibility->status.ok()) return;
  const auto& request = v.visibility->request;
  const auto& end = v.visibility->result.end_m;
  std::array<double, 3> start{};
  for (int i = 0; i < 3; ++i) start[i] = request.from_m[i] + 0.5 * request.direction[i];
  auto a = ToScreen(v, start);
  auto b = ToScreen(v, end);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImU32 colour = IM_COL32(255, 220, 60, 255);
  if (a && b) draw->AddLine(*a, *b, colour, 2.0f);
  if (b) {
    draw->AddCircle(*b, 7.0f, colour, 16, 2.0f);
    draw->AddText(ImVec2(b->x + 9, b->y - 7), colour,
                  fmt::format("{:.1f} m", v.visibility->result.distance_m).c_str());
  }
}

void StatusPanel(const HudView& v) {
  PlaceNextPanel(v.layout.status, Align::kLeft);
  ImGui::Begin("tunnelsight", nullptr, kPanel);
  // Long lines (titles, calibrations) wrap at the column's width instead of widening the panel.
  ImGui::PushTextWrapPos(v.layout.status.w - 2 * ImGui::GetStyle().WindowPadding.x);
  const auto& m = *v.metadata;
  if (!v.option_error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", v.option_error.c_str());
  ImGui::TextUnformatted(m.title.empty() ? m.name.c_str() : m.title.c_str());
  if (const std::string scale = ScaleLine(m); !scale.empty()) ImGui::TextUnformatted(scale.c_str());
  ImGui::TextUnformatted(TunnelLine(m).c_str());
  ImGui::TextUnformatted(TimeLine(m, v.time_s).c_str());
  ImGui::TextUnformatted(IgnitionLine(m, v.time_s).c_str());
  if (const std::string heat = HeatReleaseLine(m, v.time_s); !heat.empty()) ImGui::TextUnformatted(heat.c_str());
  // Riding the live edge, the clock's own playing or pausing does not move the time shown.
  const char* motion = v.playback.playing ? "playing" : "paused";
  if (v.playback.live) motion = "riding the live edge";
  ImGui::Text("speed %+.2gx  %s%s", v.playback.speed, motion, v.playback.loop ? ", looping" : "");
  if (v.live) LiveStatusLine(*v.live);
  ImGui::Text("frame %.1f ms (%.0f fps)", v.frame_ms, v.frame_ms > 0 ? 1000.0 / v.frame_ms : 0.0);
  ImGui::TextUnformatted(CameraLine(m, v.camera_m).c_str());
  if (!v.view_label.empty()) ImGui::TextUnformatted(v.view_label.c_str());
  for (const std::string& line : CalibrationLines(m)) ImGui::TextUnformatted(line.c_str());
  ImGui::Separator();
  if (!v.visibility) {
    ImGui::TextUnformatted("visibility: click in the scene");
  } else if (!v.visibility->status.ok()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "visibility: %s", v.visibility->status.message().c_str());
  } else {
    const auto& r = v.visibility->result;
    // A model's answer is in full-scale metres (physics.md "Scale"); its own lengths in model metres.
    const int decimals = r.full_scale ? 1 : LengthDecimals(m);
    ImGui::Text("visibility %.*f m (%s) at t = %.1f s%s", decimals, r.distance_m, r.reason.c_str(),
                v.visibility->request.time_s, r.full_scale ? ", full-scale metres" : "");
    const auto& p = v.visibility->probe_point_m;
    const int d = LengthDecimals(m);
    if (!v.visibility->probe_status.ok()) {
      ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "at the click: %s", v.visibility->probe_status.message().c_str());
    } else if (v.visibility->probe) {
      ImGui::Text("at x %.*f  y %.*f  z %.*f m:", d, p[0], d, p[1], d, p[2]);
      for (const std::string& line : ProbeLines(*v.visibility->probe, v.uncertainty.on)) {
        ImGui::Text("  %s", line.c_str());
      }
    }
  }
  if (!v.dose) {
    ImGui::Text("walk dose: %zu waypoints, waiting for time to run", v.walk_waypoints);
  } else if (!v.dose->status.ok()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "walk dose: %s", v.dose->status.message().c_str());
  } else {
    const DoseView dose{v.dose->waypoints, v.dose->totals, v.dose->fed_1, v.dose->band};
    for (const std::string& line : DoseLines(dose)) ImGui::TextUnformatted(line.c_str());
  }
  if (v.recording) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "recording");
  if (!v.capture_note.empty()) ImGui::TextUnformatted(v.capture_note.c_str());
  if (!v.has_keyframes) ImGui::TextUnformatted("loading keyframes ...");
  if (!v.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", v.error.c_str());
  if (!v.session_note.empty()) ImGui::TextColored(ImVec4(0.5f, 0.8f, 1, 1), "%s", v.session_note.c_str());
  ImGui::TextDisabled("F1: keys");
  ImGui::PopTextWrapPos();
  ImGui::End();
}

void Timeline(const HudView& v, HudActions& actions) {
  const auto& m = *v.metadata;
  PlaceNextPanelExactly(v.layout.timeline);
  ImGui::Begin("timeline", nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                        ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
  if (v.timeline_locked) {
    ImGui::TextUnformatted("the session's time: its lead drives it");
    ImGui::BeginDisabled();
  }
  const double speed = v.playback.speed;
  if (ImGui::Button("rewind")) {
    actions.commands.push_back(client::PlaybackCommand::Speed(-std::abs(speed)));
    actions.commands.push_back(client::PlaybackCommand::Play());
    actions.moved_time = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("|<")) {
    actions.commands.push_back(client::PlaybackCommand::Step(-1));
    actions.moved_time = true;
  }
  ImGui::SameLine();
  if (ImGui::Button(v.playback.playing ? "pause" : "play")) {
    actions.commands.push_back(v.playback.playing ? client::PlaybackCommand::Pause() : client::PlaybackCommand::Play());
  }
  ImGui::SameLine();
  if (ImGui::Button(">|")) {
    actions.commands.push_back(client::PlaybackCommand::Step(1));
    actions.moved_time = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("slower")) actions.commands.push_back(client::PlaybackCommand::Speed(StepSpeed(speed, -1)));
  ImGui::SameLine();
  if (ImGui::Button("faster")) actions.commands.push_back(client::PlaybackCommand::Speed(StepSpeed(speed, 1)));
  ImGui::SameLine();
  if (ImGui::Button("real time")) actions.commands.push_back(client::PlaybackCommand::RealTime());
  ImGui::SameLine();
  bool loop = v.playback.loop;
  if (ImGui::Checkbox("loop", &loop)) actions.commands.push_back(client::PlaybackCommand::Loop(loop));
  ImGui::SameLine();
  ImGui::Text("%+.2gx", speed);
  if (v.live) {
    ImGui::SameLine();
    if (LiveButton(*v.live)) {
      actions.commands.push_back(client::PlaybackCommand::GoLive());
      actions.moved_time = true;
    }
  }

  static float seek = 0;  // the slider's own value while dragged; follows the clock otherwise
  if (!ImGui::IsAnyItemActive()) seek = static_cast<float>(v.time_s);
  // A live record grows: the clock's end is the newest data's.
  const double end_s = v.live ? std::max(m.end_time_s, v.playback.end_s) : m.end_time_s;
  ImGui::SetNextItemWidth(-1);  // the strip's width
  ImGui::SliderFloat("##seek", &seek, static_cast<float>(m.start_time_s), static_cast<float>(end_s), "%.1f s");
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    actions.commands.push_back(client::PlaybackCommand::Seek(seek));
    actions.moved_time = true;
  }
  if (v.timeline_locked) {
    ImGui::EndDisabled();
    actions.commands.clear();
    actions.moved_time = false;
  }
  ImGui::End();
}

// The server is away: said across the top of the picture, which stays as it last was.
void LostBanner(const HudView& v) {
  if (v.lost_note.empty()) return;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImVec2 size = ImGui::CalcTextSize(v.lost_note.c_str());
  const float x = std::max(10.0f, 0.5f * (static_cast<float>(v.width) - size.x));
  draw->AddRectFilled(ImVec2(x - 12, 40), ImVec2(x + size.x + 12, 48 + size.y + 8), IM_COL32(150, 20, 20, 230), 4.0f);
  draw->AddText(ImVec2(x, 48), IM_COL32(255, 255, 255, 255), v.lost_note.c_str());
}

// The bar as swatches with round tick values under it, the title (field and unit) above.
void DrawColourBar(const render::ColourBar& bar, float ui_scale) {
  ImGui::TextUnformatted(bar.title.c_str());
  const float kWidth = std::min(260 * ui_scale, ImGui::GetContentRegionAvail().x), kHeight = 14 * ui_scale;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const auto n = static_cast<float>(std::max<std::size_t>(bar.swatches.size(), 1));
  for (std::size_t i = 0; i < bar.swatches.size(); ++i) {
    const glm::vec3 c = glm::clamp(bar.swatches[i], 0.0f, 1.0f) * 255.0f;
    const float x0 = at.x + kWidth * static_cast<float>(i) / n, x1 = at.x + kWidth * static_cast<float>(i + 1) / n;
    draw->AddRectFilled(ImVec2(x0, at.y), ImVec2(x1, at.y + kHeight),
                        IM_COL32(static_cast<int>(c.r), static_cast<int>(c.g), static_cast<int>(c.b), 255));
  }
  for (const auto& tick : bar.ticks) {
    const float x = at.x + kWidth * tick.position;
    draw->AddLine(ImVec2(x, at.y + kHeight), ImVec2(x, at.y + kHeight + 4), IM_COL32(255, 255, 255, 255));
    // Centred under its tick, but kept inside the bar's width: the first and last are not clipped.
    const float w = ImGui::CalcTextSize(tick.label.c_str()).x;
    const float left = std::clamp(x - 0.5f * w, at.x, std::max(at.x, at.x + kWidth - w));
    draw->AddText(ImVec2(left, at.y + kHeight + 5), IM_COL32(255, 255, 255, 255), tick.label.c_str());
  }
  ImGui::Dummy(ImVec2(kWidth, kHeight + 5 + ImGui::GetTextLineHeightWithSpacing()));
}

void SectionPanel(const HudView& v, HudActions& actions) {
  static const char* kPlanes[] = {"none", "x = const (across)", "y = const (along, vertical)", "z = const (level)"};
  // Every field the server can colour a section by (options.h), in the command line's order.
  const std::span<const std::string_view> names = SectionFieldNames();
  std::vector<const char*> fields;
  for (std::string_view name : names) fields.push_back(name.data());  // literals: NUL-terminated
  if (v.section_box.h <= 0) return;
  PlaceNextPanel(v.section_box, Align::kRight);
  ImGui::Begin("cross-section", nullptr, kPanel);
  ImGui::PushItemWidth(0.5f * v.section_box.w);  // the labels stay inside the column
  SectionOption s = v.section.value_or(SectionOption{});
  int plane = v.section ? s.axis + 1 : 0;
  int field = 0;
  for (int i = 0; i < static_cast<int>(fields.size()); ++i) {
    if (s.field == fields[static_cast<std::size_t>(i)]) field = i;
  }
  bool changed = ImGui::Combo("plane", &plane, kPlanes, 4);
  changed = ImGui::Combo("field", &field, fields.data(), static_cast<int>(fields.size())) || changed;
  if (plane > 0) {
    const auto& size = v.metadata->tunnel_size_m;  // length, width, height
    const int axis = plane - 1;
    const float lo = axis == 1 ? static_cast<float>(-size[1] / 2) : 0.0f;
    const float hi = axis == 0 ? static_cast<float>(size[0]) : axis == 1 ? static_cast<float>(size[1] / 2)
                                                                        : static_cast<float>(size[2]);
    float position = static_cast<float>(std::clamp(s.position_m, static_cast<double>(lo), static_cast<double>(hi)));
    // ImGui's slider takes a printf format: "%.2f" for two decimals.
    const std::string format = fmt::format("%.{}f", LengthDecimals(*v.metadata));
    if (ImGui::SliderFloat("position (m)", &position, lo, hi, format.c_str())) changed = true;
    s.position_m = position;
  }
  UncertaintyOption u = v.uncertainty;
  bool uncertainty_changed = ImGui::Checkbox("uncertainty (U)", &u.on);
  if (u.on) {
    float percent = static_cast<float>(100.0 * u.threshold_fraction);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(140 * v.ui_scale);
    if (ImGui::SliderFloat("threshold", &percent, 1.0f, 50.0f, "%.0f %% of range")) {
      u.threshold_fraction = percent / 100.0;
      uncertainty_changed = true;
    }
  }
  if (uncertainty_changed) actions.uncertainty = u;
  if (changed) {
    if (plane == 0) {
      actions.section = std::optional<SectionOption>();
    } else {
      s.axis = plane - 1;
      s.field = fields[static_cast<std::size_t>(field)];
      actions.section = std::optional<SectionOption>(s);
    }
  }
  if (v.colour_bar) DrawColourBar(*v.colour_bar, v.ui_scale);
  if (v.colour_bar && !v.hatch_legend.empty()) ImGui::TextUnformatted(v.hatch_legend.c_str());
  ImGui::PopItemWidth();
  ImGui::End();
}

// Over the middle and the right column (whose panels give way while it is shown); the lines wrap
// at its width and it scrolls when the window is too short for them.
void KeysPanel(const HudView& v) {
  PlaceNextPanelExactly(v.layout.keys);
  ImGui::Begin("keys (F1 closes)", nullptr,
               ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing);
  for (const std::string& line : KeyList()) ImGui::TextWrapped("%s", line.c_str());
  ImGui::End();
}

}  // namespace

const std::vector<std::string>& KeyList() {
  static const std::vector<std::string> keys = {
      "Up / W, Down / S      walk forward, back (Shift: run)",
      "Left, Right           turn",
      "A, D                  step left, right",
      "right mouse drag      look around",
      "PageUp / E, PageDown / Q   rise, sink",
      "left click            visibility in that direction",
      "Space                 play / pause",
      "+ / -                 faster / slower",
      "Backspace             reverse the direction of play",
      ", / .                 step one keyframe back / on",
      "L                     loop on / off",
      "T                     real time (1 s = 1 s)",
      "End                   a live experiment: ride its newest data (--live); other playback keys leave it",
      "F12                   screenshot (var/screenshot-NNNN.png)",
      "R                     start / stop recording (--record, default var/record.mp4)",
      "Ctrl+1 .. Ctrl+9      save the viewpoint (camera and time) in that slot",
      "1 .. 9                go to that saved viewpoint",
      "K                     add the camera and time to the tour being flown",
      "J                     write that tour (var/tour-<experiment>.json, as --tour reads)",
      "M                     distance markers every metre (--markers)",
      "N                     sensor marks on / off (--sensor-marks; off by default above 300 sensors)",
      "V                     analysis view: smoke thinned, section over it (--analysis)",
      "U                     uncertainty: hatch the section where the error estimate is large,",
      "                      grey beyond 3x (--uncertainty); clicks show \"± error\"",
      "X                     the smoke front's x-t panel (--front); a click in it seeks and moves the camera",
      "H                     the history of the point the last click probed (any field; saved as CSV)",
      "G                     with --compare: side by side / stacked (--split)",
      "Ctrl+D                with --compare: the A - B difference section (--difference)",
      "F1                    this list",
      "Esc                   quit",
  };
  return keys;
}

HudActions DrawHud(const HudView& view) {
  HudActions actions;
  DrawRay(view);
  StatusPanel(view);
  Timeline(view, actions);
  if (view.show_keys) {
    KeysPanel(view);
  } else {
    SectionPanel(view, actions);
  }
  if (view.live) {
    const PanelLayout& l = view.layout;
    DrawLiveBadge(*view.live, l.status.x + l.status.w + l.gap, l.right.x - l.gap, static_cast<float>(view.width),
                  view.ui_scale);
  }
  LostBanner(view);
  return actions;
}

}  // namespace ts::viewer

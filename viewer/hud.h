// The window's Dear ImGui overlay: the status panel (experiment and playback time, speed, frame
// time, the calibration of each measured quantity, the last click's visibility and the values at
// the clicked point with their sources, "± error" in the uncertainty view, the walk's dose with its
// band), the timeline (play/pause, speed, rewind, step, seek, loop, real time), the cross-section
// panel (plane, field, position, the uncertainty view and its threshold) with the shown section's
// colour bar and hatching legend, the key list (F1), and the clicked ray drawn over the scene with
// its end marked; on a live experiment the live badge over the picture, its line and the timeline's
// button back to the live edge (live_hud.h), the timeline reaching the clock's growing end. Each
// panel in its box of view.layout (panel_layout.h); lengths and times in the experiment's units,
// with full-scale equivalents for a model (scale_text.h). Drawing only: what the user asked for
// comes back as HudActions, to be sent by the caller. Call between ImGui::NewFrame and
// ImGui::Render, on the render thread.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "live_edge.h"
#include "options.h"
#include "panel_layout.h"
#include "queries.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/render/colour_map.h"

namespace ts::viewer {

struct HudView {
  const client::ExperimentMetadata* metadata = nullptr;  // REQUIRES: set
  client::PlaybackState playback;
  double time_s = 0;
  double frame_ms = 0;
  glm::vec3 camera_m{0.0f};
  bool has_keyframes = false;
  std::string error;
  std::optional<VisibilityAnswer> visibility;
  std::optional<DoseAnswer> dose;
  std::size_t walk_waypoints = 0;
  std::string capture_note;  // the last screenshot or recording line
  bool recording = false;
  std::string view_label;  // render::ViewLabel: realistic or analysis, with its thinning
  bool show_keys = false;
  glm::mat4 view_projection{1.0f};  // of the drawn frame, for the ray overlay
  int width = 0, height = 0;        // of the window, in ImGui's (window) coordinates
  std::optional<SectionOption> section;         // the cross-section asked for
  const render::ColourBar* colour_bar = nullptr;  // the shown one's bar, or null
  UncertaintyOption uncertainty;  // the uncertainty view (key U)
  std::string hatch_legend;       // the shown section's (readout_text.h HatchLegend), "" for none
  std::string session_note;  // "session NAME: leading" or "... following (its lead drives the clock)"
  bool timeline_locked = false;  // a follower: the timeline shows the session's time, sends nothing
  std::string lost_note;     // "lost the server at ...; retrying" while it is away: a banner
  std::optional<LiveMarker> live;  // a live experiment's marker (live_edge.h): a badge, a line, a button
  std::string option_error;  // a command-line range the experiment broke (experiment_checks.h)
  PanelLayout layout;        // where the panels go (panel_layout.h), for width x height
  PanelBox section_box;      // the cross-section panel's place in the right column; h 0: not drawn
  float ui_scale = 1;        // the window's content scale
};

struct HudActions {
  std::vector<client::PlaybackCommand> commands;  // in order
  bool moved_time = false;  // a seek, step or rewind: the walk starts over
  bool toggle_recording = false;
  bool screenshot = false;
  bool toggle_keys = false;
  // Set when the cross-section panel changed it: the new section, or nullopt for none.
  std::optional<std::optional<SectionOption>> section;
  // Set when the panel changed the uncertainty view (on/off or its threshold).
  std::optional<UncertaintyOption> uncertainty;
};

HudActions DrawHud(const HudView& view);

// The F1 key list, one key per line.
const std::vector<std::string>& KeyList();

}  // namespace ts::viewer

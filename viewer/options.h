// The viewer's command line:
//   tunnelsight-viewer --server HOST:PORT [--experiment NAME] [--size WxH] [--time T | --live]
//                      [--camera X,Y,Z] [--look-at X,Y,Z] [--offscreen] [--out FILE.png]
//                      [--encoding float32|quant16|quant8] [--tour TOUR.json] [--record OUT]
//                      [--benchmark] [--click PX,PY] [--section x|y|z=POS[,FIELD]]
//                      [--tls [--tls-ca FILE]] [--quality fast|full] [--pixel-light] [--markers] [--passes]
//                      [--session NAME [--lead | --wall COLSxROWS --tile C,R [--bezel PX]]]
//                      [--viewpoints FILE] [--uncertainty [--uncertainty-threshold PCT]]
//                      [--sensor-marks auto|on|off] [--panels [--ui-scale S] [--keys]]
//                      [--since-ignition] [--compare OTHER [--split side|stacked] [--froude]
//                       [--time-shift S] [--difference] [--compare-sensor ID]]
//                      [--front FIELD:LEVEL[,Z]] [--front-out PREFIX] [--history-out FILE.csv]
// Parsing only (one ts::cmdline declaration, which ViewerUsage() formats too): nothing is connected
// or opened here. Thread-safe (no state).
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "compare_options.h"
#include "ts/client/scene_client.h"
#include "ts/render/render_options.h"
#include "ts/status.h"
#include "xt_option.h"

namespace ts::viewer {

// A cross-section: the plane axis = position (m), coloured by one field (a scene field name).
struct SectionOption {
  int axis = 2;  // 0 x (across the tunnel's length), 1 y, 2 z
  double position_m = 1.7;
  std::string field = "temperature";
};

// The uncertainty view (issue 14, key U): the cross-section also carries its field's error estimate
// ("<field>_error") and is hatched where that exceeds `threshold_fraction` of the field's colour
// range (greyed out beyond 3 times that, hatching.h); the click readout adds "± error".
struct UncertaintyOption {
  bool on = false;
  double threshold_fraction = 0.10;  // (0, 1]
};

// The fields a cross-section can show, as the server names them, in the order lists show them.
std::span<const std::string_view> SectionFieldNames();
bool IsSectionField(std::string_view field);

// Whether the sensors are marked in the tunnel (key N, the sensors panel's checkbox): kAuto marks
// them when the experiment has at most kAutoSensorMarksMax sensors (an FDS case's thousands of
// devices would hide the tunnel).
enum class SensorMarks { kAuto, kOn, kOff };
inline constexpr std::size_t kAutoSensorMarksMax = 300;
bool SensorMarksShown(SensorMarks mode, std::size_t sensor_count);

struct ViewerOptions {
  std::string server;                     // "HOST:PORT", as given
  std::optional<std::string> experiment;  // absent: the first of the server's list
  bool offscreen = false;
  int width = 1280, height = 720;
  std::optional<double> time_s;           // absent: the experiment's start
  bool live = false;                      // --live: ride the newest data of a live experiment (key End)
  std::optional<std::string> out;         // PNG path of an offscreen frame
  std::optional<glm::vec3> camera;        // eye, m
  std::optional<glm::vec3> look_at;       // target, m
  client::Encoding encoding = client::Encoding::kFloat32;  // of the scene's keyframes
  std::optional<std::string> tour;        // camera tour JSON (tour.h)
  std::optional<std::string> record;      // OUT.mp4 (ffmpeg pipe) or a folder of PNGs
  std::optional<glm::dvec2> click;        // with --offscreen: a click at pixel (x, y), answered
  bool benchmark = false;                 // fly the fixed tour, print frame times
  std::optional<SectionOption> section;   // shown from the start (the window's panel changes it)
  client::TlsOptions tls;                 // --tls, --tls-ca FILE: the server speaks TLS
  render::Quality quality = render::Quality::kFast;  // --quality fast|full
  int volume_scale = 2;                   // --volume-scale N: the fast path's smoke layer at 1/N size
  bool pixel_light = false;               // --pixel-light: the fast path lights the tunnel per pixel
  bool markers = false;                   // --markers: distance markers every metre (key M)
  bool analysis = false;                  // --analysis: the analysis view (key V; render_options.h)
  bool passes = false;                    // --passes: with --benchmark, the mean time of each pass
  std::optional<std::string> session;     // --session NAME: join that shared session
  bool lead = false;                      // --lead: create or lead it (the timeline drives its clock)
  std::optional<glm::ivec2> wall;         // --wall COLSxROWS: a wall tile following clock and camera
  glm::ivec2 tile{0, 0};                  // --tile C,R: which tile, (0, 0) the top left
  int bezel_px = 0;                       // --bezel PX: pixels hidden between two tiles
  std::optional<std::string> viewpoints;  // --viewpoints FILE (default var/viewpoints-<experiment>.json)
  UncertaintyOption uncertainty;          // --uncertainty, --uncertainty-threshold PCT (key U)
  SensorMarks sensor_marks = SensorMarks::kAuto;  // --sensor-marks auto|on|off (key N)
  bool panels = false;                    // --panels: with --offscreen, the window's panels drawn over
  float ui_scale = 1;                     // --ui-scale S: with --panels, as on a screen of that content scale
  bool keys = false;                      // --keys: with --panels, the F1 key list shown
  bool since_ignition = false;            // --since-ignition: --time counts from the ignition
  CompareOptions compare;                 // --compare OTHER and its options (compare_options.h)
  std::optional<FrontOption> front;       // --front FIELD:LEVEL[,Z]: the smoke front's x–t panel (key X)
  std::optional<std::string> front_out;   // --front-out PREFIX: with --offscreen, PREFIX.png and PREFIX.csv
  std::optional<std::string> history_out;  // --history-out FILE.csv: with --click, the point's history
  bool help = false;
};

// The renderer's options the command line sets (the effects start on).
render::RenderOptions RenderOptionsOf(const ViewerOptions& options);

// `args` without the program name. kInvalidArgument, naming the flag, for an unknown flag, a
// missing or malformed value (also a --server that is not HOST:PORT), a missing --server (unless
// --help), or --tour without --offscreen
// (a tour is a movie: it is rendered headless); --lead or --wall without --session, both at once,
// --tile or --bezel without --wall, a tile outside the wall, --uncertainty-threshold outside
// (0, 100] percent, --click outside the --size picture, --live with --time, --compare, --tour,
// --benchmark or a follower's --session. Each message is one line that names the
// flag and what it takes (ranges that need the experiment: experiment_checks.h).
Result<ViewerOptions> ParseViewerOptions(std::span<const std::string_view> args);

std::string ViewerUsage();

}  // namespace ts::viewer

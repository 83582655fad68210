#include "options.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace ts::viewer {
namespace {

constexpr int kMaxSide = 16384;
constexpr int kMaxWallSide = 64;  // screens along a wall's side

std::optional<double> ParseNumber(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<glm::vec3> ParseVec3(std::string_view text) {
  std::vector<float> parts;
  std::size_t start = 0;
  while (parts.size() < 4) {
    std::size_t comma = text.find(',', start);
    auto number = ParseNumber(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
    if (!number) return std::nullopt;
    parts.push_back(static_cast<float>(*number));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 3) return std::nullopt;
  return glm::vec3(parts[0], parts[1], parts[2]);
}

std::optional<std::pair<int, int>> ParseSize(std::string_view text) {
  std::size_t x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  int w = 0, h = 0;
  auto a = std::from_chars(text.data(), text.data() + x, w);
  auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
  if (a.ec != std::errc() || a.ptr != text.data() + x || b.ec != std::errc() ||
      b.ptr != text.data() + text.size()) {
    return std::nullopt;
  }
  if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide) return std::nullopt;
  return std::make_pair(w, h);
}

// "C,R", both whole numbers from 0.
std::optional<glm::ivec2> ParseIntPair(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  int c = -1, r = -1;
  auto a = std::from_chars(text.data(), text.data() + comma, c);
  auto b = std::from_chars(text.data() + comma + 1, text.data() + text.size(), r);
  if (a.ec != std::errc() || a.ptr != text.data() + comma || b.ec != std::errc() ||
      b.ptr != text.data() + text.size() || c < 0 || r < 0) {
    return std::nullopt;
  }
  return glm::ivec2(c, r);
}

// As the server checks them (proto/README.md, "Shared sessions").
bool IsSessionName(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (char ch : name) {
    const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                    ch == '.' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::string ViewerUsage() {
  return "usage: tunnelsight-viewer --server HOST:PORT [--experiment NAME] [--size WxH] [--time T]\n"
         "                          [--camera X,Y,Z] [--look-at X,Y,Z] [--offscreen] [--out FILE.png]\n"
         "  --server HOST:PORT   the tunnelsight-server to ask for every number shown\n"
         "  --experiment NAME    the experiment to show (default: the first the server lists)\n"
         "  --size WxH           window or image size in pixels (default 1280x720)\n"
         "  --time T             playback time in seconds (default: the experiment's start)\n"
         "  --camera X,Y,Z       eye position in metres (default: near the upstream portal)\n"
         "  --look-at X,Y,Z      point to look at in metres (default: towards the fire)\n"
         "  --offscreen          render one frame to a PNG without a visible window\n"
         "  --out FILE.png       where --offscreen writes (default var/frame.png)\n"
         "  --encoding E         keyframes as float32 (default), quant16 or quant8\n"
         "  --tour TOUR.json     with --offscreen: render the camera tour as a movie (needs --record)\n"
         "  --record OUT         OUT.mp4 through ffmpeg, else a folder of numbered PNGs; in the window,\n"
         "                       where R records to (default var/record.mp4)\n"
         "  --click PX,PY        with --offscreen: also click that pixel of the frame and print the\n"
         "                       visibility request and the server's answer\n"
         "  --section A=POS[,F]  a cross-section: the plane x, y or z = POS m, coloured by field F\n"
         "                       (temperature, optical_density, extinction, visibility, o2, co, co2;\n"
         "                       default temperature), e.g. --section z=1.7,co\n"
         "  --tls                the server speaks TLS (started with --tls-cert); --tls-ca FILE: the\n"
         "                       PEM certificate that vouches for it, else the system's CAs\n"
         "  --benchmark          fly a fixed tour offscreen at --size with every effect on (markers, and\n"
         "                       a section y = -width/4 unless --section says otherwise); last line:\n"
         "                       frame_ms mean=M p50=A p99=B fps=F\n"
         "  --passes             with --benchmark: also the mean time of each render pass\n"
         "  --quality Q          fast (default: smoke and flames at half resolution, composited) or\n"
         "                       full (every pass at full resolution, for comparison and capture)\n"
         "  --volume-scale N     with --quality fast: smoke and flames at 1/N size per side (1..4, default 2)\n"
         "  --pixel-light        with --quality fast: light the tunnel per pixel, not per vertex of a\n"
         "                       mesh graded finer near the camera\n"
         "  --markers            distance markers every metre at eye height (key M toggles them)\n"
         "  --analysis           the analysis view: smoke thinned x0.2, the cross-section over it (key V)\n"
         "  --session NAME       join the shared session NAME: follow its clock with a camera of your own\n"
         "  --lead               with --session: create or lead it; the timeline drives the session's\n"
         "                       clock and the camera is published to its followers\n"
         "  --wall CxR --tile C,R  with --session: be tile C,R (0,0 the top left) of a COLSxROWS video\n"
         "                       wall: fullscreen (or --offscreen at --size), the session's clock and\n"
         "                       presenter camera, one picture over all tiles, no GUI\n"
         "  --bezel PX           with --wall: pixels hidden between two neighbouring tiles (default 0)\n"
         "  --viewpoints FILE    saved viewpoints (Ctrl+1..9 save, 1..9 recall; default\n"
         "                       var/viewpoints-<experiment>.json)\n"
         "  --uncertainty        hatch the cross-section where the server's error estimate of its field\n"
         "                       exceeds the threshold, grey it out beyond 3x; the click readout shows\n"
         "                       \"± error\" (key U toggles it)\n"
         "  --uncertainty-threshold PCT  that threshold in percent of the field's colour range\n"
         "                       (default 10; implies --uncertainty)\n"
         "  --sensor-marks M     mark the sensors in the tunnel: auto (default: when there are at most\n"
         "                       300), on or off (key N and the effects panel switch them)\n"
         "  --panels             with --offscreen: draw the window's panels over the frame, laid out\n"
         "                       for --size; --ui-scale S (0.5..4, default 1) as on a screen of that\n"
         "                       content scale; --keys: with the F1 key list shown\n"
         "keys (F1 in the window lists them): arrows or W/S move and turn, A/D step sideways,\n"
         "      right mouse drag looks around, PageUp/PageDown or E/Q up/down, left click asks the\n"
         "      visibility that way, space plays/pauses, +/- speed, N sensor marks, F12 screenshot,\n"
         "      R records, Esc quits\n"
         "ranges that need the experiment (--time within its record, --section within the tunnel) are\n"
         "checked when its metadata arrives: offscreen an error, in the window a note\n";
}

std::span<const std::string_view> SectionFieldNames() {
  static constexpr std::string_view kNames[] = {"temperature", "optical_density", "extinction", "visibility",
                                                "o2",          "co",              "co2"};
  return kNames;
}

bool IsSectionField(std::string_view field) {
  for (std::string_view known : SectionFieldNames()) {
    if (field == known) return true;
  }
  return false;
}

bool SensorMarksShown(SensorMarks mode, std::size_t sensor_count) {
  if (mode == SensorMarks::kAuto) return sensor_count <= kAutoSensorMarksMax;
  return mode == SensorMarks::kOn;
}

render::RenderOptions RenderOptionsOf(const ViewerOptions& options) {
  render::RenderOptions out;
  out.quality = options.quality;
  out.volume_scale = options.volume_scale;
  out.vertex_light = !options.pixel_light;
  out.markers = options.markers;
  out.analysis = options.analysis;
  return out;
}

Result<ViewerOptions> ParseViewerOptions(std::span<const std::string_view> args) {
  ViewerOptions options;
  bool tile_given = false, bezel_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view flag = args[i];
    if (flag == "--help" || flag == "-h") {
      options.help = true;
      continue;
    }
    if (flag == "--offscreen") {
      options.offscreen = true;
      continue;
    }
    if (flag == "--benchmark") {
      options.benchmark = true;
      continue;
    }
    if (flag == "--tls") {
      options.tls.enabled = true;
      continue;
    }
    if (flag == "--lead") {
      options.lead = true;
      continue;
    }
    if (flag == "--panels" || flag == "--keys") {
      (flag == "--panels" ? options.panels : options.keys) = true;
      continue;
    }
    if (flag == "--uncertainty") {
      options.uncertainty.on = true;
      continue;
    }
    if (flag == "--analysis") {
      options.analysis = true;
      continue;
    }
    if (flag == "--markers" || flag == "--passes" || flag == "--pixel-light") {
      (flag == "--markers" ? options.markers : flag == "--passes" ? options.passes : options.pixel_light) = true;
      continue;
    }
    const bool takes_value = flag == "--server" || flag == "--experiment" || flag == "--size" ||
                             flag == "--time" || flag == "--out" || flag == "--camera" || flag == "--look-at" ||
                             flag == "--encoding" || flag == "--tour" || flag == "--record" ||
                             flag == "--click" || flag == "--section" || flag == "--tls-ca" ||
                             flag == "--quality" || flag == "--session" || flag == "--wall" ||
                             flag == "--tile" || flag == "--bezel" || flag == "--viewpoints" ||
                             flag == "--volume-scale" || flag == "--uncertainty-threshold" ||
                             flag == "--sensor-marks" || flag == "--ui-scale";
    if (!takes_value) return Status::InvalidArgument("unknown flag '" + std::string(flag) + "'");
    if (i + 1 >= args.size()) return Status::InvalidArgument(std::string(flag) + " needs a value");
    const std::string_view value = args[++i];
    auto bad = [&](const char* what) {
      return Status::InvalidArgument(std::string(flag) + ": '" + std::string(value) + "' is not " + what);
    };
    if (flag == "--server") {
      if (value.empty()) return bad("HOST:PORT");
      options.server = value;
    } else if (flag == "--experiment") {
      if (value.empty()) return bad("an experiment name");
      options.experiment = std::string(value);
    } else if (flag == "--size") {
      auto size = ParseSize(value);
      if (!size) return bad("WxH with sides from 1 to 16384");
      options.width = size->first;
      options.height = size->second;
    } else if (flag == "--time") {
      auto t = ParseNumber(value);
      if (!t) return bad("a number of seconds");
      options.time_s = *t;
    } else if (flag == "--out") {
      if (value.empty()) return bad("a file name");
      options.out = std::string(value);
    } else if (flag == "--encoding") {
      if (value == "float32") {
        options.encoding = client::Encoding::kFloat32;
      } else if (value == "quant16") {
        options.encoding = client::Encoding::kQuant16;
      } else if (value == "quant8") {
        options.encoding = client::Encoding::kQuant8;
      } else {
        return bad("float32, quant16 or quant8");
      }
    } else if (flag == "--session") {
      if (!IsSessionName(value)) return bad("a session name ([A-Za-z0-9_.-], 1 to 64 characters)");
      options.session = std::string(value);
    } else if (flag == "--wall") {
      auto size = ParseSize(value);
      if (!size || size->first > kMaxWallSide || size->second > kMaxWallSide) return bad("COLSxROWS, each 1 to 64");
      options.wall = glm::ivec2(size->first, size->second);
    } else if (flag == "--tile") {
      auto tile = ParseIntPair(value);
      if (!tile) return bad("C,R (whole numbers from 0)");
      options.tile = *tile;
      tile_given = true;
    } else if (flag == "--bezel") {
      int px = -1;
      auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), px);
      if (ec != std::errc() || ptr != value.data() + value.size() || px < 0 || px > kMaxSide) {
        return bad("a number of pixels from 0");
      }
      options.bezel_px = px;
      bezel_given = true;
    } else if (flag == "--viewpoints") {
      if (value.empty()) return bad("a file name");
      options.viewpoints = std::string(value);
    } else if (flag == "--quality") {
      if (value != "fast" && value != "full") return bad("fast or full");
      options.quality = value == "full" ? render::Quality::kFull : render::Quality::kFast;
    } else if (flag == "--volume-scale") {
      if (value.size() != 1 || value[0] < '1' || value[0] > '4') return bad("1, 2, 3 or 4");
      options.volume_scale = value[0] - '0';
    } else if (flag == "--uncertainty-threshold") {
      const auto percent = ParseNumber(value);
      if (!percent || *percent <= 0 || *percent > 100) return bad("a percentage above 0, at most 100");
      options.uncertainty = {true, *percent / 100.0};
    } else if (flag == "--ui-scale") {
      const auto scale = ParseNumber(value);
      if (!scale || *scale < 0.5 || *scale > 4) return bad("a content scale from 0.5 to 4");
      options.ui_scale = static_cast<float>(*scale);
    } else if (flag == "--sensor-marks") {
      if (value == "auto") {
        options.sensor_marks = SensorMarks::kAuto;
      } else if (value == "on") {
        options.sensor_marks = SensorMarks::kOn;
      } else if (value == "off") {
        options.sensor_marks = SensorMarks::kOff;
      } else {
        return bad("auto, on or off");
      }
    } else if (flag == "--tls-ca") {
      if (value.empty()) return bad("a file name");
      options.tls.enabled = true;
      options.tls.ca_file = std::string(value);
    } else if (flag == "--section") {
      const std::size_t eq = value.find('=');
      if (eq != 1 || (value[0] != 'x' && value[0] != 'y' && value[0] != 'z')) return bad("x|y|z=POS[,FIELD]");
      SectionOption section;
      section.axis = value[0] - 'x';
      std::string_view rest = value.substr(2);
      const std::size_t comma = rest.find(',');
      if (comma != std::string_view::npos) {
        section.field = std::string(rest.substr(comma + 1));
        rest = rest.substr(0, comma);
        if (!IsSectionField(section.field)) {
          std::string known;
          for (std::string_view name : SectionFieldNames()) known += (known.empty() ? "" : ", ") + std::string(name);
          return bad(("x|y|z=POS[,FIELD] with FIELD one of " + known).c_str());
        }
      }
      const auto position = ParseNumber(rest);
      if (!position) return bad("x|y|z=POS[,FIELD] with POS in metres");
      section.position_m = *position;
      options.section = section;
    } else if (flag == "--click") {
      const std::size_t comma = value.find(',');
      auto x = ParseNumber(value.substr(0, comma));
      auto y = comma == std::string_view::npos ? std::nullopt : ParseNumber(value.substr(comma + 1));
      if (!x || !y) return bad("PX,PY in pixels");
      options.click = glm::dvec2(*x, *y);
    } else if (flag == "--tour" || flag == "--record") {
      if (value.empty()) return bad("a file name");
      (flag == "--tour" ? options.tour : options.record) = std::string(value);
    } else {
      auto v = ParseVec3(value);
      if (!v) return bad("X,Y,Z in metres");
      (flag == "--camera" ? options.camera : options.look_at) = *v;
    }
  }
  if (!options.help && options.server.empty()) return Status::InvalidArgument("--server HOST:PORT is required");
  if (options.click && !options.offscreen) return Status::InvalidArgument("--click needs --offscreen");
  if (options.click && (options.click->x < 0 || options.click->x > options.width || options.click->y < 0 ||
                        options.click->y > options.height)) {
    char range[160];
    std::snprintf(range, sizeof range, "--click %g,%g: outside the %dx%d picture (PX from 0 to %d, PY from 0 to %d)",
                  options.click->x, options.click->y, options.width, options.height, options.width, options.height);
    return Status::InvalidArgument(range);
  }
  if (options.tour && !options.offscreen) return Status::InvalidArgument("--tour needs --offscreen");
  if (options.panels && !options.offscreen) return Status::InvalidArgument("--panels needs --offscreen (the window always has them)");
  if (options.keys && !options.panels) return Status::InvalidArgument("--keys needs --panels (in the window F1 shows them)");
  if (options.tour && !options.record) return Status::InvalidArgument("--tour needs --record OUT");
  if (options.lead && !options.session) return Status::InvalidArgument("--lead needs --session NAME");
  if (options.wall && !options.session) return Status::InvalidArgument("--wall needs --session NAME");
  if (options.wall && options.lead) return Status::InvalidArgument("--wall and --lead: a wall tile follows the lead");
  if ((tile_given || bezel_given) && !options.wall) return Status::InvalidArgument("--tile and --bezel need --wall");
  if (options.wall && !tile_given) return Status::InvalidArgument("--wall needs --tile C,R");
  if (options.wall && (options.tile.x >= options.wall->x || options.tile.y >= options.wall->y)) {
    return Status::InvalidArgument("--tile " + std::to_string(options.tile.x) + "," + std::to_string(options.tile.y) +
                                   " lies outside the " + std::to_string(options.wall->x) + "x" +
                                   std::to_string(options.wall->y) + " wall");
  }
  if (options.camera && options.look_at && *options.camera == *options.look_at) {
    return Status::InvalidArgument("--camera and --look-at are the same point");
  }
  return options;
}

}  // namespace ts::viewer

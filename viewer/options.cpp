#include "options.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "option_values.h"
#include "ts/client/client.h"
#include "ts/cmdline/parse.h"

namespace ts::viewer {
namespace {

constexpr int kMaxSide = 16384;
constexpr int kMaxWallSide = 64;  // screens along a wall's side

// Which of the options that only count beside others were given (they have no "unset" value).
struct Given {
  bool tile = false, bezel = false;
};

void DeclareConnection(CLI::App& app, ViewerOptions& o) {
  using cmdline::AddOption;
  AddOption(
      app, "--server", "HOST:PORT",
      [&o](std::string_view text) {
        if (auto address = client::ParseHostPort(text); !address.ok()) return address.status();
        o.server = text;
        return Status::Ok();
      },
      "the tunnelsight-server to ask for every number shown")
      ->required()
      ->group("Connection");
  AddOption(app, "--experiment", "NAME", o.experiment, cmdline::Text("an experiment name"),
            "the experiment to show (default: the first the server lists)")
      ->group("Connection");
  app.add_flag("--tls", o.tls.enabled, "the server speaks TLS (started with --tls-cert)")->group("Connection");
  AddOption(
      app, "--tls-ca", "FILE",
      [&o](std::string_view text) {
        if (text.empty()) return cmdline::NotA(text, "a file name");
        o.tls.enabled = true;
        o.tls.ca_file = std::string(text);
        return Status::Ok();
      },
      "the PEM certificate that vouches for the server (default: the system's CAs)")
      ->group("Connection");
  AddOption(app, "--encoding", "E", o.encoding,
            cmdline::OneOf<client::Encoding>(
                {{"float32", client::Encoding::kFloat32}, {"quant16", client::Encoding::kQuant16},
                 {"quant8", client::Encoding::kQuant8}},
                "float32, quant16 or quant8"),
            "keyframes as float32 (default), quant16 or quant8")
      ->group("Connection");
}

void DeclareView(CLI::App& app, ViewerOptions& o) {
  using cmdline::AddOption;
  const char* group = "What is shown";
  AddOption(
      app, "--size", "WxH",
      [&o](std::string_view text) {
        auto sides = cmdline::Dimensions("WxH with sides from 1 to 16384", 2, 1, kMaxSide)(text);
        if (!sides.ok()) return sides.status();
        o.width = (*sides)[0];
        o.height = (*sides)[1];
        return Status::Ok();
      },
      "window or image size in pixels (default 1280x720)")
      ->group(group);
  AddOption(app, "--time", "T", o.time_s, cmdline::Number("a number of seconds"),
            "playback time in seconds (default: the experiment's start)")
      ->group(group);
  app.add_flag("--live", o.live,
               "a live experiment: ride its newest data as it arrives (key End; any\n"
               "other playback key leaves it); a closed one: its end, paused")
      ->group(group);
  AddOption(app, "--camera", "X,Y,Z", o.camera, PointValue(), "eye position in metres (default: near the upstream portal)")
      ->group(group);
  AddOption(app, "--look-at", "X,Y,Z", o.look_at, PointValue(), "point to look at in metres (default: towards the fire)")
      ->group(group);
  AddOption(app, "--section", "A=POS[,F]", o.section, SectionValue(),
            "a cross-section: the plane x, y or z = POS m, coloured by field F\n"
            "(temperature, optical_density, extinction, visibility, o2, co, co2;\n"
            "default temperature), e.g. --section z=1.7,co")
      ->group(group);
  AddOption(app, "--quality", "Q", o.quality,
            cmdline::OneOf<render::Quality>({{"fast", render::Quality::kFast}, {"full", render::Quality::kFull}},
                                            "fast or full"),
            "fast (default: smoke and flames at half resolution, composited) or\n"
            "full (every pass at full resolution, for comparison and capture)")
      ->group(group);
  AddOption(app, "--volume-scale", "N", o.volume_scale,
            cmdline::OneOf<int>({{"1", 1}, {"2", 2}, {"3", 3}, {"4", 4}}, "1, 2, 3 or 4"),
            "with --quality fast: smoke and flames at 1/N size per side (1..4, default 2)")
      ->group(group);
  app.add_flag("--pixel-light", o.pixel_light,
               "with --quality fast: light the tunnel per pixel, not per vertex of a\n"
               "mesh graded finer near the camera")
      ->group(group);
  app.add_flag("--markers", o.markers, "distance markers every metre at eye height (key M toggles them)")->group(group);
  app.add_flag("--analysis", o.analysis, "the analysis view: smoke thinned x0.2, the cross-section over it (key V)")
      ->group(group);
  app.add_flag("--uncertainty", o.uncertainty.on,
               "hatch the cross-section where the server's error estimate of its field\n"
               "exceeds the threshold, grey it out beyond 3x; the click readout shows\n"
               "\"± error\" (key U toggles it)")
      ->group(group);
  AddOption(
      app, "--uncertainty-threshold", "PCT",
      [&o](std::string_view text) {
        const auto percent = cmdline::ParseNumber(text);
        if (!percent || *percent <= 0 || *percent > 100) return cmdline::NotA(text, "a percentage above 0, at most 100");
        o.uncertainty = {true, *percent / 100.0};
        return Status::Ok();
      },
      "that threshold in percent of the field's colour range\n(default 10; implies --uncertainty)")
      ->group(group);
  AddOption(app, "--sensor-marks", "M", o.sensor_marks,
            cmdline::OneOf<SensorMarks>(
                {{"auto", SensorMarks::kAuto}, {"on", SensorMarks::kOn}, {"off", SensorMarks::kOff}}, "auto, on or off"),
            "mark the sensors in the tunnel: auto (default: when there are at most\n"
            "300), on or off (key N and the effects panel switch them)")
      ->group(group);
  AddOption(app, "--viewpoints", "FILE", o.viewpoints, cmdline::Text("a file name"),
            "saved viewpoints (Ctrl+1..9 save, 1..9 recall; default\nvar/viewpoints-<experiment>.json)")
      ->group(group);
}

void DeclareOutput(CLI::App& app, ViewerOptions& o) {
  using cmdline::AddOption;
  const char* group = "Offscreen, recording and benchmark";
  const auto file = cmdline::Text("a file name");
  app.add_flag("--offscreen", o.offscreen, "render one frame to a PNG without a visible window")->group(group);
  AddOption(app, "--out", "FILE.png", o.out, file, "where --offscreen writes (default var/frame.png)")->group(group);
  AddOption(app, "--tour", "TOUR.json", o.tour, file,
            "with --offscreen: render the camera tour as a movie (needs --record)")
      ->group(group);
  AddOption(app, "--record", "OUT", o.record, file,
            "OUT.mp4 through ffmpeg, else a folder of numbered PNGs; in the window,\n"
            "where R records to (default var/record.mp4)")
      ->group(group);
  AddOption(app, "--click", "PX,PY", o.click, PixelValue(),
            "with --offscreen: also click that pixel of the frame and print the\n"
            "visibility request and the server's answer")
      ->group(group);
  app.add_flag("--panels", o.panels,
               "with --offscreen: draw the window's panels over the frame, laid out\nfor --size")
      ->group(group);
  AddOption(app, "--ui-scale", "S", o.ui_scale, cmdline::Number("a content scale from 0.5 to 4", 0.5, 4),
            "with --panels: as on a screen of that content scale (0.5..4, default 1)")
      ->group(group);
  app.add_flag("--keys", o.keys, "with --panels: with the F1 key list shown")->group(group);
  AddOption(app, "--front", "FIELD:LEVEL[,Z]", o.front, cmdline::Parser<FrontOption>(ParseFrontOption),
            "the smoke front's x-t panel (key X): where FIELD crosses LEVEL along\n"
            "the tunnel at height Z (default 0.9 of its height), e.g. temperature:50;\n"
            "offscreen it is drawn over the frame's bottom")
      ->group(group);
  AddOption(app, "--front-out", "PREFIX", o.front_out, file,
            "with --offscreen: also write the x-t panel as PREFIX.png, the front as\n"
            "PREFIX.csv and the arrivals as PREFIX-arrivals.csv (default --front\n"
            "temperature:50)")
      ->group(group);
  AddOption(app, "--history-out", "FILE.csv", o.history_out, file,
            "with --click: the clicked point's history of every field as CSV, and\n"
            "its temperature plotted over the frame")
      ->group(group);
  app.add_flag("--benchmark", o.benchmark,
               "fly a fixed tour offscreen at --size with every effect on (markers, and\n"
               "a section y = -width/4 unless --section says otherwise); last line:\n"
               "frame_ms mean=M p50=A p99=B fps=F")
      ->group(group);
  app.add_flag("--passes", o.passes, "with --benchmark: also the mean time of each render pass")->group(group);
}

void DeclareSession(CLI::App& app, ViewerOptions& o, Given& given) {
  using cmdline::AddOption;
  const char* group = "Shared sessions and video walls";
  AddOption(app, "--session", "NAME", o.session, SessionNameValue(),
            "join the shared session NAME: follow its clock with a camera of your own")
      ->group(group);
  app.add_flag("--lead", o.lead,
               "with --session: create or lead it; the timeline drives the session's\n"
               "clock and the camera is published to its followers")
      ->group(group);
  AddOption(
      app, "--wall", "COLSxROWS",
      [&o](std::string_view text) {
        auto sides = cmdline::Dimensions("COLSxROWS, each 1 to 64", 2, 1, kMaxWallSide)(text);
        if (!sides.ok()) return sides.status();
        o.wall = glm::ivec2((*sides)[0], (*sides)[1]);
        return Status::Ok();
      },
      "with --session and --tile: be one tile of a video wall: fullscreen (or\n"
      "--offscreen at --size), the session's clock and presenter camera, one\n"
      "picture over all tiles, no GUI")
      ->group(group);
  AddOption(
      app, "--tile", "C,R",
      [&o, &given](std::string_view text) {
        auto tile = TileValue()(text);
        if (!tile.ok()) return tile.status();
        o.tile = *tile;
        given.tile = true;
        return Status::Ok();
      },
      "with --wall: which tile, 0,0 the top left")
      ->group(group);
  AddOption(
      app, "--bezel", "PX",
      [&o, &given](std::string_view text) {
        auto px = cmdline::Whole<int>("a number of pixels from 0", 0, kMaxSide)(text);
        if (!px.ok()) return px.status();
        o.bezel_px = *px;
        given.bezel = true;
        return Status::Ok();
      },
      "with --wall: pixels hidden between two neighbouring tiles (default 0)")
      ->group(group);
}

void Declare(CLI::App& app, ViewerOptions& o, Given& given) {
  app.name("tunnelsight-viewer");
  app.description("The tunnel in 3D, every number from a tunnelsight-server.");
  DeclareConnection(app, o);
  DeclareView(app, o);
  DeclareOutput(app, o);
  DeclareSession(app, o, given);
  DeclareCompare(app, o.compare, o.since_ignition);
  app.footer(
      "keys (F1 in the window lists them): arrows or W/S move and turn, A/D step sideways,\n"
      "      right mouse drag looks around, PageUp/PageDown or E/Q up/down, left click asks the\n"
      "      visibility that way, space plays/pauses, +/- speed, N sensor marks, X the smoke front's\n"
      "      x-t panel, H a clicked point's history, G the split (with --compare), Ctrl+D its\n"
      "      difference section, End the live edge (a live experiment), F12 screenshot, R records,\n"
      "      Esc quits\n"
      "ranges that need the experiment (--time within its record, --section within the tunnel) are\n"
      "checked when its metadata arrives: offscreen an error, in the window a note");
}

// --live moves one clock to the newest data: not beside another time, a second clock, or a clock
// that is not this viewer's to move.
Status CheckLive(const ViewerOptions& options) {
  if (!options.live) return Status::Ok();
  if (options.time_s) return Status::InvalidArgument("--live and --time: choose one (--live rides the newest data)");
  if (options.compare.other) {
    return Status::InvalidArgument("--live: not with --compare (the split view plays recorded experiments only)");
  }
  if (options.tour || options.benchmark) {
    return Status::InvalidArgument("--live: not with --tour or --benchmark (they play their own times)");
  }
  if (options.session && !options.lead) {
    return Status::InvalidArgument("--live with --session needs --lead (a follower's clock is its lead's)");
  }
  return Status::Ok();
}

// The options that only make sense together, in the order the messages were always checked.
Status CheckCombinations(const ViewerOptions& options, const Given& given) {
  if (options.click && !options.offscreen) return Status::InvalidArgument("--click needs --offscreen");
  if (options.click && (options.click->x < 0 || options.click->x > options.width || options.click->y < 0 ||
                        options.click->y > options.height)) {
    return Status::InvalidArgument(
        fmt::format("--click {:g},{:g}: outside the {}x{} picture (PX from 0 to {}, PY from 0 to {})", options.click->x,
                    options.click->y, options.width, options.height, options.width, options.height));
  }
  if (options.tour && !options.offscreen) return Status::InvalidArgument("--tour needs --offscreen");
  if (options.front_out && !options.offscreen) return Status::InvalidArgument("--front-out needs --offscreen");
  if (options.history_out && !options.click) return Status::InvalidArgument("--history-out needs --click PX,PY");
  if (options.panels && !options.offscreen) return Status::InvalidArgument("--panels needs --offscreen (the window always has them)");
  if (options.keys && !options.panels) return Status::InvalidArgument("--keys needs --panels (in the window F1 shows them)");
  if (options.tour && !options.record) return Status::InvalidArgument("--tour needs --record OUT");
  if (options.lead && !options.session) return Status::InvalidArgument("--lead needs --session NAME");
  if (options.wall && !options.session) return Status::InvalidArgument("--wall needs --session NAME");
  if (options.wall && options.lead) return Status::InvalidArgument("--wall and --lead: a wall tile follows the lead");
  if ((given.tile || given.bezel) && !options.wall) return Status::InvalidArgument("--tile and --bezel need --wall");
  if (options.wall && !given.tile) return Status::InvalidArgument("--wall needs --tile C,R");
  if (options.wall && (options.tile.x >= options.wall->x || options.tile.y >= options.wall->y)) {
    return Status::InvalidArgument("--tile " + std::to_string(options.tile.x) + "," + std::to_string(options.tile.y) +
                                   " lies outside the " + std::to_string(options.wall->x) + "x" +
                                   std::to_string(options.wall->y) + " wall");
  }
  TS_RETURN_IF_ERROR(CheckCompareCombinations(
      options.compare,
      {options.section.has_value(), options.tour.has_value() || options.benchmark, options.click.has_value()}));
  // The x–t panel is of one experiment: refused rather than left out of the split view unsaid.
  if (options.compare.other && (options.front || options.front_out))
    return Status::InvalidArgument("--compare: not with --front or --front-out (the x–t panel shows one experiment)");
  TS_RETURN_IF_ERROR(CheckLive(options));
  if (options.camera && options.look_at && *options.camera == *options.look_at) {
    return Status::InvalidArgument("--camera and --look-at are the same point");
  }
  return Status::Ok();
}

}  // namespace

std::string ViewerUsage() {
  ViewerOptions unused;
  Given given;
  return cmdline::Help([&](CLI::App& app) { Declare(app, unused, given); });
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
  Given given;
  auto parsed = cmdline::Parse([&](CLI::App& app) { Declare(app, options, given); }, args);
  if (!parsed.ok()) return parsed.status();
  if (*parsed == cmdline::Parsed::kHelp) {
    options.help = true;
    return options;
  }
  TS_RETURN_IF_ERROR(CheckCombinations(options, given));
  return options;
}

}  // namespace ts::viewer

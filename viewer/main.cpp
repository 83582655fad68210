// tunnelsight-viewer: wiring only. Parses the command line, opens a session with the server, and
// runs the window, renders one frame offscreen, records a tour or runs the benchmark. Exit codes: 0 done, 1 runtime failure (server
// unreachable, unknown experiment, no OpenGL), 2 bad command line (without a window: also a
// --time or --section outside the experiment, told once its metadata has arrived).
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string_view>
#include <vector>

#include "compare_app.h"
#include "gl_context.h"
#include "offscreen.h"
#include "options.h"
#include "session.h"
#include "wall_app.h"
#include "window_app.h"

namespace {

constexpr const char* kDefaultFrame = "var/frame.png";

int Run(int argc, char** argv) {
  using namespace ts::viewer;
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  auto options = ParseViewerOptions(args);
  if (!options.ok()) {
    // One line: the flag and what it takes; the usage would bury it.
    std::cerr << "tunnelsight-viewer: " << options.status().message() << " (--help lists the options)\n";
    return 2;
  }
  if (options->help) {
    std::cout << ViewerUsage();
    return 0;
  }
  std::filesystem::path out = options->out.value_or(kDefaultFrame);
  bool offscreen = options->offscreen;
  if (!offscreen && !HasDisplay()) {
    std::cerr << "no display: rendering offscreen to " << out.string() << "\n";
    offscreen = true;
  }

  // A bad tour file is told before anything is connected.
  std::optional<Tour> tour;
  if (options->tour) {
    auto read = ReadTour(*options->tour);
    if (!read.ok()) {
      std::cerr << "tunnelsight-viewer: " << read.status().ToString() << "\n";
      return 1;
    }
    tour = std::move(*read);
  }

  auto session = OpenSession(*options);
  if (!session.ok()) {
    std::cerr << "tunnelsight-viewer: " << session.status().ToString() << "\n";
    return 1;
  }
  auto fail = [](const ts::Status& s) {
    std::cerr << "tunnelsight-viewer: " << s.ToString() << "\n";
    return 1;
  };
  // A range only the experiment knows was broken: a run without a window to say it in stops (as a
  // bad command line does); the window goes on without that option and shows the line.
  const std::string& out_of_range = session->checked.error;
  const bool headless = offscreen || options->benchmark || tour || options->wall;
  if (!out_of_range.empty() && headless) {
    std::cerr << "tunnelsight-viewer: " << out_of_range << "\n";
    return 2;
  }
  const ViewerOptions& usable = session->checked.usable;
  if (usable.compare.other) {
    const CompareMode mode = offscreen       ? CompareMode::kOffscreen
                             : options->wall ? CompareMode::kWall
                                             : CompareMode::kWindow;
    if (ts::Status s = RunCompare(*session, usable, mode, out, std::cout); !s.ok()) return fail(s);
    if (offscreen) std::cout << out.string() << "\n";
    return 0;
  }
  if (options->benchmark) {
    if (ts::Status s = RunBenchmark(*session, *options, std::cout); !s.ok()) return fail(s);
    return 0;
  }
  if (tour) {
    if (ts::Status s = RecordTour(*session, *options, *tour, *options->record, std::cerr); !s.ok()) return fail(s);
    return 0;
  }
  if (offscreen) {
    if (ts::Status s = RenderOffscreen(*session, usable, out, std::cout); !s.ok()) return fail(s);
    std::cout << out.string() << "\n";
    return 0;
  }
  if (options->wall) {
    if (ts::Status s = RunWall(*session, *options); !s.ok()) return fail(s);
    return 0;
  }
  if (ts::Status s = RunWindow(*session, usable); !s.ok()) return fail(s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The program's edge: nothing thrown below may end it without a message.
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "tunnelsight-viewer: " << e.what() << "\n";
    return 1;
  }
}

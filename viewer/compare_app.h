// tunnelsight-viewer --compare OTHER (issue 18): the split view of two experiments in the window,
// offscreen (--offscreen --out FILE.png) and on a video wall's tiles (--session --wall), one clock
// on time since ignition and one camera moving both (compare_clock.h, compare_camera.h), the
// difference section asked of the server (difference_worker.h) and, in the window, the picked
// sensor compared (compare_sensor.h). Each blocks until done; use from one thread.
#pragma once

#include <filesystem>
#include <ostream>

#include "options.h"
#include "session.h"
#include "ts/status.h"

namespace ts::viewer {

enum class CompareMode { kWindow, kOffscreen, kWall };

// Opens B (options.compare.other) beside `a` and runs `mode`. Offscreen: the frame at
// options.time_s (a shared session's time as RenderOffscreen takes it) into the PNG `out`,
// writing to `report` one line per half
//   A memorial-615b: t = 320.000 s, 300.000 s since ignition
//   B other: t = 310.000 s, 300.000 s since ignition
// and with --difference the server's answer
//   difference temperature on x = 615 m: max |A - B| 12.3 C (A at 320.000 s, B at 310.000 s)
// or "difference: <the server's error>" (the frame is still written, its panel saying the same),
// and with --compare-sensor ID the server's comparison there (compare_sensor.h ComparisonLine), its
// panel drawn over the frame.
Status RunCompare(Session& a, const ViewerOptions& options, CompareMode mode, const std::filesystem::path& out,
                  std::ostream& report);

}  // namespace ts::viewer

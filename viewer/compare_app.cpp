#include "compare_app.h"

#include "compare_offscreen.h"
#include "compare_session.h"
#include "compare_window.h"

namespace ts::viewer {

Status RunCompare(Session& a, const ViewerOptions& options, CompareMode mode, const std::filesystem::path& out,
                  std::ostream& report) {
  const double t_a = mode == CompareMode::kWindow && !options.session ? options.time_s.value_or(a.metadata.start_time_s)
                                                                      : OffscreenTimeA(a, options);
  auto b = OpenCompare(a, options, t_a);
  if (!b.ok()) return b.status();
  switch (mode) {
    case CompareMode::kOffscreen:
      return RenderCompareOffscreen(a, *b, options, out, report);
    case CompareMode::kWall:
      return RunCompareWall(a, *b, options);
    case CompareMode::kWindow:
      break;
  }
  return RunCompareWindow(a, *b, options);
}

}  // namespace ts::viewer

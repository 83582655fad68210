// What one split-view picture draws: where the halves lie, whether only one of them is drawn (a
// wall tile of one experiment's half-wall, compare_wall.h), and each half's camera: A's own (a
// wall tile: the session's presenter camera through its tile's frustum) and B's, A's mapped into
// B's tunnel (compare_camera.h). Shared by the window, offscreen frames and wall tiles. Not
// thread-safe (reads the streams' session state, which is).
#pragma once

#include <optional>

#include "compare_frames.h"
#include "compare_session.h"
#include "options.h"
#include "session.h"
#include "ts/render/camera.h"

namespace ts::viewer {

struct PicturePlan {
  SplitBoxes boxes;
  std::optional<Half> only;  // a wall tile showing one experiment
  render::Camera camera_a, camera_b;
};

// For a width x height picture (a wall tile's size with --wall) split as `split`, `own` being A's
// camera where the viewer moves one itself.
PicturePlan PlanPicture(const ViewerOptions& options, const Session& a, const CompareSession& b, int width, int height,
                        CompareSplit split, const render::Camera& own);

}  // namespace ts::viewer

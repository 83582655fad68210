#include "compare_plan.h"

#include "camera_control.h"
#include "compare_wall.h"
#include "session_camera.h"

namespace ts::viewer {

PicturePlan PlanPicture(const ViewerOptions& options, const Session& a, const CompareSession& b, int width, int height,
                        CompareSplit split, const render::Camera& own) {
  PicturePlan plan;
  plan.boxes = SplitPicture(width, height, split);
  const std::optional<WallLayout> wall = WallOf(options, width, height);
  if (!wall) {
    plan.camera_a = own;
    plan.camera_b = CameraInB(own, b);
    return plan;
  }
  auto state = a.stream->session_state();
  const client::CameraPose pose = state && state->camera ? *state->camera : ToCameraPose(own);
  const CompareWallTile tile = CompareTileOf(*wall, options.tile.x, options.tile.y, split);
  if (tile.shows == CompareWallTile::Shows::kSplit) {
    plan.camera_a = FromCameraPose(pose, FarClip(a.scene));
    plan.camera_a.set_clip(NearClip(a.scene), FarClip(a.scene));
    plan.camera_b = CameraInB(plan.camera_a, b);
    return plan;
  }
  const HalfBox whole{0, 0, width, height};
  plan.boxes = {whole, whole};
  plan.only = tile.shows == CompareWallTile::Shows::kA ? Half::kA : Half::kB;
  plan.camera_a = WallTileCamera(pose, tile.wall, tile.col, tile.row, FarClip(a.scene));
  plan.camera_b = WallTileCamera(MapPoseToB(pose, b.space), tile.wall, tile.col, tile.row, FarClip(b.scene));
  return plan;
}

}  // namespace ts::viewer

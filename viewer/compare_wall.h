// A video wall with --compare (issue 18): the whole wall is one split view. Side by side, the left
// half of the columns shows A and the right half B, each as a wall of its own (its tiles' frusta
// over its half, bezels kept); stacked, the top rows A and the bottom rows B. A wall too narrow to
// split that way (one column side by side, one row stacked) shows the split view on every tile,
// each half with its whole camera. Pure, thread-safe.
#pragma once

#include "compare_options.h"
#include "wall_frustum.h"

namespace ts::viewer {

struct CompareWallTile {
  enum class Shows { kA, kB, kSplit } shows = Shows::kSplit;
  WallLayout wall;       // the half-wall the tile belongs to (kSplit: unused)
  int col = 0, row = 0;  // the tile within it
};

// Tile (`col`, `row`) of `wall` (tile sizes in pixels as WallLayout says).
CompareWallTile CompareTileOf(const WallLayout& wall, int col, int row, CompareSplit split);

}  // namespace ts::viewer

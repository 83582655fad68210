#include "compare_wall.h"

namespace ts::viewer {

CompareWallTile CompareTileOf(const WallLayout& wall, int col, int row, CompareSplit split) {
  CompareWallTile tile;
  const bool side = split == CompareSplit::kSide;
  const int across = side ? wall.cols : wall.rows;
  if (across < 2) return tile;   // kSplit
  const int first = across / 2;  // A's share; an odd one more goes to B
  const int at = side ? col : row;
  const bool a = at < first;
  tile.shows = a ? CompareWallTile::Shows::kA : CompareWallTile::Shows::kB;
  tile.wall = wall;
  (side ? tile.wall.cols : tile.wall.rows) = a ? first : across - first;
  tile.col = side && !a ? col - first : col;
  tile.row = !side && !a ? row - first : row;
  return tile;
}

}  // namespace ts::viewer

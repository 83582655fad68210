#include "compare_layout.h"

namespace ts::viewer {

SplitBoxes SplitPicture(int width, int height, CompareSplit split) {
  if (split == CompareSplit::kSide) {
    const int left = width / 2;
    return {{0, 0, left, height}, {left, 0, width - left, height}};
  }
  const int top = height / 2;
  return {{0, 0, width, top}, {0, top, width, height - top}};
}

}  // namespace ts::viewer

// Where the split view's two halves lie in the picture. Pure, thread-safe.
#pragma once

#include "compare_options.h"

namespace ts::viewer {

// A rectangle of pixels from the picture's top left.
struct HalfBox {
  int x = 0, y = 0, width = 0, height = 0;
};

struct SplitBoxes {
  HalfBox a, b;  // side: A left, B right; stacked: A on top, B under it
};

// REQUIRES: width, height >= 2. The halves cover the picture and do not overlap (an odd pixel
// goes to B).
SplitBoxes SplitPicture(int width, int height, CompareSplit split);

}  // namespace ts::viewer

// The viewer's own option values as ts::cmdline parsers (the shared ones, numbers, sizes and
// choices, are in ts/cmdline/values.h): points X,Y,Z, pixel pairs PX,PY, wall tiles C,R,
// cross-sections x|y|z=POS[,FIELD] and shared-session names. Each reads the whole text or refuses it
// as "'TEXT' is not WHAT" (ts::cmdline puts the option's name in front). Pure; thread-safe.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "options.h"
#include "ts/cmdline/values.h"

namespace ts::viewer {

cmdline::Parser<glm::vec3> PointValue();      // "X,Y,Z", three finite numbers (metres)
cmdline::Parser<glm::dvec2> PixelValue();     // "PX,PY", two finite numbers (pixels)
cmdline::Parser<glm::ivec2> TileValue();      // "C,R", two whole numbers from 0
cmdline::Parser<SectionOption> SectionValue();  // "x|y|z=POS[,FIELD]", FIELD one of SectionFieldNames()
cmdline::Parser<std::string> SessionNameValue();  // as the server checks them: [A-Za-z0-9_.-], 1 to 64

}  // namespace ts::viewer

#include "ts/render/render_options.h"

#include <cstdio>

namespace ts::render {

std::string ViewLabel(const RenderOptions& options) {
  if (!options.analysis) return "realistic view (smoke as measured)";
  char text[64];
  std::snprintf(text, sizeof text, "analysis view: smoke thinned x%.2f", options.analysis_thinning);
  return text;
}

}  // namespace ts::render

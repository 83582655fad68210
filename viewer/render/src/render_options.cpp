#include "ts/render/render_options.h"

#include <fmt/format.h>

namespace ts::render {

std::string ViewLabel(const RenderOptions& options) {
  if (!options.analysis) return "realistic view (smoke as measured)";
  return fmt::format("analysis view: smoke thinned x{:.2f}", options.analysis_thinning);
}

}  // namespace ts::render

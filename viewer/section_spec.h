// The cross-section the viewer asks the render library for, from the command line's or the panel's
// choice (SectionOption) and the uncertainty view (UncertaintyOption), and the extra fields the
// scene stream must carry for it. Pure functions, thread-safe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "options.h"
#include "ts/render/cross_section.h"

namespace ts::viewer {

// The render library's cross-section for `option`, on the field's default display range; with
// `uncertainty` on, hatched where "<field>_error" exceeds its threshold fraction of that range.
render::CrossSectionSpec ToCrossSection(const SectionOption& option, const UncertaintyOption& uncertainty = {});

// The fields the stream must carry besides its own for `option` (none without a section): the
// section's field, and its error estimate in the uncertainty view.
std::vector<std::string> SectionFields(const std::optional<SectionOption>& option,
                                       const UncertaintyOption& uncertainty);

}  // namespace ts::viewer

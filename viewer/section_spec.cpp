#include "section_spec.h"

#include <cmath>

namespace ts::viewer {

render::CrossSectionSpec ToCrossSection(const SectionOption& option, const UncertaintyOption& uncertainty) {
  render::CrossSectionSpec spec;
  spec.axis = static_cast<render::SectionAxis>(option.axis);
  spec.position_m = static_cast<float>(option.position_m);
  spec.field = option.field;
  (void)render::DefaultFieldScale(spec.field, &spec.scale);
  const float threshold = static_cast<float>(uncertainty.threshold_fraction) * std::abs(spec.scale.hi - spec.scale.lo);
  if (uncertainty.on && threshold > 0) spec.hatching = render::Hatching{option.field + "_error", threshold};
  return spec;
}

std::vector<std::string> SectionFields(const std::optional<SectionOption>& option,
                                       const UncertaintyOption& uncertainty) {
  if (!option) return {};
  if (!uncertainty.on) return {option->field};
  return {option->field, option->field + "_error"};
}

}  // namespace ts::viewer

#include "ts/render/hatching.h"

#include <cmath>

namespace ts::render {

HatchLevel HatchLevelOf(float error, float threshold) {
  if (!std::isfinite(error)) return HatchLevel::kHeavy;
  if (error <= threshold) return HatchLevel::kNone;
  return error > kHeavyHatchRatio * threshold ? HatchLevel::kHeavy : HatchLevel::kLight;
}

bool OnStripe(int x, int y) {
  const int d = (x + y) % kStripePeriodPx;
  return (d < 0 ? d + kStripePeriodPx : d) < kStripeWidthPx;
}

glm::vec3 HatchColour(const glm::vec3& colour, float error, float threshold, int x, int y) {
  const HatchLevel level = HatchLevelOf(error, threshold);
  if (level == HatchLevel::kNone) return colour;
  glm::vec3 base = colour;
  if (level == HatchLevel::kHeavy) base = glm::mix(colour, glm::vec3(kGrey), kHeavyGreyMix);
  return OnStripe(x, y) ? base * kStripeShade : base;
}

}  // namespace ts::render

// Uncertainty hatching over a cross-section (issue 14): where the error estimate of the field
// shown is large, the field's colour is struck through with diagonal stripes; where it is very
// large the colour is greyed out under the stripes. Diagonal stripes in screen pixels read best in a
// screenshot and leave the colour visible between them.
//
// With r = error / threshold:
//   r <= 1                    the colour as is
//   1 < r <= kHeavyHatchRatio light hatching: every kStripePeriodPx-th diagonal, kStripeWidthPx
//                             wide, darkened to kStripeShade of the colour; the rest untouched
//   r > kHeavyHatchRatio      heavy: the colour mixed kHeavyGreyMix towards kGrey, with the stripes
//   error unknown (NaN)       heavy, as nothing vouches for the value
// cross_section.frag mirrors HatchColour exactly (the render tests hold the two together).
// Pure functions, thread-safe.
#pragma once

#include <glm/glm.hpp>
#include <string>

namespace ts::render {

// What a cross-section hatches: where `error_field` (a wire name, "co_error") exceeds
// `threshold` (in the field's unit, > 0).
struct Hatching {
  std::string error_field;
  float threshold = 1;
};

inline constexpr float kHeavyHatchRatio = 3.0f;
inline constexpr int kStripePeriodPx = 10;
inline constexpr int kStripeWidthPx = 3;
inline constexpr float kStripeShade = 0.3f;
inline constexpr float kHeavyGreyMix = 0.8f;
inline constexpr float kGrey = 0.55f;

enum class HatchLevel { kNone, kLight, kHeavy };

// The level of an error estimate against `threshold` (> 0).
HatchLevel HatchLevelOf(float error, float threshold);

// Whether pixel (`x`, `y`) (window pixels, gl_FragCoord's integer part) lies on a stripe.
bool OnStripe(int x, int y);

// `colour` (RGB in [0, 1]) as drawn at pixel (`x`, `y`) with error estimate `error`.
glm::vec3 HatchColour(const glm::vec3& colour, float error, float threshold, int x, int y);

}  // namespace ts::render

// Cross-sections (seed section 5.3.8): one plane of constant x, y or z through the keyframe grid,
// coloured by one field on the seed's colour scales (colour_map.h), with its colour bar as data.
// The plane's points are the grid's points in the other two directions; along the plane's normal
// the values are interpolated linearly between the two grid layers around it (SamplePlane, pure).
// Both keyframes are uploaded and mixed per vertex, like the smoke. Drawn opaque; unknown values
// (NaN) leave holes. With a Hatching (hatching.h) the plane also carries the field's error
// estimate and is hatched, or greyed out, where that is large. When the later keyframe carries
// "nearest_sensor_m" (the server's distance to the nearest live sensor), thin dark lines are drawn
// on the plane every NearestSensorStepM metres of that distance: rings around the sensors, so that
// one sees how far from any measurement (how guessed) each part of the field is.
//
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/colour_map.h"
#include "ts/render/frame_context.h"
#include "ts/render/hatching.h"
#include "ts/render/renderer.h"
#include "ts/render/temperature_grid.h"
#include "ts/status.h"

namespace ts::render {

enum class SectionAxis { kX = 0, kY = 1, kZ = 2 };

inline constexpr const char* kNearestSensorField = "nearest_sensor_m";
// The spacing of the nearest-sensor lines (m): the grid's largest spacing, so that a line is one
// grid step farther from any sensor than the one before.
float NearestSensorStepM(const TemperatureGrid& grid);

struct CrossSectionSpec {
  SectionAxis axis = SectionAxis::kZ;
  float position_m = 1.7f;        // where the plane cuts its axis, m (clamped into the grid)
  std::string field = "temperature";  // wire name: TemperatureGrid::Field
  FieldScale scale;               // colour scale and display range; see DefaultFieldScale
  std::optional<Hatching> hatching;  // none: the colour alone
};

// The plane's points, `rows` x `cols` of them (row-major), and the field's value at each.
struct PlaneSamples {
  int rows = 0, cols = 0;
  std::vector<glm::vec3> positions;
  std::vector<float> values;
};

// Samples `values` (one per point of `grid`) on the plane `axis` = `position_m`, clamped into the
// grid's extent. kInvalidArgument when `values` does not match the grid or the plane has fewer than
// 2 x 2 points.
Result<PlaneSamples> SamplePlane(const TemperatureGrid& grid, std::span<const float> values, SectionAxis axis,
                                 float position_m);

class CrossSection {
 public:
  static Result<std::unique_ptr<CrossSection>> Create(Renderer& renderer);

  // Builds the plane of `spec` from keyframes `before` and `after` (same grid). kInvalidArgument
  // when either lacks the field (or the hatching's error field), the hatching's threshold is not
  // positive, or the grids differ (what was shown before stays).
  Status Set(Renderer& renderer, const CrossSectionSpec& spec, const TemperatureGrid& before,
             const TemperatureGrid& after);
  void Clear() { mesh_.reset(); }
  bool empty() const { return mesh_ == nullptr; }
  const CrossSectionSpec& spec() const { return spec_; }
  // The bar to draw beside the picture: title with unit, swatches, ticks at round values.
  const ColourBar& colour_bar() const { return bar_; }

  Status Draw(Renderer& renderer, const FrameContext& frame, float mix);

 private:
  CrossSection() = default;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<Mesh> mesh_;
  CrossSectionSpec spec_;
  ColourBar bar_;
  float nearest_step_m_ = 0.0f;  // 0: no nearest-sensor lines
};

}  // namespace ts::render

#include "json_values.h"

namespace ts::cli {

Json PointJson(const core::Vec3& p) { return Json::array({p.x, p.y, p.z}); }

Json OrNull(const std::optional<double>& v) { return v ? Json(*v) : Json(); }

Json SummaryJson(const store::ExperimentSummary& e) {
  return {{"name", e.name},
          {"title", e.title},
          {"scale", e.scale},
          {"sensor_count", e.sensor_count},
          {"start_time_s", e.start_time_s},
          {"end_time_s", e.end_time_s},
          {"imported_at_unix_s", e.imported_at_unix_s}};
}

}  // namespace ts::cli
